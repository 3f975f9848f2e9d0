// SGS viscosity models against hand results for a uniform shear u = S y:
//  - Smagorinsky: |S| = sqrt(2 S_ij S_ij) = S, so nu_t = (C_s Delta)^2 S exactly;
//  - with van Driest damping next to a no-slip bed the length is multiplied by
//    1 - exp(-y+/A+), with u_tau = sqrt(nu S) for this profile;
//  - WALE vanishes in pure shear (Nicoud & Ducros 1999, its design property), and takes its
//    hand value for two linear fields with strain and rotation (below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flow/les/sgs.hpp"
#include "support/flow_case.hpp"

using namespace turbid;
using namespace turbid::testing;

namespace {
std::string shear_case(const std::string& model, const std::string& bottom) {
  return R"(
[domain]
length = [1.0, 1.0, 1.0]
gravity = 0.0
[grid]
cells = [8, 16, 8]
stretching = "tanh_bottom"
beta = 1.5
[fluid]
viscosity = 1.0e-3
[time]
end = 1.0
[les]
model = ")" + model + R"("
van_driest = true
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
y_lo = { type = ")" + bottom + R"(" }
y_hi = { type = "free_slip" }
)";
}
constexpr double kShear = 2.0;

void update_sgs(Simulation& sim) {
  compute_sgs_viscosity(sim.sgs, sim.cfg, sim.grid, sim.decomp, sim.bnd, sim.ext, sim.st.u, sim.st.v, sim.st.w,
                        sim.st.nu_t);
}

// u = S y (plus nothing else), the field of every test below.
void set_shear(Simulation& sim) {
  set_velocity(sim, [](double, double y, double) { return kShear * y; }, [](double, double, double) { return 0.0; },
               [](double, double, double) { return 0.0; });
}
}  // namespace

TEST(Sgs, SmagorinskyUniformShearFreeSlip) {
  auto sim = make_sim(shear_case("smagorinsky", "free_slip"));
  set_shear(*sim);
  update_sgs(*sim);
  const Grid& g = sim->grid;
  // Interior rows only: at free-slip faces the mirrored ghost halves the shear on purpose.
  for (int j = 1; j < g.ny - 1; ++j) {
    const double delta = std::cbrt(g.dx * g.dyf[j] * g.dz);
    const double expected = std::pow(0.17 * delta, 2) * kShear;
    EXPECT_NEAR(sim->st.nu_t(3, j, 3), expected, 1e-12 * expected) << "j = " << j;
  }
}

TEST(Sgs, VanDriestDampingAtNoSlipBed) {
  auto sim = make_sim(shear_case("smagorinsky", "wall"));
  set_shear(*sim);
  update_sgs(*sim);
  const Grid& g = sim->grid;
  const double nu = 1e-3, utau = std::sqrt(nu * kShear);
  for (int j = 0; j < g.ny - 1; ++j) {
    const double delta = std::cbrt(g.dx * g.dyf[j] * g.dz);
    const double damp = 1.0 - std::exp(-g.yc[j] * utau / nu / 25.0);
    const double expected = std::pow(0.17 * delta * damp, 2) * kShear;
    EXPECT_NEAR(sim->st.nu_t(2, j, 5), expected, 1e-10 * expected) << "j = " << j;
  }
  EXPECT_LT(sim->st.nu_t(2, 0, 5), 0.5 * std::pow(0.17 * std::cbrt(g.dx * g.dyf[0] * g.dz), 2) * kShear);
}

TEST(Sgs, WaleVanishesInPureShear) {
  auto sim = make_sim(shear_case("wale", "free_slip"));
  set_shear(*sim);
  update_sgs(*sim);
  for (int j = 1; j < sim->grid.ny - 1; ++j) EXPECT_LT(std::abs(sim->st.nu_t(3, j, 3)), 1e-15);
  // A 3-D field with strain and rotation in different planes gives a non-zero WALE viscosity
  // (so the test above cannot pass with a model that returns zero everywhere).
  set_velocity(*sim, [](double, double y, double z) { return kShear * y + std::sin(6.283185307179586 * z); },
               [](double, double, double) { return 0.0; },
               [](double x, double y, double) { return y * std::cos(6.283185307179586 * x); });
  update_sgs(*sim);
  EXPECT_GT(sim->st.nu_t(3, 8, 3), 1e-8);
}

// WALE against hand values. For a linear velocity field the staggered differences and averages of
// velocity_gradient are exact, so at every cell whose stencil stays inside the domain (not next to a
// face: the ghosts of a non-periodic field are not linear) the model sees the exact gradient
// g_ab = du_a/dx_b and nu_t = (C_w Delta)^2 (Sd:Sd)^(3/2) / ((S:S)^(5/2) + (Sd:Sd)^(5/4)), with
// S = (g + g^T)/2 and Sd = (g^2 + (g^2)^T)/2 - tr(g^2)/3 I. Worked by hand for two fields:
//  (a) u = G y, v = G z, w = 0: g_01 = g_12 = G. S:S = 4 (G/2)^2 = G^2; g^2 has the single entry
//      (g^2)_02 = g_01 g_12 = G^2 and no trace, so Sd:Sd = 2 (G^2/2)^2 = G^4/2 and
//      nu_t = (C_w Delta)^2 G 2^(-3/2) / (1 + 2^(-5/4)).
//  (b) u = a y, v = b x, w = 0: g_01 = a, g_10 = b. S:S = (a + b)^2 / 2; g^2 = diag(ab, ab, 0),
//      tr/3 = 2ab/3, Sd = diag(ab/3, ab/3, -2ab/3), Sd:Sd = (2/3) (ab)^2. With a = 3, b = 1:
//      S:S = 8, Sd:Sd = 6, nu_t = (C_w Delta)^2 6^(3/2) / (8^(5/2) + 6^(5/4)). This one checks the
//      trace removal (without it Sd:Sd = 18) and the strain term of the denominator.
// C_w = 0.5 is Nicoud & Ducros' value and the documented default (docs/case-format.md), written
// here as a number: a changed default fails too. Delta = (dx dy dz)^(1/3) in 3-D, sqrt(dx dy) in
// 2-D (one cell across z).
namespace {
constexpr double kCw = 0.5;

double wale_hand_a(double delta, double shear) {
  return std::pow(kCw * delta, 2) * shear * std::pow(2.0, -1.5) / (1.0 + std::pow(2.0, -1.25));
}
double wale_hand_b(double delta) {  // a = 3, b = 1
  return std::pow(kCw * delta, 2) * std::pow(6.0, 1.5) / (std::pow(8.0, 2.5) + std::pow(6.0, 1.25));
}

// Largest relative difference between nu_t and hand(j) over the cells not next to a face.
double worst_relative(const Simulation& sim, const std::function<double(int)>& hand) {
  const Grid& g = sim.grid;
  double worst = 0.0;
  const int k0 = g.nz > 1 ? 1 : 0, k1 = g.nz > 1 ? g.nz - 1 : 1;
  for (int k = k0; k < k1; ++k)
    for (int j = 1; j < g.ny - 1; ++j)
      for (int i = 1; i < g.nx - 1; ++i) {
        const double want = hand(j);
        worst = std::max(worst, std::abs(sim.st.nu_t(i, j, k) - want) / want);
      }
  return worst;
}
}  // namespace

TEST(Sgs, WaleMatchesHandValues3d) {
  auto sim = make_sim(shear_case("wale", "free_slip"));
  const Grid& g = sim->grid;
  auto delta = [&](int j) { return std::cbrt(g.dx * g.dyf[j] * g.dz); };
  const auto zero = [](double, double, double) { return 0.0; };
  set_velocity(*sim, [](double, double y, double) { return kShear * y; },
               [](double, double, double z) { return kShear * z; }, zero);
  update_sgs(*sim);
  const double err_a = worst_relative(*sim, [&](int j) { return wale_hand_a(delta(j), kShear); });
  set_velocity(*sim, [](double, double y, double) { return 3.0 * y; }, [](double x, double, double) { return x; },
               zero);
  update_sgs(*sim);
  const double err_b = worst_relative(*sim, [&](int j) { return wale_hand_b(delta(j)); });
  std::printf("WALE 3-D hand values: largest relative error %.2e (a), %.2e (b)\n", err_a, err_b);
  // Achieved: 0 and 4.5e-16 (a few roundings in the sums and powers). 4e-15, ~9x that, leaves
  // room for other compilers' orderings; C_w x 0.9 is a 19 % change.
  EXPECT_LT(err_a, 4e-15);
  EXPECT_LT(err_b, 4e-15);
}

TEST(Sgs, WaleMatchesHandValue2d) {
  std::string toml = shear_case("wale", "free_slip");
  toml.replace(toml.find("cells = [8, 16, 8]"), 18, "cells = [8, 16, 1]");
  auto sim = make_sim(toml);
  const Grid& g = sim->grid;
  ASSERT_EQ(g.nz, 1);
  const auto zero = [](double, double, double) { return 0.0; };
  set_velocity(*sim, [](double, double y, double) { return 3.0 * y; }, [](double x, double, double) { return x; },
               zero);
  update_sgs(*sim);
  const double err = worst_relative(*sim, [&](int j) { return wale_hand_b(std::sqrt(g.dx * g.dyf[j])); });
  std::printf("WALE 2-D hand value: largest relative error %.2e\n", err);
  // Achieved: 4.4e-16; the same 4e-15 as in 3-D. The 3-D filter width here would be off by a
  // factor (dz / sqrt(dx dy))^(2/3) on nu_t, O(1) for these cells.
  EXPECT_LT(err, 4e-15);
}
