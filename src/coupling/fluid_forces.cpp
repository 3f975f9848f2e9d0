#include "coupling/fluid_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sediment/settling.hpp"

namespace turbid {

double SchillerNaumannDrag::factor(double re) const {
  return re > 0 ? SchillerNaumann::drag_coefficient(re) * re / 24.0 : 1.0;
}

namespace {

// Index of the node interval holding s (nodes at integers), clamped to [lo, hi - 1], and the
// weight of the upper node.
struct Bracket {
  int i;
  double t;
};
Bracket uniform_bracket(double s, int lo, int hi) {
  int i = static_cast<int>(std::floor(s));
  i = std::clamp(i, lo, hi - 1);
  return {i, s - i};
}
// Nodes at positions node(j), j in [lo, hi], increasing.
template <class Node>
Bracket stretched_bracket(double y, int lo, int hi, Node node) {
  int a = lo, b = hi;  // node(a) <= y < node(b) when inside
  while (b - a > 1) {
    const int m = (a + b) / 2;
    (node(m) <= y ? a : b) = m;
  }
  const double t = (y - node(a)) / (node(a + 1) - node(a));
  return {a, t};
}

double trilinear(const Field& f, const Bracket& x, const Bracket& y, const Bracket& z) {
  auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  const double c00 = lerp(f(x.i, y.i, z.i), f(x.i + 1, y.i, z.i), x.t);
  const double c10 = lerp(f(x.i, y.i + 1, z.i), f(x.i + 1, y.i + 1, z.i), x.t);
  const double c01 = lerp(f(x.i, y.i, z.i + 1), f(x.i + 1, y.i, z.i + 1), x.t);
  const double c11 = lerp(f(x.i, y.i + 1, z.i + 1), f(x.i + 1, y.i + 1, z.i + 1), x.t);
  return lerp(lerp(c00, c10, y.t), lerp(c01, c11, y.t), z.t);
}

}  // namespace

Vec3 fluid_velocity_at(const FluidAtParticles& f, const Vec3& x) {
  const Grid& g = *f.grid;
  const Decomp& d = *f.decomp;
  const int ng = g.ng;
  // Local coordinates in cells; node index ranges stay inside the ghosted arrays.
  const double sx = x.x / g.dx - d.i0, sz = x.z / g.dz - d.k0;
  const Bracket xc = uniform_bracket(sx - 0.5, -ng, d.nxl + ng - 1), xf = uniform_bracket(sx - 1.0, -ng, d.nxl + ng - 1);
  const Bracket zc = uniform_bracket(sz - 0.5, -ng, d.nzl + ng - 1), zf = uniform_bracket(sz - 1.0, -ng, d.nzl + ng - 1);
  // y: centres yc[j] (ghosts mirrored about the walls), faces: v(j) sits at yf[j + 1].
  const Bracket yc = stretched_bracket(x.y, -1, g.ny, [&](int j) { return g.yc[j]; });
  const Bracket yf = stretched_bracket(x.y, -1, g.ny - 1, [&](int j) { return g.yf[static_cast<size_t>(j + 1)]; });
  Vec3 u{trilinear(*f.u, xf, yc, zc), trilinear(*f.v, xc, yf, zc), 0.0};
  if (g.nz > 1) u.z = trilinear(*f.w, xc, yc, zf);
  return u;
}

void fluid_relaxation(const FluidAtParticles& f, const ParticleStore& p, FluidRelaxation& r) {
  const double nu = f.mu / f.rho;
  for (size_t i = 0; i < p.n_local; ++i) {
    const double volume = 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    const double rho_p = p.mass(i) / volume;
    const double d = 2.0 * p.radius[i] / std::cbrt(static_cast<double>(p.weight[i]));  // a real particle's
    const Vec3 uf = fluid_velocity_at(f, p.pos[i]);
    const double re = norm(uf - p.vel[i]) * d / nu;
    const double factor = std::visit([re](const auto& law) { return law.factor(re); }, f.drag);
    r.u_fluid[i] = uf;
    r.rate[i] = 18.0 * f.mu * factor / (rho_p * d * d);
    r.accel[i] = (-f.rho / rho_p) * f.gravity;  // buoyancy of the displaced water
  }
}

}  // namespace turbid
