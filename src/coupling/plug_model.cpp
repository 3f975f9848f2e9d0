#include "coupling/plug_model.hpp"

#include <cmath>
#include <numbers>

namespace turbid {

double plug_pressure_gradient(const PlugModel& m, double u_e, double rho, double nu) {
  const double u = std::abs(u_e);
  if (u <= 0) return 0.0;
  const double re = u * m.hydraulic_diameter / nu;
  const double lambda = re < 2300 ? 64.0 / re : 0.3164 / std::sqrt(std::sqrt(re));
  return lambda / m.hydraulic_diameter * 0.5 * rho * u * u;
}

Vec3 plug_force(const PlugModel& m, const Vec3& u_e, double v_p, double rho, double nu) {
  const double u = norm(u_e);
  if (u <= 0) return {};
  const double g = plug_pressure_gradient(m, u, rho, nu);
  return (g * v_p / (1.0 - m.voidage) / u) * u_e;
}

double plug_bed_velocity(const PlugModel& m, double dpdx, double d, double rho, double nu) {
  // (4 zeta / d)(rho / 2) w^2 with zeta from eq. 34-35 is Ergun's
  //   dp/dx = a w + b w^2,  a = 150 (1 - eps)^2 rho nu / (eps^3 d^2),  b = 1.75 (1 - eps) rho / (eps^3 d).
  const double e = m.voidage, q = 1.0 - e;
  const double a = 150 * q * q * rho * nu / (e * e * e * d * d), b = 1.75 * q * rho / (e * e * e * d);
  const double g = std::abs(dpdx);
  return 2 * g / (a + std::sqrt(a * a + 4 * b * g));  // the positive root, without cancellation
}

void apply_plug_model(const PlugModel& m, double rho, double nu, const std::vector<uint8_t>& in_bed,
                      const ParticleStore& p, FluidRelaxation& r) {
  for (size_t i = 0; i < p.n_local; ++i) {
    if (!in_bed[i]) continue;
    if (r.coupled.size() != p.n_local) r.coupled.assign(p.n_local, Vec3{});
    const double volume = 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    r.rate[i] = 0.0;
    r.coupled[i] = p.inv_mass[i] * plug_force(m, r.u_fluid[i], volume, rho, nu);
  }
}

}  // namespace turbid
