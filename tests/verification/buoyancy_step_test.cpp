// The buoyancy that advance() applies, checked on the velocity one step produces (not on the
// momentum tendencies alone, as momentum_buoyancy_test does): which field and which ratio the
// step hands to the momentum equation, for one sediment class, for several classes (the
// mixture sum_k R_k c_k) and for salt (an excess_density_ratio and no settling).
//
// Set-up: a level 2-D box, periodic in x, free-slip bed and top at y = 0, H, fluid at rest, and
// a scalar varying horizontally, c = c0 + c1 cos(k x), k = 2 pi / L. The buoyancy per unit mass
// is (0, -g R c, 0); its uniform part is hydrostatic, and its varying part F cos(k x),
// F = -g R c1, is not, so the projection turns it into the overturning cell of a lock release:
//   u = F t sin(k x) sinh(k (y - H/2)) / cosh(k H/2),
//   v = F t cos(k x) (1 - cosh(k (y - H/2)) / cosh(k H/2))
// (P f = f - grad phi with phi = F sinh(k (y - H/2)) cos(k x) / (k cosh(k H/2)): harmonic, and
// d(phi)/dy = F cos(k x) on both walls). The heavy column (x = 0, F < 0) sinks, spreads along the
// bed towards +x and draws light fluid back along the top: the sign is physical.
// After one step dt from rest this holds up to O(dt) relative terms: the advection of c and of
// the flow itself (u dt k ~ 1e-6 here), viscosity (nu dt / h^2 ~ 1e-6) and the settling of the
// classes (w_s dt / h ~ 1e-5). What remains is the grid's O((k h)^2) error of the discrete
// projection. The expected R are computed here from the case's own numbers (rho_p / rho_w - 1
// for a class), not read back from the simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "diagnostics/diagnostics.hpp"
#include "support/flow_case.hpp"

using namespace turbid;
using namespace turbid::testing;

namespace {

constexpr double kL = 0.2, kH = 0.1, kG = 9.81, kRhoW = 998.2, kDt = 1e-3;

struct ScalarCase {
  std::string toml;  // the [[scalars]] block
  double ratio;      // R expected for this scalar
  double c0, c1;     // c = c0 + c1 cos(k x)
};

struct StepError {
  double amplitude;  // least-squares amplitude of the computed (u, v) against the exact field
  double max_error;  // max |computed - exact| over all faces, relative to max |exact|
};

StepError one_step(const std::vector<ScalarCase>& scalars) {
  std::string text = R"(
[domain]
length = [0.2, 0.1, 0.01]
[grid]
cells = [64, 32, 1]
)" + kLaminarWater;
  for (const ScalarCase& s : scalars) text += s.toml;
  text += "[boundary]\n" + kPeriodicXZ + "y_lo = { type = \"free_slip\" }\ny_hi = { type = \"free_slip\" }\n";
  auto sim = make_sim(text);
  const double k = 2 * std::numbers::pi / kL;
  double rc1 = 0.0;  // sum_k R_k c1_k
  for (size_t s = 0; s < scalars.size(); ++s) {
    const ScalarCase sc = scalars[s];
    set_scalar(*sim, int(s), [&](double x, double, double) { return sc.c0 + sc.c1 * std::cos(k * x); });
    rc1 += sc.ratio * sc.c1;
  }
  advance(*sim, kDt);
  const double f = -kG * rc1 * kDt;  // F dt
  const Grid& g = sim->grid;
  const Decomp& d = sim->decomp;
  const double ch = std::cosh(k * kH / 2);
  double num = 0, den = 0, err = 0, peak = 0;
  auto add = [&](double computed, double exact) {
    num += computed * exact;
    den += exact * exact;
    err = std::max(err, std::abs(computed - exact));
    peak = std::max(peak, std::abs(exact));
  };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < d.nxl; ++i) {
      const double xf = (d.i0 + i + 1) * g.dx, xc = g.x_centre(d.i0 + i);
      add(sim->st.u(i, j, 0), f * std::sin(k * xf) * std::sinh(k * (g.yc[j] - kH / 2)) / ch);
      if (j < g.ny - 1)
        add(sim->st.v(i, j, 0), f * std::cos(k * xc) * (1 - std::cosh(k * (g.yf[j + 1] - kH / 2)) / ch));
    }
  return {global_sum(sim->decomp, num) / global_sum(sim->decomp, den),
          global_max(sim->decomp, err) / global_max(sim->decomp, peak)};
}

// A sediment class of the given diameter and grain density (R = rho_p / rho_w - 1).
ScalarCase sediment_class(const std::string& name, double diameter, double rho_p, double c0, double c1,
                          bool hindered = false) {
  return {"[[scalars]]\nname = \"" + name + "\"\ndiameter = " + std::to_string(diameter) +
              "\ngrain_density = " + std::to_string(rho_p) + (hindered ? "\nhindered = true" : "") + "\n",
          rho_p / kRhoW - 1, c0, c1};
}

ScalarCase salt(double ratio, double c0, double c1) {
  return {"[[scalars]]\nname = \"salt\"\nexcess_density_ratio = " + std::to_string(ratio) + "\n", ratio, c0, c1};
}

void expect_exact(const StepError& e, const char* what) {
  std::printf("%s: amplitude %.7f, max error %.3e of the peak\n", what, e.amplitude, e.max_error);
  // Measured in every case below: amplitude 1 - 4.12e-4 and max error 5.30e-4 of the peak, the
  // O((k h)^2) error of the 64 x 32 grid (1.04e-4 and 1.30e-4 on 128 x 64), alike to 1e-7 since
  // the problem is linear in R c1. 2e-3 is 4.9x and 3.8x that; a buoyancy off by 10 % fails by
  // 50x.
  EXPECT_NEAR(e.amplitude, 1.0, 2e-3) << what;
  EXPECT_LT(e.max_error, 2e-3) << what;
}

}  // namespace

// One class: 10 um quartz, c = 0.002 (1 + cos k x).
TEST(BuoyancyStep, OneClassDrivesTheAnalyticOverturningCell) {
  expect_exact(one_step({sediment_class("quartz", 10e-6, 2650, 0.002, 0.002)}), "one class");
}

// Two classes of different grain density, the second one in antiphase: the step must drive the
// flow with R_a c1_a + R_b c1_b = 1.6548 x 0.003 - 0.5027 x 0.004 = 2.95e-3 (either class alone,
// or one ratio for both, is off by >= 40 %); once more with a hindered class, whose
// Richardson-Zaki total is summed in the same pass as the mixture (another kernel).
TEST(BuoyancyStep, SeveralClassesDriveWithTheSumOfRkCk) {
  expect_exact(one_step({sediment_class("quartz", 10e-6, 2650, 0.003, 0.003),
                         sediment_class("light", 20e-6, 1500, 0.004, -0.004)}),
               "two classes");
  expect_exact(one_step({sediment_class("quartz", 10e-6, 2650, 0.003, 0.003, true),
                         sediment_class("light", 20e-6, 1500, 0.004, -0.004)}),
               "two classes, one hindered");
  // A class and salt together, the salt heavier where the class is lighter and dominating.
  expect_exact(one_step({sediment_class("quartz", 10e-6, 2650, 0.002, 0.002), salt(0.02, 0.5, -0.5)}),
               "class and salt");
}

// Salt: a plain scalar with an excess density ratio, no settling; c = 0.5 (1 + cos k x) of a
// brine 1 % heavier than the water.
TEST(BuoyancyStep, SaltDrivesTheAnalyticOverturningCell) {
  expect_exact(one_step({salt(0.01, 0.5, 0.5)}), "salt");
}
