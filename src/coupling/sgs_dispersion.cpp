#include "coupling/sgs_dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace turbid {

namespace {
// splitmix64: a well-mixed 64-bit hash of a counter.
uint64_t mix(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
double unit(uint64_t h) { return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53; }  // (0, 1)
}  // namespace

SubgridEnergy subgrid_energy(const FluidAtParticles& f, const Vec3& x) {
  const Grid& g = *f.grid;
  const double nu_t = std::max(0.0, interpolate_centres(f, *f.nu_t, x));
  const int j = std::clamp(static_cast<int>(std::upper_bound(g.yf.begin(), g.yf.end(), x.y) - g.yf.begin()) - 1, 0,
                           g.ny - 1);
  const double delta = std::cbrt(g.dx * g.dyf[j] * (g.nz > 1 ? g.dz : g.dx));
  const double sqrt_k = nu_t / (kYoshizawaCk * delta);
  return {sqrt_k * sqrt_k, delta};
}

Vec3 standard_normals(int64_t id, long step) {
  const uint64_t seed = mix(static_cast<uint64_t>(id) * 0x2545f4914f6cdd1dULL ^ mix(static_cast<uint64_t>(step)));
  double xi[4];
  for (int q = 0; q < 2; ++q) {  // two Box-Muller pairs
    const double a = unit(mix(seed + 2 * q)), b = unit(mix(seed + 2 * q + 1));
    const double r = std::sqrt(-2.0 * std::log(a));
    xi[2 * q] = r * std::cos(2 * std::numbers::pi * b);
    xi[2 * q + 1] = r * std::sin(2 * std::numbers::pi * b);
  }
  return {xi[0], xi[1], xi[2]};
}

Vec3 white_sgs_velocity(const FluidAtParticles& f, const Vec3& x, int64_t id, long step) {
  const SubgridEnergy e = subgrid_energy(f, x);
  if (e.k <= 0) return {};
  const double sigma = std::sqrt(2.0 * e.k / 3.0);
  const Vec3 xi = standard_normals(id, step);
  return {sigma * xi.x, sigma * xi.y, f.grid->nz > 1 ? sigma * xi.z : 0.0};
}

LagrangianTimes lagrangian_times(const LangevinDispersion& m, double k, double delta, double slip) {
  const double t_l = m.time_scale * delta / (kYoshizawaCeps * std::sqrt(k));
  const double r = m.crossing * slip / std::sqrt(2.0 * k / 3.0);
  return {t_l / std::sqrt(1.0 + r * r), t_l / std::sqrt(1.0 + 4.0 * r * r)};
}

Vec3 langevin_step(const Vec3& u, const Vec3& xi, double sigma2, const LagrangianTimes& t, const Vec3& e, double dt) {
  // u_new = A u + sigma B xi with A = a_perp I + (a_par - a_perp) e e^T, B likewise from
  // b = sqrt(1 - a^2): each direction its own exact OU step. A and B are symmetric and
  // A^2 + B^2 = I, so an isotropic covariance sigma2 I maps onto itself.
  const double a_par = std::exp(-dt / t.along), a_perp = std::exp(-dt / t.across);
  const double sigma = std::sqrt(sigma2);
  // sqrt(1 - a^2) = sqrt(-expm1(-2 dt / T)), accurate when dt << T
  const double b_par = std::sqrt(-std::expm1(-2.0 * dt / t.along)), b_perp = std::sqrt(-std::expm1(-2.0 * dt / t.across));
  Vec3 out = a_perp * u + (sigma * b_perp) * xi;
  if (a_par != a_perp) out += ((a_par - a_perp) * dot(u, e) + sigma * (b_par - b_perp) * dot(xi, e)) * e;
  return out;
}

void advance_langevin(const FluidAtParticles& f, const LangevinDispersion& m, ParticleStore& p, double dt) {
  const bool three_d = f.grid->nz > 1;
  for (size_t i = 0; i < p.n_local; ++i) {
    Vec3& u = p.sgs_velocity[i];
    const SubgridEnergy e = subgrid_energy(f, p.pos[i]);
    if (e.k <= 0) {
      u = {};
      continue;
    }
    const double sigma2 = 2.0 * e.k / 3.0;
    Vec3 xi = standard_normals(p.id[i], *f.step);
    if (!three_d) xi.z = 0.0;
    if (u.x == 0 && u.y == 0 && u.z == 0) {  // no sub-grid velocity yet: the stationary distribution
      u = std::sqrt(sigma2) * xi;
      continue;
    }
    const Vec3 slip = fluid_velocity_at(f, p.pos[i]) + u - p.vel[i];
    const double s = norm(slip);
    const LagrangianTimes t = lagrangian_times(m, e.k, e.delta, s);
    u = langevin_step(u, xi, sigma2, t, s > 0 ? (1.0 / s) * slip : Vec3{}, dt);
    if (!three_d) u.z = 0.0;
  }
}

}  // namespace turbid
