// Settling laws: the clear-water terminal velocity of one grain class, and the hindered-settling
// factor that reduces it in a concentrated suspension.
//
// Each law is a small value type; a family is a std::variant dispatched once outside the hot loop
// (docs: shared/DESIGN.md, "Models that plug in"). Units are SI throughout.
//
// Sources
//   Stokes          Stokes (1851); the reference paper's eq. (8): w = g d^2 (rho_p - rho_w) / (18 mu).
//   SchillerNaumann Schiller & Naumann (1933), Z. Ver. Dtsch. Ing. 77:318-320 (paper eq. 43):
//                   C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, C_D = 0.44 above (Newton
//                   regime). The terminal velocity solves (4/3) g d R = C_D(Re) w^2, Re = w d / nu.
//   FergusonChurch  Ferguson, R.I. & Church, M. (2004), "A simple universal equation for grain
//                   settling velocity", J. Sediment. Res. 74(6):933-937:
//                   w = R g D^2 / (C1 nu + sqrt(0.75 C2 R g D^3)).
//                   C1 = 18, C2 = 0.4: smooth spheres; C1 = 18, C2 = 1.0: natural grains, sieve
//                   diameter; C1 = 20, C2 = 1.1: natural grains, nominal diameter.
//   RichardsonZaki  Richardson, J.F. & Zaki, W.N. (1954), "Sedimentation and fluidisation: Part I",
//                   Trans. Inst. Chem. Eng. 32:35-53: w = w0 (1 - c)^n with
//                   n = 4.65 (Re_p <= 0.2), 4.35 Re_p^-0.03 (0.2 < Re_p <= 1),
//                   4.45 Re_p^-0.1 (1 < Re_p <= 500), 2.39 (Re_p > 500), Re_p = w0 d / nu.
//                   (Their wall-effect terms in d/D_column are dropped: the domain is not a tube.)
//                   The exponent jumps at Re_p = 0.2 (4.65 -> 4.57) and Re_p = 1 (4.35 -> 4.45),
//                   as in the published piecewise fit; it is continuous at Re_p = 500.
#pragma once

#include <cmath>
#include <string>
#include <variant>

namespace turbid {

// Carrier fluid. Defaults: water at 20 C (rho = 998.2 kg/m3, mu = 1.002e-3 Pa s), g = 9.81 m/s2.
struct FluidProperties {
  double rho = 998.2;    // density [kg/m3]
  double mu = 1.002e-3;  // dynamic viscosity [Pa s]
  double g = 9.81;       // magnitude of gravity [m/s2]
  double nu() const { return mu / rho; }
};

// One grain class: diameter [m] and grain (solid) density [kg/m3].
struct GrainProperties {
  double diameter = 0.0;
  double density = 2650.0;
};

// R = rho_p / rho_w - 1, the submerged specific gravity.
inline double submerged_specific_gravity(const GrainProperties& grain, const FluidProperties& fluid) {
  return grain.density / fluid.rho - 1.0;
}

// Archimedes (Galileo) number Ar = g R d^3 / nu^2: the buoyant weight in viscous units.
inline double archimedes_number(const GrainProperties& grain, const FluidProperties& fluid) {
  const double nu = fluid.nu();
  return fluid.g * submerged_specific_gravity(grain, fluid) * grain.diameter * grain.diameter * grain.diameter /
         (nu * nu);
}

// Stokes law (paper eq. 8). Valid for Re = w d / nu << 1 (d below ~60 um for quartz in water).
struct Stokes {
  double terminal_velocity(const GrainProperties& grain, const FluidProperties& fluid) const {
    const double excess = grain.density > fluid.rho ? grain.density - fluid.rho : 0.0;  // 0 if not denser
    return fluid.g * grain.diameter * grain.diameter * excess / (18.0 * fluid.mu);
  }
};

// Schiller-Naumann drag with the Newton plateau above Re = 1000, solved for the terminal velocity.
struct SchillerNaumann {
  static constexpr double re_newton = 1000.0;  // switch to the constant drag coefficient
  static constexpr double cd_newton = 0.44;

  static double drag_coefficient(double re) {
    return re < re_newton ? 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)) : cd_newton;
  }
  // Terminal particle Reynolds number w d / nu for a given Archimedes number (defined in the .cpp:
  // a safeguarded Newton iteration, converged to round-off).
  static double terminal_reynolds(double archimedes);

  double terminal_velocity(const GrainProperties& grain, const FluidProperties& fluid) const {
    if (grain.diameter <= 0.0 || grain.density <= fluid.rho) return 0.0;
    return terminal_reynolds(archimedes_number(grain, fluid)) * fluid.nu() / grain.diameter;
  }
};

// Ferguson & Church (2004); default constants are their natural-grain (sieve diameter) values.
struct FergusonChurch {
  double c1 = 18.0;
  double c2 = 1.0;

  static FergusonChurch smooth_spheres() { return {18.0, 0.4}; }
  static FergusonChurch natural_sieve_diameter() { return {18.0, 1.0}; }
  static FergusonChurch natural_nominal_diameter() { return {20.0, 1.1}; }

  double terminal_velocity(const GrainProperties& grain, const FluidProperties& fluid) const {
    const double r = submerged_specific_gravity(grain, fluid);
    const double d = grain.diameter;
    if (d <= 0.0 || r <= 0.0) return 0.0;
    return r * fluid.g * d * d / (c1 * fluid.nu() + std::sqrt(0.75 * c2 * r * fluid.g * d * d * d));
  }
};

// Richardson-Zaki exponent n(Re_p), Re_p = w0 d / nu with w0 the clear-water terminal velocity.
struct RichardsonZaki {
  static double exponent(double re_p) {
    if (re_p <= 0.2) return 4.65;
    if (re_p <= 1.0) return 4.35 * std::pow(re_p, -0.03);
    if (re_p <= 500.0) return 4.45 * std::pow(re_p, -0.1);
    return 2.39;
  }
  // (1 - c)^n. c is the total solids volume fraction of all the Eulerian classes (the flow run
  // has no Lagrangian particles to add); small negative undershoots of an advection scheme count
  // as clear water, c >= 1 stops settling.
  static double factor(double c_total, double re_p) {
    const double c = c_total < 0.0 ? 0.0 : c_total;
    if (c >= 1.0) return 0.0;
    return std::pow(1.0 - c, exponent(re_p));
  }
};

// The laws that give a clear-water terminal velocity on their own.
using BaseSettlingLaw = std::variant<Stokes, SchillerNaumann, FergusonChurch>;

inline double base_terminal_velocity(const BaseSettlingLaw& law, const GrainProperties& grain,
                                     const FluidProperties& fluid) {
  return std::visit([&](const auto& l) { return l.terminal_velocity(grain, fluid); }, law);
}

// Richardson-Zaki hindering applied to any base law: w = w0 (1 - c_total)^n(Re_p(w0)).
struct HinderedSettling {
  BaseSettlingLaw base = Stokes{};

  double terminal_velocity(const GrainProperties& grain, const FluidProperties& fluid) const {
    return base_terminal_velocity(base, grain, fluid);
  }
  double factor(double c_total, const GrainProperties& grain, const FluidProperties& fluid) const {
    const double re_p = terminal_velocity(grain, fluid) * grain.diameter / fluid.nu();
    return RichardsonZaki::factor(c_total, re_p);
  }
};

using SettlingLaw = std::variant<Stokes, SchillerNaumann, FergusonChurch, HinderedSettling>;

// Clear-water terminal velocity [m/s], positive downward. The transport applies it along -y, the
// bed normal, also on a sloping bed where gravity is tilted by the slope angle theta: the
// along-bed part w_s sin(theta) is dropped (0.01 w_s on the paper's 1 % slope: 0.09 mm/s for its
// 100 um class, in a current of 0.11 m/s) and the normal part is w_s instead of w_s cos(theta)
// (5e-5 relative). Zero for grains that are not denser than the fluid.
// Where a settling law (by its case-file name) leaves the range of particle Reynolds numbers
// Re_p = w_s d / nu it was fitted or derived for: "" inside, else the range in words. Stokes:
// creeping flow, Re_p < 1 (at Re_p = 1 it is 15 % faster than Schiller-Naumann); Schiller-Naumann
// with Newton's C_D = 0.44 above Re_p = 1000: up to the drag crisis, Re_p < 2e5 (Clift, Grace &
// Weber 1978, ch. 5); Ferguson & Church (2004) and a constant speed: no limit (the first tends to
// a constant drag coefficient at large Re_p).
std::string settling_law_range(const std::string& law, double re_p);

double settling_velocity(const SettlingLaw& law, const GrainProperties& grain, const FluidProperties& fluid);

// Reduction factor in (0, 1] for a suspension of total solids volume fraction c_total: the
// Richardson-Zaki factor for HinderedSettling, exactly 1 for the clear-water laws.
double hindered_factor(const SettlingLaw& law, const GrainProperties& grain, const FluidProperties& fluid,
                       double c_total);

// Richardson-Zaki exponent n of the law for this grain (0 for the clear-water laws, so that
// (1 - c)^n = 1). A cell loop evaluates settling_velocity and hindered_exponent once per class
// and then only std::pow(1 - c, n) per cell (hindered_factor re-solves the base law each call).
double hindered_exponent(const SettlingLaw& law, const GrainProperties& grain, const FluidProperties& fluid);

// The settling velocity in the suspension: settling_velocity * hindered_factor.
double settling_velocity(const SettlingLaw& law, const GrainProperties& grain, const FluidProperties& fluid,
                         double c_total);

}  // namespace turbid
