// The force laws of the coupling (coupling/fluid_forces.hpp) against hand values and limits.
//  - Beetstra, van der Hoef & Kuipers (2007): f = eps F(1 - eps, eps Re) at a few (Re, eps), the
//    hand values from the published formula evaluated separately in double precision (1e-13
//    relative: the same operations in another order); the Stokes limit f = 1 at eps = 1, Re = 0;
//    the single-sphere limit at eps = 1; the Carman-Kozeny limit of a dense array at Re = 0,
//    f -> 10 phi / eps (the permeability constant 180), within 1 % at phi = 0.6; the floor of
//    the fluid fraction.
//  - Saffman-Mei lift: Mei's correction C(Re_p, Re_omega) at hand values on both branches, the
//    Saffman limit C -> 1 as Re_p -> 0, and the force on a sphere lagging in a shear flow: its
//    size by hand and its direction, towards the faster side (and away from it for a sphere
//    leading the flow).
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/fluid_forces.hpp"

namespace turbid {
namespace {

TEST(FluidForceLaws, BeetstraHandValues) {
  const BeetstraDrag law;
  EXPECT_NEAR(law.factor(0.0, 0.6), 7.087582259045577, 1e-13 * 7.1);
  EXPECT_NEAR(law.factor(2.0, 0.9), 2.3081363142303624, 1e-13 * 2.3);
  EXPECT_NEAR(law.factor(50.0, 0.6), 10.703342479863265, 1e-13 * 10.7);
  EXPECT_NEAR(law.factor(300.0, 0.45), 35.381482591602335, 1e-13 * 35.4);
  EXPECT_NEAR(law.factor(1e-3, 0.8), 3.355460737237853, 1e-13 * 3.4);
}

TEST(FluidForceLaws, BeetstraLimits) {
  const BeetstraDrag law;
  // Stokes: an isolated sphere in creeping flow.
  EXPECT_DOUBLE_EQ(law.factor(0.0, 1.0), 1.0);
  EXPECT_NEAR(law.factor(1e-9, 1.0), 1.0, 1e-9);
  // eps = 1: phi = 0 leaves 1 + 0.413 Re / 24 (1 + 8.4 Re^-0.343) / (1 + Re^-1/2).
  for (double re : {0.5, 5.0, 80.0, 900.0}) {
    const double single = 1.0 + 0.413 * re / 24.0 * (1.0 + 8.4 * std::pow(re, -0.343)) / (1.0 + 1.0 / std::sqrt(re));
    EXPECT_NEAR(law.factor(re, 1.0) / single, 1.0, 1e-14);
  }
  // ...which is close to Schiller-Naumann's: 6 % below at Re = 1 and 10, 16 % above at 100.
  EXPECT_NEAR(law.factor(1.0, 1.0) / SchillerNaumannDrag{}.factor(1.0, 1.0), 0.94, 0.01);
  EXPECT_NEAR(law.factor(10.0, 1.0) / SchillerNaumannDrag{}.factor(10.0, 1.0), 0.94, 0.01);
  EXPECT_NEAR(law.factor(100.0, 1.0) / SchillerNaumannDrag{}.factor(100.0, 1.0), 1.16, 0.01);
  // Dense creeping flow: Carman-Kozeny, f = 180 phi / (18 eps) = 10 phi / eps.
  EXPECT_NEAR(law.factor(0.0, 0.4) / (10 * 0.6 / 0.4), 1.0, 0.01);
  // Continuous into the dilute limit, more drag with more particles around.
  EXPECT_NEAR(law.factor(3.0, 1.0 - 1e-10), law.factor(3.0, 1.0), 1e-4);
  EXPECT_GT(law.factor(3.0, 0.7), law.factor(3.0, 0.9));
  // The fluid fraction is held at the floor of the other dense laws.
  EXPECT_DOUBLE_EQ(law.factor(2.0, 0.1), law.factor(2.0, GidaspowDrag::eps_min));
  // In the same convention as the other laws: at phi = 0.1, Re -> 0 it exceeds Wen & Yu's
  // eps^-2.65 (a fixed array screens like sqrt(phi)).
  EXPECT_NEAR(law.factor(0.0, 0.9), 2.185906173250523, 1e-13);
  EXPECT_NEAR(WenYuDrag{}.factor(0.0, 0.9), std::pow(0.9, -2.65), 1e-14);
}

TEST(FluidForceLaws, SaffmanMeiCorrection) {
  // Re_p <= 40: (1 - 0.3314 sqrt(beta)) exp(-Re_p / 10) + 0.3314 sqrt(beta), beta = Re_w / (2 Re_p)
  EXPECT_NEAR(SaffmanMeiLift::correction(1.0, 0.1), 0.9118892787084032, 1e-15);
  EXPECT_NEAR(SaffmanMeiLift::correction(0.2, 0.05), 0.9825187471063339, 1e-15);
  EXPECT_NEAR(SaffmanMeiLift::correction(10.0, 1.0), 0.41472165601099625, 1e-15);
  // Re_p > 40: 0.0524 sqrt(beta Re_p)
  EXPECT_NEAR(SaffmanMeiLift::correction(50.0, 5.0), 0.08285167469641155, 1e-15);
  // Saffman's limit
  EXPECT_DOUBLE_EQ(SaffmanMeiLift::correction(0.0, 0.3), 1.0);
  EXPECT_NEAR(SaffmanMeiLift::correction(1e-8, 1e-4), 1.0, 1e-6);
}

TEST(FluidForceLaws, SaffmanMeiLiftInShear) {
  // A 100 um sphere in water lagging 1 cm/s behind a shear flow u = G y, G = 20 /s: omega =
  // (0, 0, -G), Re_p = 0.996, Re_omega = 0.199.
  const double d = 1e-4, rho = 998.2, mu = 1.002e-3, G = 20.0, s = 0.01;
  const Vec3 omega{0, 0, -G};
  const Vec3 lag = SaffmanMeiLift{}.force(d, rho, mu, {s, 0, 0}, omega);
  EXPECT_NEAR(lag.y, 6.610084788653815e-10, 1e-15 * 6.6e-10 * 10);
  EXPECT_EQ(lag.x, 0.0);
  EXPECT_EQ(lag.z, 0.0);
  EXPECT_GT(lag.y, 0.0);  // towards larger y, where the water is faster
  const Vec3 lead = SaffmanMeiLift{}.force(d, rho, mu, {-s, 0, 0}, omega);
  EXPECT_DOUBLE_EQ(lead.y, -lag.y);  // a leading sphere: towards the slower side
  // No shear, no slip: no lift.
  EXPECT_EQ(norm(SaffmanMeiLift{}.force(d, rho, mu, {s, 0, 0}, {})), 0.0);
  EXPECT_EQ(norm(SaffmanMeiLift{}.force(d, rho, mu, {}, omega)), 0.0);
}

}  // namespace
}  // namespace turbid
