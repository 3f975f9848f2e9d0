// Verification of the Eulerian sediment classes (seed-paper eq. 4 and 8; issue 3):
//  - a settling column: a uniform suspension of 30 um quartz (Stokes) in still water; its top
//    (the front between suspension and clear water) falls at the Stokes velocity, the water below
//    stays at the initial concentration, and the bed receives w_s c0 t;
//  - an equilibrium suspension against the Rouse (1937) profile with a prescribed parabolic eddy
//    diffusivity (the transport operator is driven directly, with a bed that re-entrains what
//    settles, so that the net flux through every face vanishes at equilibrium), and its observed
//    order of accuracy;
//  - sediment mass conservation with deposition, erosion (Garcia-Parker), hindered settling, an
//    inflow and a convective outflow, for two classes at once, and positivity of every class and
//    of the deposit maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>

#include "diagnostics/diagnostics.hpp"
#include "diagnostics/sediment_diagnostics.hpp"
#include "sediment/rouse.hpp"
#include "support/flow_case.hpp"

using namespace turbid;
using namespace turbid::testing;

namespace {

// Height where the (x-averaged) concentration of scalar 0 crosses `level`, searched from the top.
double crossing_height(const Simulation& sim, double level) {
  const Grid& g = sim.grid;
  const Field& c = sim.st.c[0];
  for (int j = g.ny - 1; j > 0; --j) {
    const double hi = c(0, j, 0), lo = c(0, j - 1, 0);
    if (lo >= level && hi < level) return g.yc[j - 1] + (lo - level) / (lo - hi) * (g.yc[j] - g.yc[j - 1]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Two classes in one LES: a hindered fine silt and an eroding fine sand, with buoyancy of the
// mixture, an inflow over the whole left face, a convective outflow, side walls and a free-slip
// top.
std::string inflow_two_class_channel() {
  return R"(
[domain]
length = [0.4, 0.1, 0.04]
slope = 0.01
[grid]
cells = [32, 16, 4]
stretching = "tanh_bottom"
beta = 1.5
[time]
end = 10.0
[les]
model = "smagorinsky"
schmidt_sgs_model = "dynamic"
[[scalars]]
name = "silt"
diameter = 20.0e-6
settling_law = "schiller_naumann"
hindered = true
[[scalars]]
name = "sand"
diameter = 150.0e-6
settling_law = "ferguson_church"
erosion = true
[boundary]
x_lo = { type = "inflow", velocity = 0.25, scalars = { silt = 0.004, sand = 0.002 } }
x_hi = { type = "outflow" }
y_hi = { type = "free_slip" }
[initial]
velocity = [0.25, 0.0, 0.0]
perturbation = 0.01
)";
}

}  // namespace

TEST(SedimentSettlingColumn, FrontFallsAtTheStokesVelocity) {
  auto sim = make_sim(R"(
[domain]
length = [0.01, 0.1, 0.01]
[grid]
cells = [2, 100, 1]
[time]
end = 100.0
[les]
model = "none"
[[scalars]]
name = "quartz30"
diameter = 30.0e-6
settling_law = "stokes"
excess_density_ratio = 0.0   # passive here: the test is about settling, not the flow
diffusivity = 0.0
initial = 1.0
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)");
  // Stokes (paper eq. 8) by hand: g d^2 (rho_p - rho_w) / (18 mu), mu = nu rho_w = 9.982e-4 Pa s.
  const double ws = 9.81 * 30e-6 * 30e-6 * (2650.0 - 998.2) / (18.0 * 1e-6 * 998.2);
  ASSERT_NEAR(sim->scalars[0].settling_velocity / ws, 1.0, 1e-12);
  const double dy = 0.1 / 100, dt = 0.4 * dy / ws;
  run_to(*sim, 20.0, dt);
  const double y1 = crossing_height(*sim, 0.5);
  run_to(*sim, 60.0, dt);
  const double y2 = crossing_height(*sim, 0.5);
  std::printf("settling column: front %.5f m at 20 s, %.5f m at 60 s (exact %.5f, %.5f)\n", y1, y2, 0.1 - 20 * ws,
              0.1 - 60 * ws);
  // The front (the c = 1/2 level) after 60 s: 0.1 - 60 w_s = 0.0514 m. The TVD scheme keeps a
  // discontinuity within about two cells and conservation pins its mean position, so one cell
  // height (1e-3 m, 2 % of the 48.6 mm drop) bounds the position error (achieved -2.9e-4 m,
  // 3.5x). The speed from the two times (a 40 s, 32 mm drop): achieved +3.3e-3 (0.11 mm, a tenth
  // of a cell); 1e-2 (3x) allows the front's offset in its cell to shift by a third of a cell.
  EXPECT_NEAR(y2, 0.1 - 60.0 * ws, dy);
  EXPECT_NEAR((y1 - y2) / 40.0 / ws, 1.0, 1e-2);
  // Below the front the suspension is untouched (uniform c = 1 settles without change) to
  // round-off, and the bed receives w_s c0 t exactly (the first cell stays at c0).
  EXPECT_NEAR(sim->st.c[0](0, 10, 0), 1.0, 1e-12);
  EXPECT_NEAR(sim->st.deposit[0][0] / (ws * 60.0), 1.0, 1e-10);
  // Mass: suspended + deposit = initial, to round-off.
  const double susp = scalar_inventory(*sim, 0), bed = deposit_inventory(*sim, 0);
  EXPECT_NEAR((susp + bed) / (0.01 * 0.1 * 0.01), 1.0, 1e-12);
}

namespace {

// Steady discrete solution of settling + parabolic eddy diffusion with zero net flux through the
// bed, on ny uniform cells of a column of depth h; returns max relative error against Rouse over
// 0.1 h <= y <= 0.7 h (normalised at the cell centre nearest 0.1 h).
double rouse_error(int ny, double p_rouse) {
  const double h = 0.1, ustar = 0.01, ws = p_rouse * von_karman * ustar;
  auto sim = make_sim(R"(
[domain]
length = [0.01, 0.1, 0.01]
[grid]
cells = [2, )" + std::to_string(ny) + R"(, 1]
[time]
end = 1.0
[les]
model = "none"
[[scalars]]
name = "silt"
settling_velocity = )" + std::to_string(ws) + R"(
diffusivity = 0.0
initial = 1.0
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)");
  Simulation& s = *sim;
  const Grid& g = s.grid;
  // The prescribed eddy diffusivity K(y) = kappa u* y (1 - y/h) at the cell centres (ghosts
  // mirrored: K(-y) and K(2h - y) are the negatives; use |K| so the face means stay positive).
  Field alpha(s.ext.nx, g.ny, s.ext.nz, g.ng);
  for (int k = -g.ng; k < s.ext.nz + g.ng; ++k)
    for (int j = -g.ng; j < g.ny + g.ng; ++j)
      for (int i = -g.ng; i < s.ext.nx + g.ng; ++i)
        alpha(i, j, k) = std::abs(parabolic_eddy_diffusivity(g.yc[j], h, ustar));
  Field rhs(s.ext.nx, g.ny, s.ext.nz, g.ng);
  std::vector<double> erosion(std::size_t(s.ext.nx) * s.ext.nz), net(erosion.size());
  const double kmax = von_karman * ustar * h / 4, dy = h / ny;
  const double dt = 0.3 / (ws / dy + 2.0 * kmax / (dy * dy));
  Field& c = s.st.c[0];
  for (int it = 0; it < 2000000; ++it) {
    apply_scalar_bc(s.bnd, s.decomp, c, 0);
    for (int i = 0; i < s.ext.nx; ++i) erosion[i] = ws * c(i, 0, 0);  // the bed returns what settles
    BedExchange bed;
    bed.erosion = erosion.data();
    bed.net_deposition = net.data();
    scalar_rhs(g, s.ext, s.bnd, s.scalars[0], 0, s.st.u, s.st.v, s.st.w, alpha, c, rhs, bed);
    double change = 0.0;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < s.ext.nx; ++i) {
        c(i, j, 0) += dt * rhs(i, j, 0);
        change = std::max(change, std::abs(dt * rhs(i, j, 0)) / c(i, 0, 0));
      }
    if (change < 1e-14) break;
  }
  int ja = 0;
  while (g.yc[ja] < 0.1 * h) ++ja;
  const double a = g.yc[ja], ca = c(0, ja, 0);
  double err = 0.0;
  for (int j = ja; g.yc[j] <= 0.7 * h; ++j)
    err = std::max(err, std::abs(c(0, j, 0) / ca / rouse_profile(g.yc[j], h, a, p_rouse) - 1.0));
  return err;
}

}  // namespace

TEST(SedimentRouseEquilibrium, MatchesRouseProfileAtSecondOrder) {
  // Rouse number 0.5 (a silt in a moderately turbulent flow): c falls by a factor of ~3 between
  // 0.1 h and 0.7 h. The discrete balance w c_face = K_face dc/dy is second order where the
  // limiter is inactive (smooth, monotone profile), so the error must fall with the grid at an
  // observed order near 2 (accepted > 1.5: measured 1.66 from 32 to 64 cells and 2.07 from 64 to
  // 128; the upwind-biased
  // face value of the settling flux is limited where the profile curves most) and be below
  // 3e-3 on 64 cells (measured 1.24e-3: 2.4x) and 6e-4 on 128 (measured 2.95e-4: 2x).
  const double e32 = rouse_error(32, 0.5), e64 = rouse_error(64, 0.5), e128 = rouse_error(128, 0.5);
  std::printf("Rouse P = 0.5: max relative error %.3e (32 cells), %.3e (64), %.3e (128); orders %.2f, %.2f\n", e32,
              e64, e128, observed_order(e32, e64), observed_order(e64, e128));
  EXPECT_LT(e64, 3e-3) << "e32 " << e32 << " e64 " << e64;
  EXPECT_LT(e128, 6e-4) << "e128 " << e128;
  EXPECT_GT(observed_order(e32, e64), 1.5) << "e32 " << e32 << " e64 " << e64;
  EXPECT_GT(observed_order(e64, e128), 1.5) << "e64 " << e64 << " e128 " << e128;
}

TEST(SedimentBudget, DepositionErosionOutflowConserveMassAndStayPositive) {
  // The two-class channel (inflow_two_class_channel) with a bed that starts with a sand deposit
  // (thick in the first half, a trace of 1e-12 m in the second half, which erosion must empty
  // without going negative).
  auto sim = make_sim(inflow_two_class_channel());
  Simulation& s = *sim;
  ASSERT_EQ(s.st.deposit[1].size(), std::size_t(s.ext.nx) * s.ext.nz);
  for (int k = 0; k < s.ext.nz; ++k)
    for (int i = 0; i < s.ext.nx; ++i)
      s.st.deposit[1][std::size_t(i) + std::size_t(s.ext.nx) * k] = s.decomp.i0 + i < 16 ? 1e-3 : 1e-12;
  const double bed0 = deposit_inventory(s, 1);
  double worst_c = 0.0, worst_d = 0.0;
  for (int n = 0; n < 150; ++n) {
    advance(s, stable_dt(s));
    for (int q = 0; q < 2; ++q) {
      const Field& c = s.st.c[q];
      for (int k = 0; k < s.ext.nz; ++k)
        for (int j = 0; j < s.ext.ny; ++j)
          for (int i = 0; i < s.ext.nx; ++i) worst_c = std::min(worst_c, c(i, j, k));
      for (double d : s.st.deposit[q]) worst_d = std::min(worst_d, d);
    }
  }
  // Positivity of every class and of the deposits: exact up to round-off of the O(1e-3) values.
  EXPECT_GE(worst_c, -1e-15);
  EXPECT_GE(worst_d, 0.0);
  for (int q = 0; q < 2; ++q) {
    const ScalarBudget& b = s.st.budget[q];
    const double in = global_sum(s.decomp, b.inflow), out = global_sum(s.decomp, b.outflow),
                 dep = global_sum(s.decomp, b.deposited), ero = global_sum(s.decomp, b.eroded),
                 susp = scalar_inventory(s, q), bed = deposit_inventory(s, q) - (q == 1 ? bed0 : 0.0);
    EXPECT_GT(in, 0.0);
    EXPECT_GT(dep, 0.0);
    EXPECT_GT(out, 0.0) << "the current must reach the outlet for the test to mean anything";
    // Stage weights 1/6, 1/6, 2/3 for the fluxes and the same stage combination for the deposit
    // maps make both closures exact: only round-off (relative 1e-12 of the inflow) remains.
    const double scale = in + (q == 1 ? bed0 : 0.0);
    EXPECT_LT(std::abs(in + ero - out - dep - susp) / scale, 1e-12) << q;
    EXPECT_LT(std::abs(bed - (dep - ero)) / scale, 1e-12) << q;
    if (q == 1) {
      EXPECT_GT(ero, 1e-3 * dep) << "sand must erode";
    } else {
      EXPECT_EQ(ero, 0.0);
    }
  }
}

// After every step the scalars' ghosts must hold what a full ghost fill gives: the transport
// sweep writes the periodic x ghosts itself when one rank spans x (ScalarSweepItem::wrap_x; the
// x exchange is then skipped) and the bed and top ghost rows (y_ghosts; the y faces are then
// skipped). Checked on the periodic channel with and without implicit vertical diffusion (which
// changes the interior after the sweep, so the sweep's ghosts would be stale), and on the
// budget test's channel (an inflow, a convective outflow, side walls, an eroding class and a
// free-slip top), whose x faces fill the corners of the y ghost rows; against apply_scalar_bc
// with every face, to the last bit.
TEST(SedimentGhosts, GhostsTheSweepWritesAfterStepMatchAFullFill) {
  const std::string cases[3] = {periodic_two_class_case("", "implicit_vertical_diffusion = false"),
                                periodic_two_class_case("", "implicit_vertical_diffusion = true"),
                                inflow_two_class_channel()};
  for (int n_case = 0; n_case < 3; ++n_case) {
    const std::string& text = cases[n_case];
    auto sim = make_sim(text);
    Simulation& s = *sim;
    for (int n = 0; n < 5; ++n) advance(s, stable_dt(s));
    for (std::size_t q = 0; q < s.st.c.size(); ++q) {
      Field full = s.st.c[q];
      apply_scalar_bc(s.bnd, s.decomp, full, int(q));
      double worst = 0.0;
      for (std::size_t p = 0; p < full.a.size(); ++p) worst = std::max(worst, std::abs(full.a[p] - s.st.c[q].a[p]));
      EXPECT_EQ(worst, 0.0) << "scalar " << q << " of\n" << text;
      // and the ghosts hold something that moved: across the periodic seam, or at the bed
      EXPECT_GT(std::abs(s.st.c[q](n_case == 2 ? 0 : -1, -1, 0)), 0.0) << text;
    }
  }
}

// The step's sweep in bands of rows (StageSweeps on planes too wide for all classes at once;
// forced here on small planes by a small grid.sweep_cache_kib) against whole planes: 10 KiB cuts
// the 16 x 12 planes of the periodic channel into two bands of 6 rows, 4 KiB into six of 2 and
// 1.5 KiB into twelve of 1; the 32 x 16 planes of the inflow channel (an eroding and a hindered
// class, an inflow, a convective outflow) into five bands of 3 rows and one of 1, and into
// bands of 1 row (at 1.5 KiB each band in two groups of one class); the momentum tendencies are
// then formed band by band too. After five steps every value of every field (ghosts included),
// every deposit map and the time must agree bit for bit, and the budgets to 1e-13 (their sums
// over the bands are added in another order). A band that does not take its lowest row's y
// fluxes and slopes from the band below changes the concentrations by 1e-4-2e-3 (of up to
// 0.003), and momentum tendencies that leave out each band's lowest row change the fields by
// 1e-2 or more.
TEST(SedimentBands, StepInBandsOfRowsMatchesWholePlanes) {
  const auto with_budget = [](std::string text, const std::string& kib) {
    const std::string key = "[grid]\n";
    return text.insert(text.find(key) + key.size(), "sweep_cache_kib = " + kib + "\n");
  };
  for (const std::string& base : {periodic_two_class_case(), inflow_two_class_channel()}) {
    auto whole = make_sim(with_budget(base, "1.0e6"));
    for (int n = 0; n < 5; ++n) advance(*whole, stable_dt(*whole));
    for (const char* kib : {"10", "4", "1.5"}) {
      auto bands = make_sim(with_budget(base, kib));
      for (int n = 0; n < 5; ++n) advance(*bands, stable_dt(*bands));
      const auto diff = [](const Field& a, const Field& b) {
        double d = 0.0;
        for (std::size_t q = 0; q < a.a.size(); ++q) d = std::max(d, std::abs(a.a[q] - b.a[q]));
        return d;
      };
      const FlowState &x0 = whole->st, &x1 = bands->st;
      double field = std::max({diff(x0.u, x1.u), diff(x0.v, x1.v), diff(x0.w, x1.w)}), deposit = 0.0, budget = 0.0;
      for (std::size_t s = 0; s < whole->st.c.size(); ++s) {
        field = std::max(field, diff(whole->st.c[s], bands->st.c[s]));
        for (std::size_t q = 0; q < whole->st.deposit[s].size(); ++q)
          deposit = std::max(deposit, std::abs(whole->st.deposit[s][q] - bands->st.deposit[s][q]));
        const ScalarBudget &x = whole->st.budget[s], &y = bands->st.budget[s];
        const double scale = std::max({std::abs(x.inflow), std::abs(x.outflow), std::abs(x.deposited), 1e-300});
        budget = std::max({budget, std::abs(x.inflow - y.inflow) / scale, std::abs(x.outflow - y.outflow) / scale,
                           std::abs(x.deposited - y.deposited) / scale, std::abs(x.eroded - y.eroded) / scale});
      }
      std::printf("sweep_cache_kib = %s: fields %.1e, deposits %.1e, budgets %.1e (relative)\n", kib, field, deposit,
                  budget);
      EXPECT_EQ(field, 0.0) << kib;
      EXPECT_EQ(deposit, 0.0) << kib;
      EXPECT_EQ(bands->st.time, whole->st.time) << kib;
      EXPECT_LT(budget, 1e-13) << kib;
    }
  }
}
