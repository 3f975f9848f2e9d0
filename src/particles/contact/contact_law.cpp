// Set-up of the contact laws: restitution -> damping factor, and the per-material-pair table.
#include "particles/contact/contact_law.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace turbid {

namespace {
// Dimensionless damped Hertz collision x'' = -x^1.5 - alpha x^0.25 x', x(0) = 0, x'(0) = 1
// (overlap scaled by its elastic maximum-like length, time by the Hertz time scale; see
// Antypov & Elliott 2011, EPL 94:50004, who show the restitution depends on alpha alone).
// Integrated with RK4 until the overlap returns to zero; the rebound speed is e.
double rebound_speed(double alpha) {
  auto acc = [alpha](double x, double v) {
    const double xp = x > 0 ? x : 0.0;
    return -xp * std::sqrt(xp) - alpha * std::sqrt(std::sqrt(xp)) * v;
  };
  const double h = 2e-4;
  double x = 0, v = 1;
  for (int n = 0; n < 2000000; ++n) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (n > 0 && xn <= 0) {
      const double s = x / (x - xn);  // linear interpolation of the exit velocity
      return -(v + s * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return 0.0;  // overdamped: the overlap never returns to zero
}
}  // namespace

double hertz_restitution_for_alpha(double alpha) { return rebound_speed(alpha); }

double hertz_alpha_for_restitution(double e) {
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("restitution must be in (0, 1]");
  if (e == 1.0) return 0.0;
  double lo = 0, hi = 1;
  while (rebound_speed(hi) > e && hi < 1e3) hi *= 2;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    (rebound_speed(mid) > e ? lo : hi) = mid;
    if (hi - lo < 1e-10) break;
  }
  return 0.5 * (lo + hi);
}

double tsuji_alpha(double e) {
  const double l = std::log(e);
  return -std::sqrt(5.0) * l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double linear_zeta(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

namespace {
// c = damp * sqrt(m* S); for Hertz, S_n = 1.5 K delta^0.5 so alpha sqrt(m* K delta^0.5) =
// alpha sqrt(2/3) sqrt(m* S_n).
struct DampingFactor {
  bool hertz;
  double e;
  double operator()(const RestitutionDamping&) const {
    return hertz ? hertz_alpha_for_restitution(e) * std::sqrt(2.0 / 3.0) : 2 * linear_zeta(e);
  }
  double operator()(const TsujiDamping&) const {
    return hertz ? tsuji_alpha(e) * std::sqrt(2.0 / 3.0) : 2 * linear_zeta(e);
  }
  double operator()(const CriticalDamping& c) const { return 2 * c.ratio; }
  double operator()(const NoDamping&) const { return 0.0; }
};
}  // namespace

PairCoeffs make_pair_coeffs(const ContactModel& m, const Material& a, const Material& b, const InteractionProps& p) {
  PairCoeffs c;
  c.e_star = effective_modulus(a, b);
  c.g_star = effective_shear_modulus(a, b);
  c.friction = p.friction;
  c.rolling = p.rolling;
  const bool hertz = std::holds_alternative<HertzNormal>(m.normal);
  c.damp_n = std::visit(DampingFactor{hertz, p.restitution}, m.damping);
  c.damp_t = c.damp_n;
  c.sqrt_mindlin_ratio = std::sqrt(4 * c.g_star / c.e_star);
  if (auto* l = std::get_if<LinearNormal>(&m.normal)) c.k_n = l->stiffness;
  if (auto* t = std::get_if<LinearTangential>(&m.tangential)) c.k_t = t->ratio * c.k_n;
  return c;
}

ContactTable make_contact_table(const ContactModel& m, const std::vector<Material>& mats, const Material& wall,
                                const InteractionProps& pp, const InteractionProps& wp) {
  ContactTable t;
  t.model = m;
  t.n_materials = static_cast<int>(mats.size());
  for (const auto& a : mats)
    for (const auto& b : mats) t.pairs.push_back(make_pair_coeffs(m, a, b, pp));
  for (const auto& a : mats) t.walls.push_back(make_pair_coeffs(m, a, wall, wp));
  return t;
}

std::vector<std::string> normal_law_names() { return {HertzNormal::name, LinearNormal::name}; }
std::vector<std::string> tangential_law_names() {
  return {MindlinTangential::name, LinearTangential::name, NoTangential::name};
}
std::vector<std::string> damping_law_names() {
  return {RestitutionDamping::name, TsujiDamping::name, CriticalDamping::name, NoDamping::name};
}

}  // namespace turbid
