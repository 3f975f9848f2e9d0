#include "flow/projection.hpp"

namespace turbid {

PoissonBoundaries poisson_boundaries(const Config& c) {
  auto bc = [&](int f) {
    const FaceConfig& fc = c.faces[f];
    if (fc.type == FaceType::Periodic) return PoissonBC::Periodic;
    if (fc.type == FaceType::Outflow && fc.outflow_pressure == "dirichlet") return PoissonBC::Dirichlet;
    return PoissonBC::Neumann;
  };
  return PoissonBoundaries{bc(0), bc(1), bc(2), bc(3), bc(4), bc(5)};
}

void divergence(const Grid& g, const Extents& e, const Field& u, const Field& v, const Field& w, Field& div) {
  const double idx = 1.0 / g.dx, idz = 1.0 / g.dz;
  for (int k = 0; k < e.nz; ++k)
    for (int j = 0; j < e.ny; ++j) {
      const double idy = 1.0 / g.dyf[j];
      for (int i = 0; i < e.nx; ++i)
        div(i, j, k) = (u(i, j, k) - u(i - 1, j, k)) * idx + (v(i, j, k) - v(i, j - 1, k)) * idy +
                       (w(i, j, k) - w(i, j, k - 1)) * idz;
    }
}

void project(PoissonSolver& solver, const Grid& g, const Decomp& d, const Extents& e, const Boundaries& b,
             Field& u, Field& v, Field& w, Field& phi, const FluidFraction* eps) {
  if (eps) {
    const double idx = 1.0 / g.dx, idz = 1.0 / g.dz;
    const Field &eu = eps->u, &ev = eps->v, &ew = eps->w;
    for (int k = 0; k < e.nz; ++k)
      for (int j = 0; j < e.ny; ++j) {
        const double idy = 1.0 / g.dyf[j];
        for (int i = 0; i < e.nx; ++i)
          phi(i, j, k) = (eu(i, j, k) * u(i, j, k) - eu(i - 1, j, k) * u(i - 1, j, k)) * idx +
                         (ev(i, j, k) * v(i, j, k) - ev(i, j - 1, k) * v(i, j - 1, k)) * idy +
                         (ew(i, j, k) * w(i, j, k) - ew(i, j, k - 1) * w(i, j, k - 1)) * idz + eps->rate(i, j, k);
      }
  } else {
    divergence(g, e, u, v, w, phi);
  }
  solver.solve(phi);
  exchange_halo(d, phi);
  // phi ghosts on physical faces: Dirichlet faces mirror with a sign change (phi = 0 on the face).
  const FaceCells& xhi = b.face[1];
  const FaceCells& xlo = b.face[0];
  if (xhi.owned && xhi.dirichlet_pressure)
    for (int k = 0; k < e.nz; ++k)
      for (int j = 0; j < e.ny; ++j) phi(e.nx, j, k) = -phi(e.nx - 1, j, k);
  if (xlo.owned && xlo.dirichlet_pressure)
    for (int k = 0; k < e.nz; ++k)
      for (int j = 0; j < e.ny; ++j) phi(-1, j, k) = -phi(0, j, k);
  const FaceCells& zhi = b.face[5];
  const FaceCells& zlo = b.face[4];
  if (zhi.owned && zhi.dirichlet_pressure)
    for (int j = 0; j < e.ny; ++j)
      for (int i = 0; i < e.nx; ++i) phi(i, j, e.nz) = -phi(i, j, e.nz - 1);
  if (zlo.owned && zlo.dirichlet_pressure)
    for (int j = 0; j < e.ny; ++j)
      for (int i = 0; i < e.nx; ++i) phi(i, j, -1) = -phi(i, j, 0);

  const double idx = 1.0 / g.dx, idz = 1.0 / g.dz;
  const int u_end = xhi.owned && xhi.dirichlet_pressure ? e.nx : e.u_end;
  const int w_end = zhi.owned && zhi.dirichlet_pressure ? e.nz : e.w_end;
  for (int k = 0; k < e.nz; ++k)
    for (int j = 0; j < e.ny; ++j) {
      if (eps) {  // the superficial velocity takes the gradient: u = u* - grad(phi) / eps
        const double idy = j < e.v_end ? 1.0 / g.dyc[j] : 0.0;
        for (int i = 0; i < u_end; ++i) u(i, j, k) -= (phi(i + 1, j, k) - phi(i, j, k)) * idx / eps->u(i, j, k);
        if (xlo.owned && xlo.dirichlet_pressure) u(-1, j, k) -= (phi(0, j, k) - phi(-1, j, k)) * idx / eps->u(-1, j, k);
        if (j < e.v_end)
          for (int i = 0; i < e.nx; ++i) v(i, j, k) -= (phi(i, j + 1, k) - phi(i, j, k)) * idy / eps->v(i, j, k);
        if (!e.two_d && k < w_end)
          for (int i = 0; i < e.nx; ++i) w(i, j, k) -= (phi(i, j, k + 1) - phi(i, j, k)) * idz / eps->w(i, j, k);
        if (!e.two_d && zlo.owned && zlo.dirichlet_pressure)
          for (int i = 0; i < e.nx; ++i) w(i, j, -1) -= (phi(i, j, 0) - phi(i, j, -1)) * idz / eps->w(i, j, -1);
        continue;
      }
      for (int i = 0; i < u_end; ++i) u(i, j, k) -= (phi(i + 1, j, k) - phi(i, j, k)) * idx;
      if (xlo.owned && xlo.dirichlet_pressure) u(-1, j, k) -= (phi(0, j, k) - phi(-1, j, k)) * idx;
      if (j < e.v_end) {
        const double idy = 1.0 / g.dyc[j];
        for (int i = 0; i < e.nx; ++i) v(i, j, k) -= (phi(i, j + 1, k) - phi(i, j, k)) * idy;
      }
      if (!e.two_d && k < w_end)
        for (int i = 0; i < e.nx; ++i) w(i, j, k) -= (phi(i, j, k + 1) - phi(i, j, k)) * idz;
      if (!e.two_d && zlo.owned && zlo.dirichlet_pressure)
        for (int i = 0; i < e.nx; ++i) w(i, j, -1) -= (phi(i, j, 0) - phi(i, j, -1)) * idz;
    }
}

}  // namespace turbid
