// SGS viscosity models against hand results for a uniform shear u = S y:
//  - Smagorinsky: |S| = sqrt(2 S_ij S_ij) = S, so nu_t = (C_s Delta)^2 S exactly;
//  - with van Driest damping next to a no-slip bed the length is multiplied by
//    1 - exp(-y+/A+), with u_tau = sqrt(nu S) for this profile; on every damped wall (bed, top,
//    x and z walls, not a free-slip top) with y+ to the nearest one, cell by cell (below);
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

// Van Driest damping on every wall the model damps. The Smagorinsky length is l = C_s Delta D with
// D = 1 - exp(-y+/A+), A+ = 25 (the documented default), y+ = min over the damped walls of
// (distance to that wall) u_tau / nu; a free-slip face, an inflow or an outflow is not damped. The
// friction velocity of a wall is the viscous-sublayer estimate u_tau = sqrt(nu |u_t| / d_n) from the
// tangential speed |u_t| at the first cell centre, distance d_n from the wall: per (x, z) column for
// the bed and the top (d_n = yc[0], ly - yc[ny-1]), averaged over the face with weights dyf for the x
// and z walls (d_n = dx/2, dz/2). The fields below are linear, so the face-to-centre averages the
// model takes are exact and |u_t| is the field's value at the centre.
//
// The model's nu_t with damping divided by its nu_t without (the same field, van_driest = false)
// is D^2 at every cell, next to the walls included (there the ghosts change the strain, which the
// ratio cancels). D is computed here, cell by cell, from the walls' hand friction velocities.
namespace {
constexpr double kNuVd = 1e-5, kAPlus = 25.0;

std::string van_driest_case(bool damped, const std::string& boundary) {
  return R"(
[domain]
length = [0.4, 0.2, 0.3]
gravity = 0.0
[grid]
cells = [6, 16, 12]
stretching = "tanh_both"
beta = 1.5
[fluid]
viscosity = 1.0e-5
[time]
end = 1.0
[les]
model = "smagorinsky"
van_driest = )" + std::string(damped ? "true" : "false") + R"(
[boundary]
)" + boundary;
}

double utau(double speed, double dn) { return std::sqrt(kNuVd * std::abs(speed) / dn); }

// A wall as the hand computation sees it: its friction velocity where the cell (i, j, k) is, and
// the cell's distance to it.
struct HandWall {
  const char* name;
  std::function<double(int, int, int)> utau_at, distance;
};

// Compares the damping of the model with the hand D on every cell (the difference of D^2, which lies
// in [0, 1]); also checks that every wall is the nearest one (in wall units) for some cells where
// leaving it out would change D^2 by more than 0.01, so that losing any one wall's damping fails.
void check_damping(const std::string& boundary, const Fn3& fu, const Fn3& fw, const std::vector<HandWall>& walls) {
  auto damped = make_sim(van_driest_case(true, boundary));
  auto plain = make_sim(van_driest_case(false, boundary));
  const auto zero = [](double, double, double) { return 0.0; };
  for (Simulation* s : {damped.get(), plain.get()}) {
    set_velocity(*s, fu, zero, fw);
    update_sgs(*s);
  }
  const Grid& g = damped->grid;
  auto d2_without = [&](int i, int j, int k, int skip) {
    double yp = 1e300;
    for (int w = 0; w < int(walls.size()); ++w)
      if (w != skip) yp = std::min(yp, walls[w].distance(i, j, k) * walls[w].utau_at(i, j, k) / kNuVd);
    const double dmp = 1.0 - std::exp(-yp / kAPlus);
    return dmp * dmp;
  };
  double worst = 0.0, dmin = 1.0, dmax = 0.0;
  std::vector<double> sensitivity(walls.size(), 0.0);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double undamped = plain->st.nu_t(i, j, k);
        ASSERT_GT(undamped, 0.0) << i << " " << j << " " << k;
        const double want = d2_without(i, j, k, -1);
        worst = std::max(worst, std::abs(damped->st.nu_t(i, j, k) / undamped - want));
        dmin = std::min(dmin, want);
        dmax = std::max(dmax, want);
        for (std::size_t w = 0; w < walls.size(); ++w)
          sensitivity[w] = std::max(sensitivity[w], std::abs(d2_without(i, j, k, int(w)) - want));
      }
  std::printf("van Driest: D^2 in [%.3g, %.3f], largest error of D^2 %.2e\n", dmin, dmax, worst);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    std::printf("  without the %s's damping D^2 would change by up to %.3f\n", walls[w].name, sensitivity[w]);
    EXPECT_GT(sensitivity[w], 0.01) << walls[w].name << " is nowhere the nearest wall: the test cannot see it";
  }
  // Achieved: 8.9e-16 and 7.8e-16 (the model's exp is core/fast_pow.hpp's, within an ulp or two of
  // std::exp). 5e-15 is ~6x that; losing a wall changes D^2 by up to 0.6-0.97 here, A+ x 0.9 by 0.05.
  EXPECT_LT(worst, 5e-15);
}
}  // namespace

// A duct along x: no-slip bed, top and side walls z_lo, z_hi; u = U0 + a y + b z (all positive),
// so every wall has its own friction velocity: per column (varying with z) at the bed and the
// top, face-averaged (the dyf-weighted mean over y) at the side walls.
TEST(Sgs, VanDriestDampingOnBedTopAndSideWalls) {
  const std::string boundary = R"(x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
y_lo = { type = "wall" }
y_hi = { type = "wall" }
z_lo = { type = "wall" }
z_hi = { type = "wall" }
)";
  constexpr double u0 = 0.02, a = 0.5, b = 0.2;
  auto fu = [](double, double y, double z) { return u0 + a * y + b * z; };
  auto fw = [](double, double, double) { return 0.0; };
  auto sim = make_sim(van_driest_case(true, boundary));
  const Grid g = sim->grid;
  auto zc = [g](int k) { return g.z_centre(k); };
  auto side_utau = [g, fu](double z) {  // dyf-weighted mean of the first-cell estimate over the face
    double s = 0.0;
    for (int j = 0; j < g.ny; ++j) s += utau(fu(0, g.yc[j], z), 0.5 * g.dz) * g.dyf[j];
    return s / g.ly;
  };
  const double utau_zlo = side_utau(zc(0)), utau_zhi = side_utau(zc(g.nz - 1));
  const std::vector<HandWall> walls = {
      {"bed", [=](int, int, int k) { return utau(fu(0, g.yc[0], zc(k)), g.yc[0]); },
       [=](int, int j, int) { return g.yc[j]; }},
      {"top", [=](int, int, int k) { return utau(fu(0, g.yc[g.ny - 1], zc(k)), g.ly - g.yc[g.ny - 1]); },
       [=](int, int j, int) { return g.ly - g.yc[j]; }},
      {"z_lo wall", [=](int, int, int) { return utau_zlo; }, [=](int, int, int k) { return zc(k); }},
      {"z_hi wall", [=](int, int, int) { return utau_zhi; }, [=](int, int, int k) { return g.lz - zc(k); }},
  };
  check_damping(boundary, fu, fw, walls);
}

// A box closed in x: no-slip walls x_lo, x_hi and bed, a free-slip top (not damped: the hand D
// leaves it out), periodic in z; w = W0 + a x + b y, tangential to all three walls.
TEST(Sgs, VanDriestDampingOnEndWallsNotOnFreeSlipTop) {
  const std::string boundary = R"(x_lo = { type = "wall" }
x_hi = { type = "wall" }
y_lo = { type = "wall" }
y_hi = { type = "free_slip" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)";
  constexpr double w0 = 0.02, a = 0.3, b = 0.4;
  auto fu = [](double, double, double) { return 0.0; };
  auto fw = [](double x, double y, double) { return w0 + a * x + b * y; };
  auto sim = make_sim(van_driest_case(true, boundary));
  const Grid g = sim->grid;
  auto xc = [g](int i) { return g.x_centre(i); };
  auto end_utau = [g, fw](double x) {
    double s = 0.0;
    for (int j = 0; j < g.ny; ++j) s += utau(fw(x, g.yc[j], 0), 0.5 * g.dx) * g.dyf[j];
    return s / g.ly;
  };
  const double utau_xlo = end_utau(xc(0)), utau_xhi = end_utau(xc(g.nx - 1));
  const std::vector<HandWall> walls = {
      {"bed", [=](int i, int, int) { return utau(fw(xc(i), g.yc[0], 0), g.yc[0]); },
       [=](int, int j, int) { return g.yc[j]; }},
      {"x_lo wall", [=](int, int, int) { return utau_xlo; }, [=](int i, int, int) { return xc(i); }},
      {"x_hi wall", [=](int, int, int) { return utau_xhi; }, [=](int i, int, int) { return g.lx - xc(i); }},
  };
  check_damping(boundary, fu, fw, walls);
}
