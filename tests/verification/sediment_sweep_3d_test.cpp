// Verification of the 3-D fused sweep of the scalar transport (RowSweep::interior_row in
// flow/scalar_transport.cpp), which scalar_stage() takes for every row of a 3-D run (nz > 1)
// whose top y and z faces are interior; the 2-D tests never reach it:
//  - a 3-D settling column (periodic x and z, every column interior in x and z) through the full
//    step: the front falls at the Stokes velocity, the suspension below stays at c0 and every
//    bed column receives w_s c0 t;
//  - the same column with Richardson-Zaki hindered settling at c0 = 0.1: the front falls at
//    w0 (1 - c0)^n and the bed receives w0 (1 - c0)^n c0 t;
//  - the fused stage update against the general (unfused) path, scalar_rhs, on random 3-D states
//    (velocities of both signs, SGS diffusivity, hindrance factors, erosion, inflow and outflow,
//    periodic and wall x and z faces, the three SSP-RK3 stage weights): equal to round-off;
//    also with the diffusivity given as a scale times a field (ScalarSweepItem::alpha_scale);
//  - the bed equilibrium c_b = E_s F of an eroding class, clear-water and hindered.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "diagnostics/diagnostics.hpp"
#include "diagnostics/sediment_diagnostics.hpp"
#include "sediment/settling.hpp"
#include "support/flow_case.hpp"

using namespace turbid;
using namespace turbid::testing;

namespace {

// Height where column (i, k) of scalar 0 crosses `level`, searched from the top (NaN: none).
double column_crossing(const Simulation& sim, int i, int k, double level) {
  const Grid& g = sim.grid;
  const Field& c = sim.st.c[0];
  for (int j = g.ny - 1; j > 0; --j) {
    const double hi = c(i, j, k), lo = c(i, j - 1, k);
    if (lo >= level && hi < level) return g.yc[j - 1] + (lo - level) / (lo - hi) * (g.yc[j] - g.yc[j - 1]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The front of every column: lowest and highest crossing of `level` over the (x, z) columns.
struct FrontRange {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
};
FrontRange front_range(const Simulation& sim, double level) {
  FrontRange f;
  for (int k = 0; k < sim.ext.nz; ++k)
    for (int i = 0; i < sim.ext.nx; ++i) {
      const double y = column_crossing(sim, i, k, level);
      f.lo = std::isnan(y) ? -1.0 : std::min(f.lo, y);  // a column without a front fails below
      f.hi = std::isnan(y) ? 1e30 : std::max(f.hi, y);
    }
  return f;
}

// Largest |c / c0 - 1| over the cells whose centre lies below y_max, and the largest c / c0 of
// the whole domain.
void suspension_error(const Simulation& sim, double c0, double y_max, double& below, double& peak) {
  const Field& c = sim.st.c[0];
  below = 0.0;
  peak = 0.0;
  for (int k = 0; k < sim.ext.nz; ++k)
    for (int j = 0; j < sim.ext.ny; ++j)
      for (int i = 0; i < sim.ext.nx; ++i) {
        if (sim.grid.yc[j] < y_max) below = std::max(below, std::abs(c(i, j, k) / c0 - 1.0));
        peak = std::max(peak, c(i, j, k) / c0);
      }
}

// Largest |D / expected - 1| over the bed columns of scalar 0, and the spread max D - min D
// relative to expected.
void deposit_error(const Simulation& sim, double expected, double& err, double& spread) {
  const std::vector<double>& d = sim.st.deposit[0];
  err = 0.0;
  double lo = d[0], hi = d[0];
  for (double v : d) {
    err = std::max(err, std::abs(v / expected - 1.0));
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  spread = (hi - lo) / expected;
}

// A 3-D still-water column of 30 um Stokes quartz, 8 x 100 x 6 cells of 1 mm, periodic x and z
// (no x or z boundary face, so every row but the top one is swept by the fused path), passive
// (excess_density_ratio = 0, no SGS model: the flow stays at rest to round-off).
std::string column_case(double c0, bool hindered) {
  return R"(
[domain]
length = [0.008, 0.1, 0.006]
[grid]
cells = [8, 100, 6]
[time]
end = 100.0
[les]
model = "none"
[[scalars]]
name = "quartz30"
diameter = 30.0e-6
settling_law = "stokes"
excess_density_ratio = 0.0
diffusivity = 0.0
hindered = )" + std::string(hindered ? "true" : "false") + R"(
initial = )" + std::to_string(c0) + R"(
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)";
}

constexpr double kDepth = 0.1, kDy = 1e-3, kBedArea = 0.008 * 0.006;

// Stokes (paper eq. 8) by hand: g d^2 (rho_p - rho_w) / (18 mu), mu = nu rho_w = 9.982e-4 Pa s.
const double kStokes30 = 9.81 * 30e-6 * 30e-6 * (2650.0 - 998.2) / (18.0 * 1e-6 * 998.2);

}  // namespace

// Uniform suspension c0 = 0.01 of Stokes quartz (w_s = 8.12e-4 m/s) in a 3-D periodic box,
// advanced by the full SSP-RK3 step (advance(), so scalar_stage's fused 3-D path sweeps all rows
// below the top one), dt = 0.4 dy / w_s. Compared with the exact solution of dc/dt = w_s dc/dy:
//  - the c = c0/2 level of every column at H - w_s t (t = 60 s) within one cell (1 mm, 2 % of
//    the 48.7 mm drop: the limiter smears the front over a few cells, but conservation pins its
//    mean position; measured 0.29 mm low), all columns alike to 1e-12 m (nothing varies in x or
//    z; measured 0), and the speed from the two times (20 s and 60 s) within 2 % (0.5 %);
//  - below the front (centres more than ten cells under the exact front: the van Leer profile of
//    this contact discontinuity spreads as it travels, and after 49 cells it departs from c0 by
//    2e-12 eight cells below the exact front, by exactly 0 from ten) c = c0 to 1e-12 relative,
//    and c <= c0 (1 + 1e-12) everywhere: uniform c settles without change (the slopes vanish
//    and the face fluxes in and out of a cell are the same product w_s c0), so only round-off
//    remains (measured 0);
//  - every bed column's deposit D = w_s c0 t to 1e-12 relative (the first cell stays at c0, so
//    the bed flux w_s c0 is exact each stage; the 122 steps accumulate round-off of ~1e-14),
//    the bed budget to the same, and suspended + deposit = initial to 1e-12.
TEST(Sweep3dSettlingColumn, FrontFallsAtTheStokesVelocityInEveryColumn) {
  const double c0 = 0.01;
  auto sim = make_sim(column_case(c0, false));
  Simulation& s = *sim;
  ASSERT_FALSE(s.ext.two_d);
  ASSERT_EQ(s.ext.nz, 6);
  const double ws = kStokes30;
  ASSERT_NEAR(s.scalars[0].settling_velocity / ws, 1.0, 1e-12);
  ASSERT_EQ(s.scalars[0].hindered_exponent, 0.0);
  const double dt = 0.4 * kDy / ws;
  run_to(s, 20.0, dt);
  const FrontRange f1 = front_range(s, 0.5 * c0);
  run_to(s, 60.0, dt);
  const FrontRange f2 = front_range(s, 0.5 * c0);
  const double t = s.st.time, exact2 = kDepth - ws * t;
  double below = 0.0, peak = 0.0, dep_err = 0.0, dep_spread = 0.0;
  suspension_error(s, c0, exact2 - 10.0 * kDy, below, peak);
  deposit_error(s, ws * c0 * t, dep_err, dep_spread);
  const double budget_dep = s.st.budget[0].deposited / (ws * c0 * t * kBedArea);
  const double mass = (scalar_inventory(s, 0) + deposit_inventory(s, 0)) / (c0 * kBedArea * kDepth);
  std::printf("3-D settling column: front %.5f m at 20 s, %.5f m at 60 s (exact %.5f, %.5f), column spread %.1e m\n",
              f1.lo, f2.lo, kDepth - 20.0 * ws, exact2, std::max(f1.hi - f1.lo, f2.hi - f2.lo));
  std::printf("  below the front max |c/c0 - 1| = %.2e, max c/c0 = %.15f; deposit error %.2e (spread %.1e), "
              "budget %.2e, mass %.2e\n",
              below, peak, dep_err, dep_spread, budget_dep - 1.0, mass - 1.0);
  EXPECT_NEAR(f2.lo, exact2, kDy);
  EXPECT_NEAR(f2.hi, exact2, kDy);
  EXPECT_LT(f1.hi - f1.lo, 1e-12);
  EXPECT_LT(f2.hi - f2.lo, 1e-12);
  EXPECT_NEAR((f1.lo - f2.lo) / 40.0 / ws, 1.0, 0.02);
  EXPECT_LT(below, 1e-12);
  EXPECT_LT(peak, 1.0 + 1e-12);
  EXPECT_LT(dep_err, 1e-12);
  EXPECT_LT(dep_spread, 1e-12);
  EXPECT_NEAR(budget_dep, 1.0, 1e-12);
  EXPECT_NEAR(mass, 1.0, 1e-12);
}

// The same column at c0 = 0.1 with hindered = true: Richardson-Zaki with n = 4.65 (Re_p =
// w0 d / nu = 0.024 <= 0.2), so the suspension settles at w = w0 (1 - c0)^n = 0.6127 w0. Kynch
// (1952): the top of a uniform suspension over clear water is a shock moving at
// f(c0) / c0 = w0 (1 - c0)^n (f(c) = w0 c (1 - c)^n). The bed flux of each stage is
// w0 h c_first with h the factor the step formed from c^n of the first cell (classes.hpp:
// update_stage_sums at the first stage only); the first cell receives w0 h(c0) c0 through its
// top face (the face factor is min(h(c0), h(c0))) and loses the same through the bed, bit for
// bit, so it stays at c0 and D = w0 (1 - c0)^n c0 t exactly while the front is above the bed
// (the kernel's pow_unit differs from std::pow by a few 1e-16). Tolerances:
//  - front (c = c0/2) of every column at H - w0 (1 - c0)^n t within one cell (1 mm of a
//    29.8 mm drop at 60 s), and its speed from 20 s to 60 s within 2 %; without the hindrance
//    (w0) it would be 18.9 mm lower;
//  - more than ten cells below the exact front c = c0 to 1e-12 (measured 0; this shock stays
//    within four cells), and c <= c0 (1 + 1e-12) anywhere (measured 0 excess): with the smaller
//    of the two cells' factors on each face (that of the larger c) a partly filled front cell
//    passes its sediment down at no more than w0 h(c0) c, which the cell below passes on at
//    w0 h(c0) c0, so nothing piles up under the front. The larger factor (max) lets the front
//    cell drain at w0 h(c) > w0 h(c0) and raises the cell below it by about 1 % above c0
//    (measured 1.0104 c0), which the bound catches; the front position moves by only 0.05 mm
//    then, well within the one-cell tolerance, as conservation pins it;
//  - every column's deposit to 1e-12 relative (measured 3e-15) at 20 s and 60 s. A bed
//    without its hindrance factor takes w0 c_first, 63 % more at first, until the first cells
//    have drained to about (1 - c0)^n c0 (measured: deposit 3.9 % too large at 20 s, c 39 %
//    below c0 near the bed).
TEST(Sweep3dHinderedSettlingColumn, FrontAndDepositAtTheRichardsonZakiSpeed) {
  const double c0 = 0.1;
  auto sim = make_sim(column_case(c0, true));
  Simulation& s = *sim;
  ASSERT_FALSE(s.ext.two_d);
  const double w0 = kStokes30;
  ASSERT_NEAR(s.scalars[0].settling_velocity / w0, 1.0, 1e-12);
  const double re_p = w0 * 30e-6 / 1e-6;
  const double n = s.scalars[0].hindered_exponent;
  ASSERT_EQ(n, RichardsonZaki::exponent(re_p));
  ASSERT_EQ(n, 4.65);
  const double h = std::pow(1.0 - c0, n), wh = w0 * h;
  const double dt = 0.4 * kDy / w0;
  run_to(s, 20.0, dt);
  const FrontRange f1 = front_range(s, 0.5 * c0);
  double dep_err1 = 0.0, dep_spread1 = 0.0;
  deposit_error(s, wh * c0 * s.st.time, dep_err1, dep_spread1);
  run_to(s, 60.0, dt);
  const FrontRange f2 = front_range(s, 0.5 * c0);
  const double t = s.st.time, exact2 = kDepth - wh * t;
  double below = 0.0, peak = 0.0, dep_err = 0.0, dep_spread = 0.0;
  suspension_error(s, c0, exact2 - 10.0 * kDy, below, peak);
  deposit_error(s, wh * c0 * t, dep_err, dep_spread);
  const double budget_dep = s.st.budget[0].deposited / (wh * c0 * t * kBedArea);
  const double mass = (scalar_inventory(s, 0) + deposit_inventory(s, 0)) / (c0 * kBedArea * kDepth);
  std::printf("3-D hindered column (n = %.2f, (1-c0)^n = %.5f): front %.5f m at 20 s, %.5f m at 60 s (exact %.5f, "
              "%.5f), speed %.4f w0 (exact %.4f)\n",
              n, h, f1.lo, f2.lo, kDepth - 20.0 * wh, exact2, (f1.lo - f2.lo) / 40.0 / w0, h);
  std::printf("  below the front max |c/c0 - 1| = %.2e, max c/c0 = %.15f; deposit error %.2e at 20 s, %.2e at 60 s "
              "(spread %.1e), budget %.2e, mass %.2e\n",
              below, peak, dep_err1, dep_err, dep_spread, budget_dep - 1.0, mass - 1.0);
  EXPECT_NEAR(f2.lo, exact2, kDy);
  EXPECT_NEAR(f2.hi, exact2, kDy);
  EXPECT_LT(f2.hi - f2.lo, 1e-12);
  EXPECT_NEAR((f1.lo - f2.lo) / 40.0 / wh, 1.0, 0.02);
  EXPECT_LT(below, 1e-12);
  EXPECT_LT(peak, 1.0 + 1e-12);
  EXPECT_LT(dep_err1, 1e-12);
  EXPECT_LT(dep_err, 1e-12);
  EXPECT_LT(dep_spread, 1e-12);
  EXPECT_NEAR(budget_dep, 1.0, 1e-12);
  EXPECT_NEAR(mass, 1.0, 1e-12);
}

namespace {

// Uniform random numbers in [0, 1) from the 53 high bits (the same on every platform).
struct Uniform {
  std::mt19937_64 gen;
  explicit Uniform(std::uint64_t seed) : gen(seed) {}
  double operator()() { return double(gen() >> 11) * 0x1.0p-53; }
  double operator()(double lo, double hi) { return lo + (hi - lo) * (*this)(); }
};

struct PathDifference {
  double field = 0.0, net = 0.0, flux = 0.0;  // max relative differences
  double change = 0.0;                         // max |out - c| / max c: the update is not trivial
  double in_place = 0.0;                       // max |fused in place - fused into another field|
  double interleaved = 0.0;                    // max |scalar_stages - scalar_stage one by one|
  double tiled_flux = 0.0;                     // the same for the flux sums in tiles of rows, relative
  double tiled_ghosts = 0.0;                   // max |tiled - whole rows|, ghosts the sweep writes
  double scaled = 0.0;  // max |alpha_scale 1 / 0.7 on 0.7 alpha - alpha itself| / max c
  BoundaryFlux bf;                             // the fused path's fluxes
};

// One random state on the simulation's grid and boundaries, then every combination of stage
// weights, hindrance, erosion and implicit vertical diffusion: the fused scalar_stage against
// a c0 + b (c + dt rhs) with rhs from scalar_rhs (the general path, which never calls
// interior_row). Returns the worst differences.
PathDifference compare_paths(Simulation& s, std::uint64_t seed, int& cases) {
  const Grid& g = s.grid;
  const Decomp& d = s.decomp;
  const Extents& e = s.ext;
  Uniform rnd(seed);
  const double ws = 1e-3, umax = 2e-3;  // settling speed, velocity scale [m/s]
  double hmin = std::min(g.dx, g.dz);
  for (int j = 0; j < g.ny; ++j) hmin = std::min(hmin, g.dyf[j]);
  const double kap = 0.05 * umax * hmin, dt = 0.3 * hmin / (umax + ws);
  // Velocities of both signs (not divergence-free), v from -1.5 w_s to 1.5 w_s so that v - w_s h
  // takes both signs on the y faces; the boundary values and ghosts from the boundary fill.
  for (int k = 0; k < e.nz; ++k)
    for (int j = 0; j < e.ny; ++j)
      for (int i = 0; i < e.nx; ++i) {
        s.st.u(i, j, k) = rnd(-umax, umax);
        s.st.v(i, j, k) = j < e.ny - 1 ? rnd(-1.5 * ws, 1.5 * ws) : 0.0;
        s.st.w(i, j, k) = rnd(-umax, umax);
      }
  apply_velocity_bc(s.bnd, d, s.st.u, s.st.v, s.st.w, s.st.outflow_velocity);
  // Concentrations with about one cell in six exactly zero (clear water; slopes and hindrance
  // factors at their limits), the stage-start values c0, a second solid class (the total
  // solids of the hindrance factors), and a positive SGS diffusivity up to 4 kappa.
  const Field& like = s.st.c[0];
  Field c(like.nx, like.ny, like.nz, like.ng), c_start = c, other = c, alpha = c, hf = c;
  for (int k = 0; k < e.nz; ++k)
    for (int j = 0; j < e.ny; ++j)
      for (int i = 0; i < e.nx; ++i) {
        c(i, j, k) = rnd() < 1.0 / 6.0 ? 0.0 : rnd(0.0, 0.3);
        c_start(i, j, k) = rnd(0.0, 0.3);
        other(i, j, k) = rnd(0.0, 0.1);
        alpha(i, j, k) = rnd(0.0, 4.0 * kap);
      }
  apply_scalar_bc(s.bnd, d, c, 0);
  apply_scalar_bc(s.bnd, d, c_start, 0);
  apply_scalar_bc(s.bnd, d, other, 0);
  apply_neumann_bc(s.bnd, d, alpha);
  const double n_rz = 4.65;
  for (std::size_t q = 0; q < c.a.size(); ++q) hf.a[q] = hindrance(c.a[q] + other.a[q], n_rz);  // as update_stage_sums
  std::vector<double> erosion(std::size_t(e.nx) * e.nz);
  for (double& x : erosion) x = rnd(0.0, 0.2 * ws);
  double cmax = 0.0;
  for (int k = 0; k < e.nz; ++k)
    for (int j = 0; j < e.ny; ++j)
      for (int i = 0; i < e.nx; ++i) cmax = std::max(cmax, std::max(c(i, j, k), c_start(i, j, k)));

  PathDifference worst;
  const StageUpdate stages[3] = {{0.0, 1.0, dt}, {0.75, 0.25, dt}, {1.0 / 3.0, 2.0 / 3.0, dt}};
  for (const StageUpdate& st : stages)
    for (bool hindered : {false, true})
      for (bool eroding : {false, true})
        for (bool implicit : {false, true}) {
          const ScalarParams p{kap, ws, hindered ? n_rz : 0.0, implicit};
          std::vector<double> net_fused(erosion.size(), -1.0), net_general(erosion.size(), -2.0);
          BedExchange bed;
          bed.hindrance = hindered ? &hf : nullptr;
          bed.erosion = eroding ? erosion.data() : nullptr;
          bed.net_deposition = net_fused.data();
          Field out(like.nx, like.ny, like.nz, like.ng), rhs = out;
          const ScalarSweepItem item{&p, 0, &c, &c_start, &out, bed, false};
          const BoundaryFlux bf_f = scalar_stage(g, e, s.bnd, s.st.u, s.st.v, s.st.w, alpha, item, st);
          // The diffusivity read as a scale times a field (a constant Sc_t: nu_t and 1 / Sc_t):
          // the same to round-off as the field alpha itself (the same sum, rounded otherwise).
          {
            Field part = alpha, scaled(like.nx, like.ny, like.nz, like.ng);
            for (double& x : part.a) x *= 0.7;
            ScalarSweepItem item_s{&p, 0, &c, &c_start, &scaled, bed, false};
            item_s.alpha_scale = 1.0 / 0.7;
            std::vector<double> net_s(erosion.size());
            item_s.bed.net_deposition = net_s.data();
            scalar_stage(g, e, s.bnd, s.st.u, s.st.v, s.st.w, part, item_s, st);
            for (int k = 0; k < e.nz; ++k)
              for (int j = 0; j < e.ny; ++j)
                for (int i = 0; i < e.nx; ++i)
                  worst.scaled = std::max(worst.scaled, std::abs(scaled(i, j, k) - out(i, j, k)) / cmax);
          }
          // The same stage written over its input (as the step does at its second and third
          // stages): the sweep reads each row of c before it writes it, so nothing changes.
          Field in_place = c;
          std::vector<double> net_in_place(erosion.size(), -3.0);
          bed.net_deposition = net_in_place.data();
          const ScalarSweepItem item_in_place{&p, 0, &in_place, &c_start, &in_place, bed, false};
          const BoundaryFlux bf_i = scalar_stage(g, e, s.bnd, s.st.u, s.st.v, s.st.w, alpha, item_in_place, st);
          for (int k = 0; k < e.nz; ++k)
            for (int j = 0; j < e.ny; ++j)
              for (int i = 0; i < e.nx; ++i)
                worst.in_place = std::max(worst.in_place, std::abs(in_place(i, j, k) - out(i, j, k)));
          for (std::size_t q = 0; q < erosion.size(); ++q)
            worst.in_place = std::max(worst.in_place, std::abs(net_in_place[q] - net_fused[q]));
          worst.in_place = std::max({worst.in_place, std::abs(bf_i.inflow - bf_f.inflow),
                                     std::abs(bf_i.outflow - bf_f.outflow), std::abs(bf_i.deposited - bf_f.deposited),
                                     std::abs(bf_i.eroded - bf_f.eroded)});
          // Two scalars in one interleaved call (scalar_stages, as the step sweeps its classes):
          // this one in place, and a second with other data (c and c0 swapped, no bed
          // exchange) into another field, each against its own scalar_stage.
          // Also in tiles of 4 and 3 rows (the last one lower; the y stencil of a tile's lowest
          // row reaches into the tile below, written in place by then).
          for (const auto& [group, tile] : {std::pair{2, 0}, {1, 0}, {2, 4}, {1, 4}, {2, 3}}) {
            Field both_a = c, both_b(like.nx, like.ny, like.nz, like.ng), single_b = both_b;
            std::vector<double> net_a(erosion.size(), -4.0);
            BedExchange bed_a = bed;
            bed_a.net_deposition = net_a.data();
            const std::vector<ScalarSweepItem> items{{&p, 0, &both_a, &c_start, &both_a, bed_a, false},
                                                     {&p, 0, &c_start, &c, &both_b, {}, false}};
            std::vector<BoundaryFlux> fl;
            scalar_stages(g, e, s.bnd, s.st.u, s.st.v, s.st.w, alpha, items, st, fl, {group, tile});
            const ScalarSweepItem item_b{&p, 0, &c_start, &c, &single_b, {}, false};
            const BoundaryFlux bf_b = scalar_stage(g, e, s.bnd, s.st.u, s.st.v, s.st.w, alpha, item_b, st);
            double& w = worst.interleaved;
            for (int k = 0; k < e.nz; ++k)
              for (int j = 0; j < e.ny; ++j)
                for (int i = 0; i < e.nx; ++i)
                  w = std::max({w, std::abs(both_a(i, j, k) - out(i, j, k)), std::abs(both_b(i, j, k) - single_b(i, j, k))});
            for (std::size_t q = 0; q < erosion.size(); ++q) w = std::max(w, std::abs(net_a[q] - net_fused[q]));
            for (const auto& [x, y] : {std::pair{fl[0], bf_f}, std::pair{fl[1], bf_b}}) {
              const double d = std::max({std::abs(x.inflow - y.inflow), std::abs(x.outflow - y.outflow),
                                         std::abs(x.deposited - y.deposited), std::abs(x.eroded - y.eroded)});
              const double scale = std::max({std::abs(y.inflow), std::abs(y.outflow), std::abs(y.deposited),
                                             std::abs(y.eroded), 1e-300});
              if (tile == 0) w = std::max(w, d);
              else worst.tiled_flux = std::max(worst.tiled_flux, d / scale);
            }
          }
          // The ghosts the sweep fills itself (the periodic x wrap where one rank spans a
          // periodic x, and the bed and top ghost rows), in place: in tiles of 4
          // rows against whole planes, every point of the arrays.
          {
            const bool wrap = s.decomp.px == 1 && s.decomp.periodic_x;
            Field whole = c, tiles = c;
            std::vector<BoundaryFlux> fl;
            for (Field* f : {&whole, &tiles}) {
              const std::vector<ScalarSweepItem> items{{&p, 0, f, &c_start, f, bed, wrap, true}};
              scalar_stages(g, e, s.bnd, s.st.u, s.st.v, s.st.w, alpha, items, st, fl, {1, f == &whole ? 0 : 4});
            }
            for (std::size_t q = 0; q < whole.a.size(); ++q)
              worst.tiled_ghosts = std::max(worst.tiled_ghosts, std::abs(whole.a[q] - tiles.a[q]));
          }
          bed.net_deposition = net_general.data();
          const BoundaryFlux bf_g = scalar_rhs(g, e, s.bnd, p, 0, s.st.u, s.st.v, s.st.w, alpha, c, rhs, bed);
          double diff = 0.0, change = 0.0;
          for (int k = 0; k < e.nz; ++k)
            for (int j = 0; j < e.ny; ++j)
              for (int i = 0; i < e.nx; ++i) {
                const double r = rhs(i, j, k);
                const double expect = st.a != 0.0 ? st.a * c_start(i, j, k) + st.b * (c(i, j, k) + st.dt * r)
                                                  : st.b * (c(i, j, k) + st.dt * r);
                diff = std::max(diff, std::abs(out(i, j, k) - expect));
                change = std::max(change, std::abs(st.dt * r));
              }
          double net_diff = 0.0, net_scale = 0.0;
          for (std::size_t q = 0; q < erosion.size(); ++q) {
            net_diff = std::max(net_diff, std::abs(net_fused[q] - net_general[q]));
            net_scale = std::max(net_scale, std::abs(net_general[q]));
          }
          const double fl[4] = {bf_f.inflow - bf_g.inflow, bf_f.outflow - bf_g.outflow, bf_f.deposited - bf_g.deposited,
                                bf_f.eroded - bf_g.eroded};
          const double fscale = std::max({std::abs(bf_g.inflow), std::abs(bf_g.outflow), std::abs(bf_g.deposited),
                                          std::abs(bf_g.eroded)});
          double fdiff = 0.0;
          for (double x : fl) fdiff = std::max(fdiff, std::abs(x));
          worst.field = std::max(worst.field, diff / cmax);
          worst.net = std::max(worst.net, net_diff / net_scale);
          worst.flux = std::max(worst.flux, fdiff / fscale);
          worst.change = std::max(worst.change, change / cmax);
          if (hindered && eroding && st.a == 0.0 && !implicit) worst.bf = bf_f;
          ++cases;
        }
  return worst;
}

// A settling class on a grid stretched towards the bed (no SGS model), with the given boundary
// table lines.
std::string settling_case(const std::string& length, const std::string& cells, const std::string& beta,
                          const std::string& boundary) {
  return "[domain]\nlength = " + length + "\n[grid]\ncells = " + cells + "\nstretching = \"tanh_bottom\"\nbeta = " +
         beta + R"(
[time]
end = 1.0
[les]
model = "none"
[[scalars]]
name = "c"
settling_velocity = 1.0e-3
[boundary]
)" + boundary;
}

// The same in a channel with an inflow at x_lo, an outflow at x_hi, a free-slip top and walls
// at z (or a 2-D one with one cell in z).
std::string open_channel(const std::string& length, const std::string& cells) {
  return settling_case(length, cells, "1.2", R"(x_lo = { type = "inflow", velocity = 0.002, scalars = { c = 0.2 } }
x_hi = { type = "outflow" }
y_hi = { type = "free_slip" }
)");
}

}  // namespace

// The fused 3-D sweep (interior_row) does, operation for operation, the arithmetic of the
// general path (scalar_transport.cpp says so): compared with a c0 + b (c + dt rhs), rhs from
// scalar_rhs, on random states (c in [0, 0.3] with one cell in six exactly 0, random u, v, w of
// both signs and not divergence-free, SGS diffusivity up to 4 kappa, Richardson-Zaki factors
// from c plus a second solid class, random erosion), for the three SSP-RK3 stage weights
// (a = 0, 3/4, 1/3), with and without hindrance, erosion and implicit vertical diffusion, on
// two stretched 3-D grids with the bed below and a wall or free-slip top: (1) periodic x and z
// (every row but the top one fused, the last plane's z faces periodic; nx = 13, so each fused
// row has three groups of four cells and a one-cell scalar tail); (2) an inflow face at x_lo, an
// outflow at x_hi and walls at z (nx = 9: the x boundary fluxes enter the fused rows at the first
// group and in the tail, which holds the last cell; the last plane takes the general path). Tolerance 1e-13 of max c for the stage values and relative for the
// net-deposition maps and the boundary-flux sums: the same operations in the same order, up to
// how the compiler contracts and vectorises the two loops (measured 1.9e-16 of max c, one ulp,
// for the stage values, exactly 0 for the maps and fluxes, which both paths form in the same
// code). A missing or wrong term of the fused sweep (the settling speed, the face's hindrance
// factor, the z fluxes) changes stage values by 5-10 % of max c. The changes dt rhs are checked
// to be O(max c) (measured 0.26-0.39) so that the comparison is not vacuous. Each case is also
// swept in place (out = c, as the step's second and third stages), which must give the same
// stage values, maps and fluxes bit for bit: a kernel that read a row it has already written
// (e.g. the lower y face's slope formed from the row below instead of kept from it, exact
// otherwise) differs by 1e-3 of max c. And each case is swept once more together with a second
// scalar of other data in one scalar_stages call (the two sweeps interleaved plane by plane, the
// first in place; then in two groups of one), which must give each scalar's single-sweep
// results bit for bit; and in tiles of 4 or 3 rows (StageSweeps on wide planes), which must
// give the same stage values and maps bit for bit and the flux sums to 1e-14 (added in another
// order), and, swept in place with the periodic x wrap and the bed and top ghost rows written by
// the sweep, every ghost value bit for bit. (Tiles that form their lowest row's y fluxes and
// slopes from c after the tile below wrote it in place differ by ~4e-3 of max c.)
TEST(Sweep3dFusedPath, MatchesTheGeneralPathOnRandomStates) {
  const std::string periodic = settling_case("[0.0325, 0.02, 0.024]", "[13, 10, 8]", "1.5", kPeriodicXZ);
  const std::string open = open_channel("[0.027, 0.02, 0.021]", "[9, 11, 7]");
  int cases = 0;
  for (const auto& [name, toml] : {std::pair{"periodic x, z", periodic}, std::pair{"inflow/outflow x, wall z", open}}) {
    auto sim = make_sim(toml);
    ASSERT_FALSE(sim->ext.two_d);
    for (std::uint64_t seed : {1u, 2u}) {
      const PathDifference w = compare_paths(*sim, seed, cases);
      std::printf("fused vs general path (%s, seed %d): stage values %.2e, net deposition %.2e, boundary fluxes "
                  "%.2e, in place %.1e, interleaved %.1e, scaled alpha %.1e, tiles: fluxes %.1e, ghosts %.1e "
                  "(max |dt rhs| / max c = %.2f; in %.3e out %.3e dep %.3e ero %.3e m3/s)\n",
                  name, int(seed), w.field, w.net, w.flux, w.in_place, w.interleaved, w.scaled, w.tiled_flux,
                  w.tiled_ghosts, w.change, w.bf.inflow, w.bf.outflow, w.bf.deposited, w.bf.eroded);
      EXPECT_EQ(w.in_place, 0.0) << name;
      EXPECT_EQ(w.interleaved, 0.0) << name;
      EXPECT_LT(w.tiled_flux, 1e-14) << name;
      EXPECT_EQ(w.tiled_ghosts, 0.0) << name;
      EXPECT_LT(w.scaled, 1e-13) << name;
      EXPECT_LT(w.field, 1e-13) << name;
      EXPECT_LT(w.net, 1e-13) << name;
      EXPECT_LT(w.flux, 1e-13) << name;
      EXPECT_GT(w.change, 0.05) << name;
      EXPECT_GT(w.bf.deposited, 0.0);
      EXPECT_GT(w.bf.eroded, 0.0);
      if (std::string(name) != "periodic x, z") {
        EXPECT_GT(w.bf.inflow, 0.0);
        EXPECT_NE(w.bf.outflow, 0.0);
      }
    }
  }
  EXPECT_EQ(cases, 2 * 2 * 24);
}

// The 2-D sweep (nz = 1, no z fluxes, every row on the general path) against the same reference,
// and in place against into another field, on a stretched 2-D grid with an inflow and an outflow:
// the same tolerances as above.
TEST(SweepTwoD, MatchesTheGeneralPathAndRunsInPlace) {
  auto sim = make_sim(open_channel("[0.027, 0.02, 1.0]", "[13, 11, 1]"));
  ASSERT_TRUE(sim->ext.two_d);
  int cases = 0;
  for (std::uint64_t seed : {3u, 4u}) {
    const PathDifference w = compare_paths(*sim, seed, cases);
    std::printf("2-D sweep vs general path (seed %d): stage values %.2e, in place %.1e, scaled alpha %.1e "
                "(max |dt rhs| / max c = %.2f)\n",
                int(seed), w.field, w.in_place, w.scaled, w.change);
    EXPECT_EQ(w.in_place, 0.0);
    EXPECT_LT(w.scaled, 1e-13);
    EXPECT_LT(w.field, 1e-13);
    EXPECT_LT(w.net, 1e-13);
    EXPECT_LT(w.flux, 1e-13);
    EXPECT_GT(w.change, 0.05);
    EXPECT_GT(w.bf.inflow, 0.0);
  }
  EXPECT_EQ(cases, 2 * 24);
}

// The step forms the momentum tendencies plane by plane, each plane just before the scalar
// sweep of that plane, which with one class overwrites the buoyancy field in place
// (solver/step.cpp). That is exact only if the tendencies of plane k read the buoyancy of plane k
// alone. Checked on a stretched 3-D grid with random u, v, w, nu_t and buoyancy, SGS viscosity on
// and gravity with an x component: momentum_rhs over planes [k, k + 1), with every other plane of
// the buoyancy field set to NaN, must give the tendencies of plane k of the full call bit for
// bit, for every k. A kernel that read the buoyancy of plane k + 1 or k - 1 gives NaN there.
TEST(MomentumPlanes, EachPlaneReadsItsOwnBuoyancyPlaneOnly) {
  auto sim = make_sim(settling_case("[0.03, 0.02, 0.024]", "[10, 9, 6]", "1.5", R"(x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)"));
  const Extents& e = sim->ext;
  ASSERT_FALSE(e.two_d);
  Uniform rnd(7);
  FlowState& st = sim->st;
  Field rho = st.c[0];
  for (Field* f : {&st.u, &st.v, &st.w, &st.nu_t, &rho})
    for (double& x : f->a) x = rnd(-1e-3, 1e-3);
  for (double& x : st.nu_t.a) x = std::abs(x) * 1e-3;
  MomentumParams p = sim->momentum;
  p.constant_viscosity = false;
  p.gravity[0] = 0.1;
  EdgeViscosity ev;
  update_edge_viscosity(e, p.nu, st.nu_t, ev);
  p.edges = &ev;
  const Buoyancy b{&rho, 1.6};
  Field fu = st.u, fv = st.v, fw = st.w;
  momentum_rhs(sim->grid, e, p, st.u, st.v, st.w, st.nu_t, b, fu, fv, fw);
  double worst = 0.0;
  int compared = 0;
  for (int k = 0; k < e.nz; ++k) {
    Field only_k = rho;
    for (int kk = -only_k.ng; kk < e.nz + only_k.ng; ++kk)
      if (kk != k)
        for (int j = -only_k.ng; j < e.ny + only_k.ng; ++j)
          for (int i = -only_k.ng; i < e.nx + only_k.ng; ++i) only_k(i, j, kk) = std::nan("");
    Field gu = fu, gv = fv, gw = fw;
    for (Field* f : {&gu, &gv, &gw}) f->fill(-1.0);
    momentum_rhs(sim->grid, e, p, st.u, st.v, st.w, st.nu_t, Buoyancy{&only_k, b.ratio}, gu, gv, gw, k, k + 1);
    for (const auto& [full, plane, iend, jend] : {std::tuple{&fu, &gu, e.u_end, e.ny}, std::tuple{&fv, &gv, e.nx, e.v_end},
                                                 std::tuple{&fw, &gw, e.nx, e.ny}})
      for (int j = 0; j < jend; ++j)
        for (int i = 0; i < iend; ++i) {
          const double d = (*plane)(i, j, k) - (*full)(i, j, k);
          worst = std::isnan(d) ? INFINITY : std::max(worst, std::abs(d));
          ++compared;
        }
  }
  std::printf("momentum by planes against the full call: max difference %.1e over %d values\n", worst, compared);
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(compared, 3 * 10 * 8 * 6);
}

// Bed equilibrium of a hindered, eroding class (the bed row of scalar_rhs and of the fused
// stage): the Garcia-Parker E_s F is the near-bed concentration at which erosion and deposition
// balance, so with erosion input w_s E_s F and a first-cell concentration c_b = E_s F the net
// deposition must vanish in every bed column, hindered or not. This holds only if the hindered
// class also erodes at its hindered speed w_s (1 - c_b)^n; eroding at the clear-water speed, the
// net would be w_s (c_b (1 - c_b)^n - c_b), 32-65 % of w_s c_b here (n = 4.65, c_b 0.08-0.2), and
// beyond c_b = 0.0715 no concentration would balance. Tolerance: 1e-15 of w_s c_b (two products).
TEST(SweepBedExchange, HinderedErosionBalancesHinderedDepositionAtEquilibrium) {
  auto sim = make_sim(settling_case("[0.0325, 0.02, 0.024]", "[13, 10, 8]", "1.5", kPeriodicXZ));
  Simulation& s = *sim;
  const Extents& e = s.ext;
  ASSERT_FALSE(e.two_d);
  s.st.u.fill(0.0);
  s.st.v.fill(0.0);
  s.st.w.fill(0.0);
  const double ws = 1e-3, n = 4.65;
  const Field& like = s.st.c[0];
  Field c(like.nx, like.ny, like.nz, like.ng), hf = c, alpha = c, rhs = c;
  std::vector<double> erosion(std::size_t(e.nx) * e.nz), net(erosion.size(), -1.0);
  for (int k = 0; k < e.nz; ++k)
    for (int i = 0; i < e.nx; ++i) {
      const double cb = 0.08 + 0.12 * double((i + 3 * k) % 7) / 6.0;  // 0.08 .. 0.2
      for (int j = 0; j < e.ny; ++j) c(i, j, k) = cb;
      erosion[std::size_t(i) + std::size_t(e.nx) * k] = ws * cb;  // w_s E_s F with E_s F = c_b
    }
  apply_scalar_bc(s.bnd, s.decomp, c, 0);
  for (std::size_t q = 0; q < c.a.size(); ++q) hf.a[q] = hindrance(c.a[q], n);
  for (bool hindered : {false, true}) {
    const ScalarParams p{0.0, ws, hindered ? n : 0.0, false};
    BedExchange bed;
    bed.hindrance = hindered ? &hf : nullptr;
    bed.erosion = erosion.data();
    bed.net_deposition = net.data();
    const BoundaryFlux bf = scalar_rhs(s.grid, e, s.bnd, p, 0, s.st.u, s.st.v, s.st.w, alpha, c, rhs, bed);
    double worst = 0.0;
    for (std::size_t q = 0; q < net.size(); ++q) worst = std::max(worst, std::abs(net[q]) / erosion[q]);
    // The fused stage (the interior rows' kernel) writes the same net deposition.
    std::vector<double> net_fused(net.size(), -1.0);
    bed.net_deposition = net_fused.data();
    Field out = c;
    const ScalarSweepItem item{&p, 0, &c, &c, &out, bed, false};
    scalar_stage(s.grid, e, s.bnd, s.st.u, s.st.v, s.st.w, alpha, item, StageUpdate{0.0, 1.0, 1e-2});
    for (std::size_t q = 0; q < net.size(); ++q) worst = std::max(worst, std::abs(net_fused[q]) / erosion[q]);
    std::printf("bed equilibrium c_b = E_s F (%s): max |net deposition| / (w_s c_b) = %.1e; deposited %.6e, "
                "eroded %.6e m3/s\n",
                hindered ? "hindered" : "clear-water", worst, bf.deposited, bf.eroded);
    EXPECT_LT(worst, 1e-15) << hindered;
    EXPECT_NEAR(bf.deposited / bf.eroded, 1.0, 1e-14) << hindered;
    EXPECT_GT(bf.eroded, 0.0);
  }
}

// The diffusive flux through an inflow face takes the SGS diffusivity as interior faces do:
// (kappa + alpha) (c_in - c_1) / (h / 2), h = dx or dz, with alpha the mean of the first cell's
// and its ghost's (the Neumann copy: the first cell's). With the flow at rest, clear water
// inside, c_in = 0.2 over a whole x or z face (each of the four, the opposite one an outflow)
// and alpha = kappa (1 + i + 2 k) varying along both, the inflow must be the sum over the face's
// cells of (kappa + alpha_1) 0.2 (2 / h) times the cell's face area, in the fused stage and the
// general path alike. A flux with kappa alone, or with the alpha of the wrong cell, misses by
// 75 % or by a few tens of per cent. Tolerance 1e-13 relative (a sum of 77 or 99 terms).
TEST(SweepBedExchange, InflowFaceDiffusesWithTheSgsDiffusivity) {
  const char* inflow = "{ type = \"inflow\", velocity = 0.002, scalars = { c = 0.2 } }";
  const char* outflow = "{ type = \"outflow\" }";
  const char* periodic = "{ type = \"periodic\" }";
  for (int face : {0, 1, 4, 5}) {
    const bool x = face < 2, lo = face % 2 == 0;
    auto line = [&](const char* name, const char* t) { return std::string(name) + " = " + t + "\n"; };
    const std::string bnd = line("x_lo", x ? (lo ? inflow : outflow) : periodic) +
                            line("x_hi", x ? (lo ? outflow : inflow) : periodic) +
                            line("z_lo", x ? periodic : (lo ? inflow : outflow)) +
                            line("z_hi", x ? periodic : (lo ? outflow : inflow));
    auto sim = make_sim(settling_case("[0.027, 0.02, 0.021]", "[9, 11, 7]", "1.2", bnd));
    Simulation& s = *sim;
    const Extents& e = s.ext;
    const Grid& g = s.grid;
    ASSERT_FALSE(e.two_d);
    for (Field* f : {&s.st.u, &s.st.v, &s.st.w}) f->fill(0.0);
    const Field& like = s.st.c[0];
    Field c(like.nx, like.ny, like.nz, like.ng), alpha = c, rhs = c, out = c;
    const double kap = 1e-6;
    for (int k = 0; k < e.nz; ++k)
      for (int j = 0; j < e.ny; ++j)
        for (int i = 0; i < e.nx; ++i) alpha(i, j, k) = kap * (1.0 + i + 2.0 * k);
    apply_neumann_bc(s.bnd, s.decomp, alpha);
    apply_scalar_bc(s.bnd, s.decomp, c, 0);
    double expected = 0.0;
    if (x) {
      const int i = lo ? 0 : e.nx - 1;
      for (int k = 0; k < e.nz; ++k)
        for (int j = 0; j < e.ny; ++j) expected += (kap + alpha(i, j, k)) * 0.2 * 2.0 / g.dx * g.dyf[j] * g.dz;
    } else {
      const int k = lo ? 0 : e.nz - 1;
      for (int j = 0; j < e.ny; ++j)
        for (int i = 0; i < e.nx; ++i) expected += (kap + alpha(i, j, k)) * 0.2 * 2.0 / g.dz * g.dx * g.dyf[j];
    }
    const ScalarParams p{kap, 0.0, 0.0, false};
    const BoundaryFlux general = scalar_rhs(g, e, s.bnd, p, 0, s.st.u, s.st.v, s.st.w, alpha, c, rhs);
    const ScalarSweepItem item{&p, 0, &c, &c, &out, {}, false};
    const BoundaryFlux fused =
        scalar_stage(g, e, s.bnd, s.st.u, s.st.v, s.st.w, alpha, item, StageUpdate{0.0, 1.0, 1e-2});
    std::printf("inflow by diffusion through face %d: %.10e (general), %.10e (fused), expected %.10e m3/s\n", face,
                general.inflow, fused.inflow, expected);
    EXPECT_NEAR(general.inflow / expected, 1.0, 1e-13) << face;
    EXPECT_NEAR(fused.inflow / expected, 1.0, 1e-13) << face;
  }
}
