#include "coupling/fluid_forces.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "coupling/sgs_dispersion.hpp"
#include "sediment/settling.hpp"

namespace turbid {

double SchillerNaumannDrag::factor(double re, double) const {
  return re > 0 ? SchillerNaumann::drag_coefficient(re) * re / 24.0 : 1.0;
}

double GidaspowDrag::factor(double re, double eps) const {
  eps = std::clamp(eps, eps_min, 1.0);
  if (eps < eps_switch) return (150.0 / 18.0) * (1.0 - eps) / eps + (1.75 / 18.0) * re;
  return WenYuDrag{}.factor(re, eps);
}

double WenYuDrag::factor(double re, double eps) const {
  eps = std::clamp(eps, GidaspowDrag::eps_min, 1.0);
  return SchillerNaumannDrag{}.factor(eps * re, 1.0) * std::pow(eps, -2.65);
}

double DiFeliceDrag::factor(double re, double eps) const {
  eps = std::clamp(eps, GidaspowDrag::eps_min, 1.0);
  const double rep = eps * re;
  if (rep <= 0) return 1.0;  // the creeping limit: C_D Re / 24 -> 0.96 (4.8^2 / 24), taken as Stokes
  const double cd = (0.63 + 4.8 / std::sqrt(rep)) * (0.63 + 4.8 / std::sqrt(rep));
  const double l = 1.5 - std::log10(rep);
  const double chi = 3.7 - 0.65 * std::exp(-0.5 * l * l);
  return cd * re * std::pow(eps, 2.0 - chi) / 24.0;
}

double BeetstraDrag::factor(double re, double eps) const {
  eps = std::clamp(eps, GidaspowDrag::eps_min, 1.0);
  const double phi = 1.0 - eps, res = eps * re;
  const double stokes_part = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
  if (res <= 0) return eps * stokes_part;  // the inertial part vanishes as Re_s^1.16 and faster
  const double inertial = 0.413 * res / (24.0 * eps * eps) * (1.0 / eps + 3.0 * phi * eps + 8.4 * std::pow(res, -0.343)) /
                          (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(res, -0.5 * (1.0 + 4.0 * phi)));
  return eps * (stokes_part + inertial);
}

double SaffmanMeiLift::correction(double re_p, double re_omega) {
  if (re_p <= 0) return 1.0;  // Saffman's limit
  const double beta = 0.5 * re_omega / re_p;
  if (re_p > 40.0) return 0.0524 * std::sqrt(beta * re_p);
  const double a = 0.3314 * std::sqrt(beta);
  return (1.0 - a) * std::exp(-0.1 * re_p) + a;
}

Vec3 SaffmanMeiLift::force(double d, double rho, double mu, const Vec3& slip, const Vec3& omega) const {
  const double w = norm(omega);
  if (w <= 0) return {};
  const double re_p = rho * norm(slip) * d / mu, re_omega = rho * w * d * d / mu;
  return (6.46 / 4.0 * d * d * std::sqrt(rho * mu / w) * correction(re_p, re_omega)) * cross(slip, omega);
}

namespace {

// Index of the node interval holding s (nodes at integers), clamped to [lo, hi - 1], and the
// weight of the upper node.
struct Bracket {
  int i;
  double t;
};
[[gnu::always_inline]] inline Bracket uniform_bracket(double s, int lo, int hi) {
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

[[gnu::always_inline]] inline double trilinear(const Field& f, const Bracket& x, const Bracket& y, const Bracket& z) {
  auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  const double* q = f.data() + f.idx(x.i, y.i, z.i);
  const std::ptrdiff_t sy = f.sy, sz = f.sz;
  const double c00 = lerp(q[0], q[1], x.t);
  const double c10 = lerp(q[sy], q[sy + 1], x.t);
  const double c01 = lerp(q[sz], q[sz + 1], x.t);
  const double c11 = lerp(q[sy + sz], q[sy + sz + 1], x.t);
  return lerp(lerp(c00, c10, y.t), lerp(c01, c11, y.t), z.t);
}

// The brackets of a point for each staggered component: u (x faces, y and z centres), v (y
// faces), w (z faces), in local indices.
struct NodeBrackets {
  Bracket xc, xf, yc, yf, zc, zf;
};
[[gnu::always_inline]] inline NodeBrackets brackets_at(const Grid& g, const Decomp& d, const Vec3& x) {
  const int ng = g.ng;
  // Local coordinates in cells; node index ranges stay inside the ghosted arrays.
  const double sx = x.x / g.dx - d.i0, sz = x.z / g.dz - d.k0;
  NodeBrackets b;
  b.xc = uniform_bracket(sx - 0.5, -ng, d.nxl + ng - 1);
  b.xf = uniform_bracket(sx - 1.0, -ng, d.nxl + ng - 1);
  b.zc = uniform_bracket(sz - 0.5, -ng, d.nzl + ng - 1);
  b.zf = uniform_bracket(sz - 1.0, -ng, d.nzl + ng - 1);
  // y: centres yc[j] (ghosts mirrored about the walls), faces: v(j) sits at yf[j + 1]. On a
  // uniform grid the interval is found by division (the search costs most of the coupling).
  if (g.dy_uniform > 0) {
    const double sy = x.y / g.dy_uniform;
    b.yc = uniform_bracket(sy - 0.5, -1, g.ny);
    b.yf = uniform_bracket(sy - 1.0, -1, g.ny - 1);
    return b;
  }
  b.yc = stretched_bracket(x.y, -1, g.ny, [&](int j) { return g.yc[j]; });
  b.yf = stretched_bracket(x.y, -1, g.ny - 1, [&](int j) { return g.yf[static_cast<size_t>(j + 1)]; });
  return b;
}

// A bracket whose nodes outside [lo, hi] (global indices; any along a periodic axis) give their
// weight to the other node.
Bracket inside(Bracket b, int offset, int lo, int hi, bool periodic) {
  if (periodic) return b;
  if (b.i + offset < lo) return {b.i, 1.0};
  if (b.i + 1 + offset > hi) return {b.i, 0.0};
  return b;
}

// The eight nodes of the bracket get their weights times value (a node of weight zero, beyond a
// wall or an open face, gets +-0: the ghosted array holds it, and it changes nothing).
[[gnu::always_inline]] inline void spread(Field& f, const Bracket& x, const Bracket& y, const Bracket& z, double value) {
  double* q = f.data() + f.idx(x.i, y.i, z.i);
  const std::ptrdiff_t sy = f.sy, sz = f.sz;
  const double vx1 = x.t * value, vx0 = value - vx1;  // value (1 - t_x), value t_x
  const double wy0 = 1 - y.t, wz0 = 1 - z.t;
  const double w00 = wy0 * wz0, w10 = y.t * wz0, w01 = wy0 * z.t, w11 = y.t * z.t;
  q[0] += w00 * vx0;
  q[1] += w00 * vx1;
  q[sy] += w10 * vx0;
  q[sy + 1] += w10 * vx1;
  q[sz] += w01 * vx0;
  q[sz + 1] += w01 * vx1;
  q[sy + sz] += w11 * vx0;
  q[sy + sz + 1] += w11 * vx1;
}

}  // namespace

double interpolate_centres(const FluidAtParticles& f, const Field& c, const Vec3& x) {
  const NodeBrackets b = brackets_at(*f.grid, *f.decomp, x);
  return trilinear(c, b.xc, b.yc, b.zc);
}

namespace {
[[gnu::always_inline]] inline Vec3 velocity_from(const FluidAtParticles& f, const NodeBrackets& b) {
  Vec3 u{trilinear(*f.u, b.xf, b.yc, b.zc), trilinear(*f.v, b.xc, b.yf, b.zc), 0.0};
  if (f.grid->nz > 1) u.z = trilinear(*f.w, b.xc, b.yc, b.zf);
  return u;
}
}  // namespace

Vec3 fluid_velocity_at(const FluidAtParticles& f, const Vec3& x) {
  return velocity_from(f, brackets_at(*f.grid, *f.decomp, x));
}

void deposit_reaction(const FluidAtParticles& f, const ParticleStore& p, const std::vector<Vec3>& impulse, Field& su,
                      Field& sv, Field& sw) {
  const Grid& g = *f.grid;
  const Decomp& d = *f.decomp;
  const bool px = d.periodic_x, pz = d.periodic_z;
  for (size_t i = 0; i < p.n_local; ++i) {
    const NodeBrackets b = brackets_at(g, d, p.pos[i]);
    // Updated nodes only: u faces 0..nx-2 and w faces 0..nz-2 between walls, v faces 0..ny-2.
    const Bracket xc = inside(b.xc, d.i0, 0, g.nx - 1, px), xf = inside(b.xf, d.i0, 0, g.nx - 2, px);
    const Bracket zc = inside(b.zc, d.k0, 0, g.nz - 1, pz), zf = inside(b.zf, d.k0, 0, g.nz - 2, pz);
    const Bracket yc = inside(b.yc, 0, 0, g.ny - 1, false), yf = inside(b.yf, 0, 0, g.ny - 2, false);
    spread(su, xf, yc, zc, -impulse[i].x);
    spread(sv, xc, yf, zc, -impulse[i].y);
    if (g.nz > 1) spread(sw, xc, yc, zf, -impulse[i].z);
  }
}

Vec3 sgs_velocity(const FluidAtParticles& f, const ParticleStore& p, size_t i) {
  if (f.sgs_langevin) return p.sgs_velocity[i];
  return f.nu_t ? white_sgs_velocity(f, p.pos[i], p.id[i], *f.step) : Vec3{};
}

namespace {
// fluid_relaxation for one drag law (the law's type fixed, so its factor is inlined).
template <class Law>
void relax_with(const FluidAtParticles& f, const ParticleStore& p, FluidRelaxation& r, const Law& law) {
  const double inv_nu = f.rho / f.mu;
  const bool scaled = f.added_mass > 0, extra_forces = f.vorticity || f.fluid_acceleration;
  if (scaled && r.inertia.size() != p.n_local) r.inertia.assign(p.n_local, 1.0);
  if (extra_forces && r.coupled.size() != p.n_local) r.coupled.assign(p.n_local, Vec3{});
  const bool three_d = f.grid->nz > 1;
  auto evaluate = [&](size_t i) {
    const double volume = 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    const double inv_rho_p = p.inv_mass[i] * volume;  // 1 / rho_p
    const double density_ratio = f.rho * inv_rho_p;  // rho_f / rho_p
    const double d = p.real_diameter(i);  // a real particle's
    // The particle's place among the nodes, found once for every field read at it.
    const NodeBrackets b = brackets_at(*f.grid, *f.decomp, p.pos[i]);
    Vec3 uf = velocity_from(f, b);
    if (f.nu_t) uf += sgs_velocity(f, p, i);
    const double re = norm(uf - p.vel[i]) * d * inv_nu;
    const double eps = f.volume_fraction ? 1.0 - trilinear(*f.volume_fraction, b.xc, b.yc, b.zc) : 1.0;
    const double factor = law.factor(re, eps);
    const double inertia = 1.0 / (1.0 + f.added_mass * density_ratio);  // rho_p / (rho_p + C_A rho_f)
    r.u_fluid[i] = uf;
    r.rate[i] = inertia * 18.0 * f.mu * factor * inv_rho_p / (d * d);
    Vec3 accel = -density_ratio * f.gravity;  // buoyancy of the displaced water
    if (f.grad_p) {  // and the dynamic pressure gradient, the body force that drives the flow
      const Vec3 gp{trilinear(f.grad_p[0], b.xc, b.yc, b.zc), trilinear(f.grad_p[1], b.xc, b.yc, b.zc),
                    three_d ? trilinear(f.grad_p[2], b.xc, b.yc, b.zc) : 0.0};
      accel += -density_ratio * (gp - f.body_force);
    }
    r.accel[i] = accel;
    if (scaled) r.inertia[i] = inertia;
    // The forces whose reaction the water takes besides the drag's, per unit mass of a real particle.
    if (!extra_forces) return;
    Vec3 extra{};
    if (f.vorticity) {
      const Vec3 omega{trilinear(f.vorticity[0], b.xc, b.yc, b.zc), trilinear(f.vorticity[1], b.xc, b.yc, b.zc),
                       trilinear(f.vorticity[2], b.xc, b.yc, b.zc)};
      const Vec3 lift = std::visit(
          [&](const auto& l) {
            if constexpr (std::is_same_v<std::decay_t<decltype(l)>, NoLift>) return Vec3{};
            else return l.force(d, f.rho, f.mu, uf - p.vel[i], omega);
          },
          f.lift);
      extra += (inv_rho_p / (std::numbers::pi / 6.0 * d * d * d)) * lift;
    }
    if (f.fluid_acceleration) {
      const Vec3 dudt{trilinear(f.fluid_acceleration[0], b.xc, b.yc, b.zc),
                      trilinear(f.fluid_acceleration[1], b.xc, b.yc, b.zc),
                      trilinear(f.fluid_acceleration[2], b.xc, b.yc, b.zc)};
      // The Tchen term's pressure part is the pressure-gradient force where that is on.
      extra += (density_ratio * ((f.grad_p ? 0.0 : 1.0) + f.added_mass)) * dudt;
    }
    r.coupled[i] = extra;
  };
  // A particle whose drag relaxes less than hold_below of its slip over the outer step keeps
  // the entries of the step's first evaluation (FluidRelaxation::refresh_only); the others are
  // listed there and evaluated at every call.
  const bool holding = f.hold_below > 0 && r.outer_step > 0;
  if (r.refresh_only && holding) {
    for (const uint32_t i : r.refresh) evaluate(i);
    return;
  }
  r.refresh.clear();
  const double hold_rate = holding ? f.hold_below / r.outer_step : 0.0;
  for (size_t i = 0; i < p.n_local; ++i) {
    evaluate(i);
    if (holding && !(r.rate[i] < hold_rate)) r.refresh.push_back(static_cast<uint32_t>(i));
  }
}
}  // namespace

void fluid_relaxation(const FluidAtParticles& f, const ParticleStore& p, FluidRelaxation& r) {
  std::visit([&](const auto& law) { relax_with(f, p, r, law); }, f.drag);
}

void particle_volume_fraction(const Grid& g, const Decomp& d, const ParticleStore& p, Field& eps_p) {
  particle_density(g, d, p, [&p](size_t i) { return 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i]; },
                   eps_p);
}

void particle_density(const Grid& g, const Decomp& d, const ParticleStore& p, const std::function<double(size_t)>& q,
                      Field& eps_p) {
  std::fill(eps_p.a.begin(), eps_p.a.end(), 0.0);
  for (size_t i = 0; i < p.n_local; ++i) {
    const NodeBrackets b = brackets_at(g, d, p.pos[i]);
    const Bracket xc = inside(b.xc, d.i0, 0, g.nx - 1, d.periodic_x), zc = inside(b.zc, d.k0, 0, g.nz - 1, d.periodic_z);
    const Bracket yc = inside(b.yc, 0, 0, g.ny - 1, false);
    spread(eps_p, xc, yc, zc, q(i));
  }
  reverse_halo_sum(d, eps_p);
  for (int k = 0; k < d.nzl; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const double inv_volume = 1.0 / (g.dx * g.dyf[j] * g.dz);
      for (int i = 0; i < d.nxl; ++i) eps_p(i, j, k) *= inv_volume;
    }
  // Zero gradient beyond a wall or an open face, so that interpolation next to a bed sees the bed.
  fill_centre_ghosts(g, d, eps_p);
}

void fill_centre_ghosts(const Grid& g, const Decomp& d, Field& eps_p) {
  const int ng = g.ng;
  for (int k = 0; k < d.nzl; ++k)
    for (int i = 0; i < d.nxl; ++i)
      for (int m = 1; m <= ng; ++m) {
        eps_p(i, -m, k) = eps_p(i, 0, k);
        eps_p(i, g.ny - 1 + m, k) = eps_p(i, g.ny - 1, k);
      }
  exchange_halo_x(d, eps_p);
  for (int k = 0; k < d.nzl; ++k)
    for (int j = -ng; j < g.ny + ng; ++j)
      for (int m = 1; m <= ng; ++m) {
        if (!d.periodic_x && d.owns_west_boundary()) eps_p(-m, j, k) = eps_p(0, j, k);
        if (!d.periodic_x && d.owns_east_boundary()) eps_p(d.nxl - 1 + m, j, k) = eps_p(d.nxl - 1, j, k);
      }
  exchange_halo_z(d, eps_p);
  for (int m = 1; m <= ng; ++m)
    for (int j = -ng; j < g.ny + ng; ++j)
      for (int i = -ng; i < d.nxl + ng; ++i) {
        if (!d.periodic_z && d.owns_south_boundary()) eps_p(i, j, -m) = eps_p(i, j, 0);
        if (!d.periodic_z && d.owns_north_boundary()) eps_p(i, j, d.nzl - 1 + m) = eps_p(i, j, d.nzl - 1);
      }
}

void allocate_fluid_kinematics(FluidKinematics& k, const Grid& g, const Decomp& d) {
  for (int c = 0; c < 3; ++c) {
    if (k.vorticity_on) k.vorticity[c] = Field(d.nxl, g.ny, d.nzl, g.ng);
    if (k.acceleration_on) k.acceleration[c] = k.previous[c] = Field(d.nxl, g.ny, d.nzl, g.ng);
  }
  k.has_previous = false;
}

void update_fluid_kinematics(FluidKinematics& k, const Grid& g, const Decomp& d) {
  if (!k.vorticity_on && !k.acceleration_on) return;
  const Field &u = *k.u, &v = *k.v, &w = *k.w;
  const bool three_d = g.nz > 1;
  // The cell-centre velocity of cell (i, j, k), one cell beyond the block included.
  auto centre = [&](int i, int j, int kk) {
    return Vec3{0.5 * (u(i - 1, j, kk) + u(i, j, kk)), 0.5 * (v(i, j - 1, kk) + v(i, j, kk)),
                three_d ? 0.5 * (w(i, j, kk - 1) + w(i, j, kk)) : 0.0};
  };
  const double t = *k.time, dt = t - k.previous_time;
  const bool time_derivative = k.acceleration_on && k.has_previous && dt > 0;
  for (int kk = 0; kk < d.nzl; ++kk)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < d.nxl; ++i) {
        const Vec3 uc = centre(i, j, kk);
        // grad[a] = d uc / d x_a
        const Vec3 grad[3] = {(0.5 / g.dx) * (centre(i + 1, j, kk) - centre(i - 1, j, kk)),
                              (1.0 / (g.yc[j + 1] - g.yc[j - 1])) * (centre(i, j + 1, kk) - centre(i, j - 1, kk)),
                              three_d ? (0.5 / g.dz) * (centre(i, j, kk + 1) - centre(i, j, kk - 1)) : Vec3{}};
        if (k.vorticity_on) {
          k.vorticity[0](i, j, kk) = grad[1].z - grad[2].y;
          k.vorticity[1](i, j, kk) = grad[2].x - grad[0].z;
          k.vorticity[2](i, j, kk) = grad[0].y - grad[1].x;
        }
        if (k.acceleration_on) {
          Vec3 a = uc.x * grad[0] + uc.y * grad[1] + uc.z * grad[2];
          for (int c = 0; c < 3; ++c) {
            if (time_derivative) a[c] += (uc[c] - k.previous[c](i, j, kk)) / dt;
            k.acceleration[c](i, j, kk) = a[c];
            k.previous[c](i, j, kk) = uc[c];
          }
        }
      }
  for (int c = 0; c < 3; ++c) {
    if (k.vorticity_on) fill_centre_ghosts(g, d, k.vorticity[c]);
    if (k.acceleration_on) fill_centre_ghosts(g, d, k.acceleration[c]);
  }
  if (k.acceleration_on) {
    k.previous_time = t;
    k.has_previous = true;
  }
}

}  // namespace turbid
