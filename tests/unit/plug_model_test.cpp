// The seed paper's plug model (eq. 32-38, coupling/plug_model.hpp): hand values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coupling/plug_model.hpp"

namespace turbid {
namespace {

// Blasius above the bed: D_h = 0.3 m, U_e = 0.03 m/s in water (rho 998.2, nu 1e-6): Re = 9000,
// lambda = 0.3164 / 9000^(1/4) = 0.0324845, dp/dx = 0.0486390 Pa/m (computed by hand); a 2 mm
// sphere in a bed of voidage 0.4 takes dp/dx V_p / 0.6 = 3.39564e-10 N along the flow. Below
// Re = 2300 the laminar 64 / Re (U_e = 5 mm/s: 1.77458e-3 Pa/m).
TEST(PlugModel, PressureGradientAndForce) {
  const PlugModel m{0.3, 0.4};
  EXPECT_NEAR(plug_pressure_gradient(m, 0.03, 998.2, 1e-6), 0.04863900387844504, 1e-15);
  EXPECT_NEAR(plug_pressure_gradient(m, -0.03, 998.2, 1e-6), 0.04863900387844504, 1e-15);
  EXPECT_NEAR(plug_pressure_gradient(m, 0.005, 998.2, 1e-6), 0.001774577777777778, 1e-17);
  const double vp = 4.0 / 3.0 * std::numbers::pi * 1e-9;
  const Vec3 f = plug_force(m, {0.018, 0, -0.024}, vp, 998.2, 1e-6);  // |u| = 0.03
  EXPECT_NEAR(norm(f), 3.395643050276631e-10, 1e-22);
  EXPECT_NEAR(f.x / norm(f), 0.6, 1e-15);
  EXPECT_NEAR(f.z / norm(f), -0.8, 1e-15);
  EXPECT_EQ(norm(plug_force(m, {0, 0, 0}, vp, 998.2, 1e-6)), 0.0);
}

// The bed's flow: the slip velocity that Ergun (eq. 33-35) gives back the gradient, for a fine
// and a coarse bed; Darcy's limit a w for small gradients.
TEST(PlugModel, BedVelocityInvertsErgun) {
  const PlugModel m{0.3, 0.4};
  const double rho = 998.2, nu = 1e-6;
  for (double d : {50e-6, 2e-3})
    for (double g : {1e-3, 1.0, 1e4}) {
      const double w = plug_bed_velocity(m, g, d, rho, nu);
      const double zeta = 0.6 / (2 * 0.064) * (150 * 0.6 / (d * w / nu) + 1.75);
      EXPECT_NEAR(4 * zeta / d * 0.5 * rho * w * w, g, 1e-12 * g) << "d " << d << " dp/dx " << g;
    }
  const double a = 150 * 0.36 * rho * nu / (0.064 * 50e-6 * 50e-6);
  EXPECT_NEAR(plug_bed_velocity(m, 1e-3, 50e-6, rho, nu), 1e-3 / a, 1e-6 * 1e-3 / a);
}

}  // namespace
}  // namespace turbid
