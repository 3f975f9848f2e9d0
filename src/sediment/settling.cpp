// Settling laws: the Schiller-Naumann terminal-velocity solve and the variant dispatch.
//
// Schiller-Naumann terminal state. With Re = w d / nu and Ar = g R d^3 / nu^2 the force balance
// (4/3) g d R = C_D(Re) w^2 becomes C_D(Re) Re^2 = (4/3) Ar =: T. Below Re = 1000,
//     f(Re) = C_D Re^2 - T = 24 Re + 3.6 Re^1.687 - T,
// increasing and convex in Re, so Newton started to the right of the root (at the Stokes value
// T/24, which overestimates Re) decreases monotonically onto it; a bracket [lo, hi] with a
// bisection fallback guards against round-off. Above the Newton plateau the root is explicit:
// Re = sqrt(T / 0.44). The published law jumps at Re = 1000 (C_D Re^2 = 438 288 from below,
// 440 000 from above); a T inside that gap has no root, and the terminal Re is then 1000.
#include "sediment/settling.hpp"

#include <algorithm>
#include <cmath>

namespace turbid {

double SchillerNaumann::terminal_reynolds(double archimedes) {
  const double target = 4.0 / 3.0 * archimedes;
  if (!(target > 0.0)) return 0.0;
  if (target >= cd_newton * re_newton * re_newton) return std::sqrt(target / cd_newton);

  auto f = [target](double re) { return 24.0 * re + 3.6 * std::pow(re, 1.687) - target; };
  auto df = [](double re) { return 24.0 + 3.6 * 1.687 * std::pow(re, 0.687); };
  if (f(re_newton) <= 0.0) return re_newton;  // T inside the drag law's jump at Re = 1000

  double lo = 0.0;
  double hi = std::min(target / 24.0, re_newton);  // f(hi) >= 0
  double re = hi;
  for (int it = 0; it < 200; ++it) {
    const double fr = f(re);
    if (fr == 0.0) return re;
    (fr > 0.0 ? hi : lo) = re;
    double next = re - fr / df(re);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - re) <= 1e-15 * re) return next;
    re = next;
  }
  return re;
}

std::string settling_law_range(const std::string& law, double re_p) {
  if (law == "stokes" && re_p > 1.0) return "beyond the Stokes law's range Re_p < 1";
  if (law == "schiller_naumann" && re_p > 2e5) return "beyond the drag crisis (the law holds to Re_p = 2e5)";
  return "";
}

double settling_velocity(const SettlingLaw& law, const GrainProperties& grain, const FluidProperties& fluid) {
  return std::visit([&](const auto& l) { return l.terminal_velocity(grain, fluid); }, law);
}

double hindered_factor(const SettlingLaw& law, const GrainProperties& grain, const FluidProperties& fluid,
                       double c_total) {
  if (const auto* h = std::get_if<HinderedSettling>(&law)) return h->factor(c_total, grain, fluid);
  return 1.0;
}

double hindered_exponent(const SettlingLaw& law, const GrainProperties& grain, const FluidProperties& fluid) {
  if (const auto* h = std::get_if<HinderedSettling>(&law)) {
    const double re_p = h->terminal_velocity(grain, fluid) * grain.diameter / fluid.nu();
    return RichardsonZaki::exponent(re_p);
  }
  return 0.0;
}

double settling_velocity(const SettlingLaw& law, const GrainProperties& grain, const FluidProperties& fluid,
                         double c_total) {
  return settling_velocity(law, grain, fluid) * hindered_factor(law, grain, fluid, c_total);
}

}  // namespace turbid
