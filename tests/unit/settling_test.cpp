// Settling laws against hand results and published drag and settling relations.
//
// Reference data used here (all in water at 20 C: rho = 998.2 kg/m3, mu = 1.002e-3 Pa s):
//  - Stokes (paper eq. 8), evaluated by hand.
//  - Davies, C.N. (1945), "Definitive equations for the fluid resistance of spheres", Proc. Phys.
//    Soc. 57(4):259-270: least-squares fits to "critically selected data from a number of
//    experimenters" for a sphere, as Re(psi Re^2) with psi = C_D:
//      Re < 4:          Re = X/24 - 2.3363e-4 X^2 + 2.0154e-6 X^3 - 6.9105e-9 X^4,  X = C_D Re^2
//      3 < Re < 1e4:    log10 Re = -1.29536 + 0.986 L - 0.046677 L^2 + 0.0011235 L^3, L = log10 X
//    At terminal velocity C_D Re^2 = (4/3) Ar is known from the grain alone, so these give the
//    measured-drag-curve terminal Reynolds number directly. Schiller & Naumann's fit is known to
//    be within about +-5 % of the standard drag curve in C_D below Re = 800 (Clift, Grace & Weber
//    1978, "Bubbles, drops and particles", ch. 5); in velocity that is about half, hence the
//    tolerances below (3 % for 0.2 < Re < 50 where the fit is worst, 1 % near Re = 100-300).
//  - Richardson & Zaki (1954) exponents, and Ferguson & Church (2004) limits, from their formulas.
#include "sediment/settling.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace turbid;

namespace {
const FluidProperties water20{998.2, 1.002e-3, 9.81};
GrainProperties quartz(double d) { return {d, 2650.0}; }

// Terminal Re of a sphere from Davies (1945), given X = C_D Re^2.
double davies_terminal_reynolds(double x) {
  if (x < 140.0) return x / 24.0 - 2.3363e-4 * x * x + 2.0154e-6 * x * x * x - 6.9105e-9 * x * x * x * x;
  const double l = std::log10(x);
  return std::pow(10.0, -1.29536 + 0.986 * l - 0.046677 * l * l + 0.0011235 * l * l * l);
}
}  // namespace

// Stokes, 10 um quartz in 20 C water: w = 9.81 * (1e-5)^2 * (2650 - 998.2) / (18 * 1.002e-3)
// = 1.620428e-6 / 1.8036e-2 = 8.98434e-5 m/s (hand calculation; Re = 9e-4). Round-off tolerance.
TEST(SettlingStokes, TenMicronQuartzIn20CWater) {
  const double w = settling_velocity(Stokes{}, quartz(10e-6), water20);
  EXPECT_NEAR(w, 8.98434e-5, 1e-9);
  // d^2 scaling: a 12 um grain (the paper's EE/EL cut) settles (1.2)^2 times faster.
  EXPECT_NEAR(settling_velocity(Stokes{}, quartz(12e-6), water20) / w, 1.44, 1e-12);
}

// Drag coefficient values by hand: 24/Re (1 + 0.15 Re^0.687) and the Newton plateau.
TEST(SettlingSchillerNaumann, DragCoefficientByHand) {
  EXPECT_NEAR(SchillerNaumann::drag_coefficient(1.0), 27.6, 1e-12);
  EXPECT_NEAR(SchillerNaumann::drag_coefficient(10.0), 2.4 * (1.0 + 0.15 * std::pow(10.0, 0.687)), 1e-12);
  EXPECT_NEAR(SchillerNaumann::drag_coefficient(10.0), 4.1510, 1e-4);
  EXPECT_NEAR(SchillerNaumann::drag_coefficient(100.0), 1.0918, 1e-4);
  EXPECT_DOUBLE_EQ(SchillerNaumann::drag_coefficient(2000.0), 0.44);
}

// In the Stokes limit the correction 0.15 Re^0.687 vanishes: for 1-10 um quartz (Re < 1e-3) the
// Schiller-Naumann terminal velocity is below Stokes by 1.0e-5 (1 um), 2.9e-4 (5 um), 1.21e-3
// (10 um); 2.5e-3 is 2x the largest. To first order it is w_Stokes / (1 + 0.15 Re^0.687) with Re
// from the Stokes velocity: achieved to 1.0e-6 at 10 um (the second-order remainder; 6e-11 and
// 6e-8 at 1 and 5 um); 5e-6 is 5x.
TEST(SettlingSchillerNaumann, ReducesToStokesForFineGrains) {
  for (double d : {1e-6, 5e-6, 10e-6}) {
    const double w_sn = settling_velocity(SchillerNaumann{}, quartz(d), water20);
    const double w_st = settling_velocity(Stokes{}, quartz(d), water20);
    EXPECT_LT(w_sn, w_st) << d;
    EXPECT_NEAR(w_sn / w_st, 1.0, 2.5e-3) << d;
    const double re = w_st * d / water20.nu();
    EXPECT_NEAR(w_sn / w_st, 1.0 / (1.0 + 0.15 * std::pow(re, 0.687)), 5e-6) << d;
  }
}

// The iteration converges to the force balance (4/3) g d R = C_D(Re) w^2 to round-off, across the
// whole range including the Newton branch (4 mm grain, Re ~ 1800).
TEST(SettlingSchillerNaumann, SolvesTheForceBalance) {
  for (double d : {2e-6, 60e-6, 250e-6, 1e-3, 4e-3, 2e-2}) {
    const GrainProperties g = quartz(d);
    const double w = settling_velocity(SchillerNaumann{}, g, water20);
    const double re = w * d / water20.nu();
    const double lhs = 4.0 / 3.0 * water20.g * d * submerged_specific_gravity(g, water20);
    EXPECT_NEAR(SchillerNaumann::drag_coefficient(re) * w * w / lhs, 1.0, 1e-12) << d;
  }
  EXPECT_EQ(settling_velocity(SchillerNaumann{}, {0.0, 2650.0}, water20), 0.0);
  EXPECT_EQ(settling_velocity(SchillerNaumann{}, {1e-4, 900.0}, water20), 0.0);  // buoyant grain
}

// Against the measured sphere drag curve (Davies 1945), Re from 0.2 to 330.
TEST(SettlingSchillerNaumann, MatchesPublishedDragCurve) {
  struct Case {
    double d, tol;
  };
  // d [m] -> terminal Re ~ 0.18, 0.79, 2.4, 8.5, 39, 155, 330.
  for (const Case c : {Case{60e-6, 0.03}, Case{100e-6, 0.03}, Case{150e-6, 0.03}, Case{250e-6, 0.04},
                       Case{500e-6, 0.03}, Case{1e-3, 0.01}, Case{1.5e-3, 0.01}}) {
    const GrainProperties g = quartz(c.d);
    const double re_sn = settling_velocity(SchillerNaumann{}, g, water20) * c.d / water20.nu();
    const double re_ref = davies_terminal_reynolds(4.0 / 3.0 * archimedes_number(g, water20));
    EXPECT_NEAR(re_sn / re_ref, 1.0, c.tol) << "d = " << c.d << " Re_SN = " << re_sn << " Re_Davies = " << re_ref;
  }
}

// Ferguson & Church (2004) converge on Stokes' law with C1 for small grains and on a constant drag
// coefficient C_D = C2 for large grains, w -> sqrt(4 R g D / (3 C2)) (their eqs. 1-2).
TEST(SettlingFergusonChurch, ViscousAndTurbulentLimits) {
  const FergusonChurch fc = FergusonChurch::natural_sieve_diameter();
  EXPECT_DOUBLE_EQ(fc.c1, 18.0);
  EXPECT_DOUBLE_EQ(fc.c2, 1.0);
  // 2 um: the turbulent term is sqrt(0.75 R g D^3) = 1.2e-8 against C1 nu = 1.8e-5: within 0.1 %.
  EXPECT_NEAR(settling_velocity(fc, quartz(2e-6), water20) / settling_velocity(Stokes{}, quartz(2e-6), water20), 1.0,
              1e-3);
  // 0.2 m boulder: C1 nu / sqrt(0.75 C2 R g D^3) ~ 2e-5: within 0.01 %.
  const GrainProperties boulder = quartz(0.2);
  const double r = submerged_specific_gravity(boulder, water20);
  EXPECT_NEAR(settling_velocity(fc, boulder, water20) / std::sqrt(4.0 * r * water20.g * 0.2 / 3.0), 1.0, 1e-4);
}

// One value by hand: 0.2 mm quartz, C1 = 18, C2 = 1: R = 1.654780, nu = 1.003807e-6,
// numerator R g D^2 = 6.493356e-7; denominator 18 nu + sqrt(0.75 R g D^3) = 1.806852e-5 + 9.869e-6
// -> w = 2.3242e-2 m/s. Natural grains settle slower than smooth spheres of the same sieve size
// once form drag matters (0.2 mm: FC natural 2.32 cm/s vs Schiller-Naumann sphere 2.48 cm/s).
TEST(SettlingFergusonChurch, HandValueAndShapeEffect) {
  const double w = settling_velocity(FergusonChurch{}, quartz(0.2e-3), water20);
  EXPECT_NEAR(w, 2.3242e-2, 2e-6);
  EXPECT_LT(w, settling_velocity(SchillerNaumann{}, quartz(0.2e-3), water20));
  EXPECT_LT(settling_velocity(FergusonChurch::natural_nominal_diameter(), quartz(0.2e-3), water20), w);
  EXPECT_GT(settling_velocity(FergusonChurch::smooth_spheres(), quartz(0.2e-3), water20), w);
}

// Richardson-Zaki exponent at and beside each branch point of the published piecewise fit.
TEST(SettlingRichardsonZaki, ExponentBranchPoints) {
  EXPECT_DOUBLE_EQ(RichardsonZaki::exponent(1e-4), 4.65);
  EXPECT_DOUBLE_EQ(RichardsonZaki::exponent(0.2), 4.65);
  EXPECT_NEAR(RichardsonZaki::exponent(0.2 + 1e-12), 4.35 * std::pow(0.2, -0.03), 1e-9);
  EXPECT_NEAR(RichardsonZaki::exponent(0.2 + 1e-12), 4.5652, 1e-4);  // the jump from 4.65
  EXPECT_DOUBLE_EQ(RichardsonZaki::exponent(1.0), 4.35);
  EXPECT_NEAR(RichardsonZaki::exponent(1.0 + 1e-12), 4.45, 1e-9);
  EXPECT_NEAR(RichardsonZaki::exponent(500.0), 4.45 * std::pow(500.0, -0.1), 1e-12);
  EXPECT_NEAR(RichardsonZaki::exponent(500.0), 2.39, 2e-3);  // continuous there: 2.3906
  EXPECT_DOUBLE_EQ(RichardsonZaki::exponent(500.0 + 1e-9), 2.39);
  EXPECT_DOUBLE_EQ(RichardsonZaki::exponent(1e5), 2.39);
}

// Hindered settling wraps any base law: the clear-water velocity is the base law's, the factor is
// (1 - c)^n with n from the base law's own Re_p, and clear-water laws are never hindered.
TEST(SettlingHindered, WrapsAnyBaseLaw) {
  const GrainProperties silt = quartz(10e-6);  // Re_p = 9e-4 -> n = 4.65
  const SettlingLaw hindered = HinderedSettling{Stokes{}};
  EXPECT_DOUBLE_EQ(settling_velocity(hindered, silt, water20), settling_velocity(Stokes{}, silt, water20));
  EXPECT_NEAR(hindered_factor(hindered, silt, water20, 0.1), std::pow(0.9, 4.65), 1e-14);  // 0.6127
  EXPECT_NEAR(settling_velocity(hindered, silt, water20, 0.1), 8.98434e-5 * std::pow(0.9, 4.65), 1e-9);
  EXPECT_DOUBLE_EQ(hindered_factor(hindered, silt, water20, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(hindered_factor(hindered, silt, water20, -1e-6), 1.0);  // undershoot = clear water
  EXPECT_DOUBLE_EQ(hindered_factor(hindered, silt, water20, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(hindered_exponent(hindered, silt, water20), 4.65);

  // 1 mm quartz with Schiller-Naumann: Re_p ~ 155 -> n = 4.45 Re_p^-0.1 ~ 2.69.
  const GrainProperties sand = quartz(1e-3);
  const SettlingLaw hindered_sn = HinderedSettling{SchillerNaumann{}};
  const double w0 = settling_velocity(SchillerNaumann{}, sand, water20);
  const double n = 4.45 * std::pow(w0 * 1e-3 / water20.nu(), -0.1);
  EXPECT_NEAR(hindered_exponent(hindered_sn, sand, water20), n, 1e-12);
  EXPECT_NEAR(settling_velocity(hindered_sn, sand, water20, 0.2), w0 * std::pow(0.8, n), 1e-12);

  for (const SettlingLaw law : {SettlingLaw{Stokes{}}, SettlingLaw{SchillerNaumann{}}, SettlingLaw{FergusonChurch{}}}) {
    EXPECT_DOUBLE_EQ(hindered_factor(law, sand, water20, 0.3), 1.0);
    EXPECT_DOUBLE_EQ(hindered_exponent(law, sand, water20), 0.0);
  }
}
