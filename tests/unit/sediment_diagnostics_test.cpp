// Exact checks of three pieces of the sediment model that only ran inside whole-run tests before:
//  - the run diagnostics of diagnostics/sediment_diagnostics.* and diagnostics/diagnostics.*
//    (docs/sediment.md, "Diagnostics"): the suspended load Q_s,k(x) = (1/Lz) int int c_k u dy dz,
//    the Ellison-Turner integrals U h = int u dy, U^2 h = int u^2 dy, U C h = int u c dy of the
//    span-averaged u and total c up to the first cell with u <= 0 or c < c_edge, and
//    U = U^2h/Uh, h = (Uh)^2/U^2h, C = UCh/Uh; the depth-averaged profile and the front position
//    interpolated between cell centres; deposit maps (mass per area, rho_p D) and the deposit
//    inventory (volume, int D dA);
//  - the dynamic SGS diffusivity of the scalars (solver/step.cpp, dynamic_sgs_diffusivity; paper
//    eq. 5-7 in sediment/schmidt.hpp): alpha = nu_t / (0.4 exp(-2.5 F_k) + 1),
//    F_k = C_e nu_t / (C_k Delta^2 N), N^2 = -g d(R c)/dy, against the formula written out here
//    with std::exp and std::sqrt;
//  - the bed shear velocity (sediment/bed_exchange.*): viscous sublayer u*^2 = nu U / y1 for
//    y1+ <= 11.06, smooth-wall log law U/u* = ln(y1 u*/nu)/0.41 + 5.2 above, against an
//    independent bisection, and its field version on the staggered grid.
// The fields are prescribed directly on a Simulation built from TOML text (no time step is
// taken), on a non-uniform vertical grid with faces 0, 0.01, 0.03, 0.06, 0.1 m, so that every
// integral is a short finite sum whose value is written down below by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "diagnostics/diagnostics.hpp"
#include "diagnostics/sediment_diagnostics.hpp"
#include "sediment/bed_exchange.hpp"
#include "support/flow_case.hpp"

using namespace turbid;
using namespace turbid::testing;

namespace {

// The vertical grid shared by the cases: dyf = 0.01, 0.02, 0.03, 0.04 m.
constexpr double kDyf[4] = {0.01, 0.02, 0.03, 0.04};

// A box (3-D, or 2-D with nz = 1 and periodic z) with the y faces above; x periodic (so that
// u(-1) is the periodic ghost u(nx-1)), z as given. Two sediment classes (a: quartz 2650 kg/m3,
// b: 2000 kg/m3) unless one_class.
std::string box_case(int nx, double lx, int nz, double lz, const std::string& z_type, bool one_class,
                     const std::string& les = "model = \"none\"") {
  std::string s = R"(
[domain]
length = [)" + std::to_string(lx) + ", 0.1, " + std::to_string(lz) + R"(]
[grid]
cells = [)" + std::to_string(nx) + ", 4, " + std::to_string(nz) + R"(]
stretching = "faces"
y_faces = [0.0, 0.01, 0.03, 0.06, 0.1]
[time]
end = 1.0
[les]
)" + les + R"(
[[scalars]]
name = "a"
diameter = 30.0e-6
grain_density = 2650.0
excess_density_ratio = 1.65
)";
  if (!one_class) s += R"(
[[scalars]]
name = "b"
diameter = 20.0e-6
grain_density = 2000.0
excess_density_ratio = 1.0
)";
  s += R"(
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = ")" + z_type + R"(" }
z_hi = { type = ")" + z_type + R"(" }
)";
  return s;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Run diagnostics
// ---------------------------------------------------------------------------------------------

// channel_profiles on nx = 4 (dx = 0.1 m, x periodic), ny = 4 (dyf = 0.01, 0.02, 0.03, 0.04 m),
// nz = 2 (dz = 0.05 m), c_edge = 0.0015. Prescribed fields, separable so that every sum is short:
//   u on the x faces:  u(i, j, k) = A_j X_i Z_k, A = (0.2, 0.4, 0.1, -0.1) m/s,
//                      X_i = 1.5, 0.5, 1.5, 0.5 (faces x = 0.1 .. 0.4), Z_k = 0.5, 1.5;
//     the cell-centre value (u(i-1) + u(i))/2 is A_j Z_k in every column (column 0 takes its west
//     face u(-1) from the periodic ghost u(3) = 0.5 A_j Z_k); a face value read as the centre
//     value gives 1.5 or 0.5 A_j; the span average is A_j.
//   c_s(i, j, k) = T_s[i][j] W_k, W_k = 1.5, 0.5: span average T_s, while the span average of
//     c u is 0.75 A_j T_s (not mean(c) mean(u) = A_j T_s).
// Hand values:
//   Q_s,a(0) = 0.75 (0.004*0.2*0.01 + 0.002*0.4*0.02 + 0.001*0.1*0.03 - 0.002*0.1*0.04)
//            = 0.75 * 1.9e-5 = 1.425e-5 m2/s;  Q_s,b(0) = 0.75 * 2.3e-5 = 1.725e-5 (all cells,
//            the top one with u < 0 included: Q_s has no cut-off).
//   column 0, c_tot = (0.006, 0.004, 0.002, 0.002): cut by u = -0.1 at j = 3:
//     Uh = 0.2*0.01 + 0.4*0.02 + 0.1*0.03 = 0.013, U^2h = 0.0004 + 0.0032 + 0.0003 = 0.0039,
//     UCh = 1.2e-5 + 3.2e-5 + 6e-6 = 5e-5: U = 0.3, h = 0.013^2/0.0039 = 0.04333.., C = 0.0038462
//   column 1, c_tot = (0.005, 0.001, 0.004, 0.004): cut by c < c_edge at j = 1 (j = 2 does not
//     count again): Uh = 0.002, U^2h = 0.0004, UCh = 1e-5: U = 0.2, h = 0.01, C = 0.005
//   column 2, c_tot = (0.003, 0.002, 0.001, 0): cut at j = 2: Uh = 0.01, U^2h = 0.0036,
//     UCh = 6e-6 + 1.6e-5 = 2.2e-5: U = 0.36, h = 0.02777.., C = 0.0022
//   column 3, c_tot = (0.001, ...): below c_edge at the bed: no current, Uh = 0, U, h, C NaN.
// Tolerance 1e-13 relative: each value is a sum of at most 8 rounded products (a few ulp).
TEST(DiagChannelProfiles, EllisonTurnerAndSuspendedLoadExact) {
  auto sim_p = make_sim(box_case(4, 0.4, 2, 0.1, "periodic", false));
  Simulation& sim = *sim_p;
  const Grid& g = sim.grid;
  ASSERT_EQ(g.nx, 4);
  ASSERT_EQ(g.nz, 2);
  for (int j = 0; j < 4; ++j) ASSERT_NEAR(g.dyf[j], kDyf[j], 1e-15);
  const double A[4] = {0.2, 0.4, 0.1, -0.1}, X[4] = {1.5, 0.5, 1.5, 0.5}, Z[2] = {0.5, 1.5}, W[2] = {1.5, 0.5};
  const double T[2][4][4] = {{{0.004, 0.002, 0.001, 0.002},
                              {0.004, 0.001, 0.003, 0.003},
                              {0.002, 0.001, 0.0005, 0.0},
                              {0.001, 0.0, 0.0, 0.0}},
                             {{0.002, 0.002, 0.001, 0.0},
                              {0.001, 0.0, 0.001, 0.001},
                              {0.001, 0.001, 0.0005, 0.0},
                              {0.0, 0.0, 0.0, 0.0}}};
  sim.st.u.fill(0.0);
  sim.st.v.fill(0.0);
  sim.st.w.fill(0.0);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        sim.st.u(i, j, k) = A[j] * X[i] * Z[k];
        for (int s = 0; s < 2; ++s) sim.st.c[s](i, j, k) = T[s][i][j] * W[k];
      }
  apply_velocity_bc(sim.bnd, sim.decomp, sim.st.u, sim.st.v, sim.st.w, sim.st.outflow_velocity);
  ASSERT_DOUBLE_EQ(sim.st.u(-1, 1, 0), sim.st.u(3, 1, 0));  // the periodic west face

  const ChannelProfiles p = channel_profiles(sim, 0.0015);
  ASSERT_EQ(p.suspended_load.size(), 2u);
  ASSERT_EQ(p.uh.size(), 4u);
  for (int i = 0; i < 4; ++i)
    std::printf(
        "column %d: Q_s = %.6e, %.6e (total %.6e); Uh = %.6g, U^2h = %.6g, UCh = %.6g; U = %.6g, h = %.6g, C = %.6g\n",
        i, p.suspended_load[0][i], p.suspended_load[1][i], p.suspended_load_total[i], p.uh[i], p.u2h[i], p.uch[i],
        p.U[i], p.h[i], p.C[i]);

  // Q_s: hand values of column 0, and every column against 0.75 sum_j T_s A_j dyf_j.
  EXPECT_NEAR(p.suspended_load[0][0], 1.425e-5, 1e-13 * 1.425e-5);
  EXPECT_NEAR(p.suspended_load[1][0], 1.725e-5, 1e-13 * 1.725e-5);
  EXPECT_NEAR(p.suspended_load_total[0], 3.15e-5, 1e-13 * 3.15e-5);
  for (int i = 0; i < 4; ++i) {
    double tot = 0.0;
    for (int s = 0; s < 2; ++s) {
      double q = 0.0;
      for (int j = 0; j < 4; ++j) q += T[s][i][j] * A[j] * kDyf[j];
      q *= 0.75;
      tot += q;
      EXPECT_NEAR(p.suspended_load[s][i], q, 1e-13 * std::abs(q) + 1e-20) << "class " << s << " column " << i;
    }
    EXPECT_NEAR(p.suspended_load_total[i], tot, 1e-13 * std::abs(tot) + 1e-20) << i;
  }

  // Ellison-Turner integrals and averages.
  const double uh[3] = {0.013, 0.002, 0.01}, u2h[3] = {0.0039, 0.0004, 0.0036}, uch[3] = {5e-5, 1e-5, 2.2e-5};
  const double U[3] = {0.3, 0.2, 0.36}, h[3] = {0.013 * 0.013 / 0.0039, 0.01, 0.01 * 0.01 / 0.0036},
               C[3] = {5e-5 / 0.013, 0.005, 0.0022};
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(rel(p.uh[i], uh[i]), 1e-13) << i << ": " << p.uh[i];
    EXPECT_LT(rel(p.u2h[i], u2h[i]), 1e-13) << i << ": " << p.u2h[i];
    EXPECT_LT(rel(p.uch[i], uch[i]), 1e-13) << i << ": " << p.uch[i];
    EXPECT_LT(rel(p.U[i], U[i]), 1e-13) << i << ": " << p.U[i];
    EXPECT_LT(rel(p.h[i], h[i]), 1e-13) << i << ": " << p.h[i];
    EXPECT_LT(rel(p.C[i], C[i]), 1e-13) << i << ": " << p.C[i];
  }
  EXPECT_EQ(p.uh[3], 0.0);
  EXPECT_EQ(p.u2h[3], 0.0);
  EXPECT_EQ(p.uch[3], 0.0);
  EXPECT_TRUE(std::isnan(p.U[3]) && std::isnan(p.h[3]) && std::isnan(p.C[3]));

  // The span-averaged fields behind them: u = A_j, c_tot = T_a + T_b (1e-15 absolute: values
  // of order 0.1 and 0.01 formed from two halves).
  std::vector<double> ub, cb;
  span_averaged_fields(sim, ub, cb);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(ub[std::size_t(j) * 4 + i], A[j], 1e-15) << i << "," << j;
      EXPECT_NEAR(cb[std::size_t(j) * 4 + i], T[0][i][j] + T[1][i][j], 1e-17) << i << "," << j;
    }
}

// depth_averaged_profile = (1/(H Lz)) int int c dy dz per column, and front_position on it.
// Grid: nx = 10, Lx = 1 (dx = 0.1), the y faces above, nz = 2, Lz = 0.1 (walls in z).
// c(x, y, z) = F(x) Y_j W_k with Y = (2, 1.5, 1, 0.5), W = (1.5, 0.5):
//   sum_j Y_j dyf_j / H = (0.02 + 0.03 + 0.03 + 0.02) / 0.1 = 1, sum_k W_k dz / Lz = 1,
// so the depth average is exactly F(x_i) at the centres x_i = 0.05 .. 0.95.
// F(x) = max(0, 1 - x/0.83) is linear across the crossing, so the interpolated crossing of
// level 0.5 is exactly x = 0.415 (between the centres 0.35 and 0.45; the cell centre 0.35 is
// what an uninterpolated answer would give). Tolerance 1e-13: rounding of F and of the sums.
TEST(DiagFrontPosition, DepthAverageAndInterpolatedCrossingOnASimulation) {
  auto sim_p = make_sim(box_case(10, 1.0, 2, 0.1, "wall", false));
  Simulation& sim = *sim_p;
  const Grid& g = sim.grid;
  const double Y[4] = {2.0, 1.5, 1.0, 0.5}, W[2] = {1.5, 0.5};
  auto F = [](double x) { return std::max(0.0, 1.0 - x / 0.83); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 10; ++i) {
        sim.st.c[0](i, j, k) = F(g.x_centre(i)) * Y[j] * W[k];
        sim.st.c[1](i, j, k) = 0.25 * Y[j];  // uniform column average 0.25
      }
  const std::vector<double> prof = depth_averaged_profile(sim, 0);
  ASSERT_EQ(prof.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(prof[i], F((i + 0.5) * 0.1), 1e-15) << i;
  const std::vector<double> prof_b = depth_averaged_profile(sim, 1);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(prof_b[i], 0.25, 1e-16) << i;
  EXPECT_NEAR(front_position(prof, g.dx, 0.5, 0.0), 0.415, 1e-13);
  EXPECT_NEAR(front_position(prof, g.dx, 0.25, 0.0), 0.6225, 1e-13);  // 1 - x/0.83 = 0.25
}

// front_position on hand profiles (dx = 0.1, centres 0.05, 0.15, ...):
//  - p = (1, 0.8, 0.3, 0, 0), level 0.5: crossing between 0.15 (0.8) and 0.25 (0.3):
//    0.15 + 0.1 * 0.3 / 0.5 = 0.21;
//  - the furthest crossing wins: p = (1, 0.2, 0.2, 0.7, 0.1): 0.35 + 0.1 * 0.2 / 0.6 = 0.38333..;
//  - a level met exactly at a centre: p = (1, 0.5, 0): the crossing is that centre, 0.15;
//  - the last column above the level: the end of the domain, n dx = 0.5;
//  - nothing above the level beyond the origin: the origin. Also when the only column above the
//    level lies upstream of the origin, even though the interpolated crossing (0.1125 for
//    p = (1, 0.2, 0.1, 0), origin 0.1) lies beyond it: the documented rule takes the furthest
//    column centre beyond the origin, and there is none.
// Tolerance 1e-15: one interpolation of numbers of order 0.1.
TEST(DiagFrontPosition, HandProfiles) {
  EXPECT_NEAR(front_position({1.0, 0.8, 0.3, 0.0, 0.0}, 0.1, 0.5, 0.0), 0.21, 1e-15);
  EXPECT_NEAR(front_position({1.0, 0.2, 0.2, 0.7, 0.1}, 0.1, 0.5, 0.0), 0.35 + 0.1 / 3.0, 1e-15);
  EXPECT_NEAR(front_position({1.0, 0.5, 0.0}, 0.1, 0.5, 0.0), 0.15, 1e-15);
  EXPECT_NEAR(front_position({1.0, 1.0, 1.0, 1.0, 0.9}, 0.1, 0.5, 0.0), 0.5, 1e-15);
  EXPECT_EQ(front_position({0.1, 0.2, 0.1, 0.0}, 0.1, 0.5, 0.05), 0.05);
  EXPECT_EQ(front_position({1.0, 0.2, 0.1, 0.0}, 0.1, 0.5, 0.1), 0.1);
}

// deposit_map = rho_p D [kg/m2] on the global (x, z) bed cells, index i + nx k; deposit_inventory
// = sum D dx dz [m3] (a volume: no rho_p). nx = 4, nz = 2, dx = 0.1, dz = 0.05 (dA = 0.005 m2).
// D_a(i, k) = 1e-4 (1 + i + 4 k), D_b(i, k) = 2e-4 (4 - i) + 1e-4 k.
//   map_a(2, 1) = 2650 * 7e-4 = 1.855 kg/m2; map_b(0, 1) = 2000 * 9e-4 = 1.8 kg/m2;
//   inventory_a = 36e-4 * 0.005 = 1.8e-5 m3;
//   inventory_b = (2e-4 * 10 + (2e-4 * 10 + 4 * 1e-4)) * 0.005 = 4.4e-3 * 0.005 = 2.2e-5 m3.
// Tolerance 1e-14 relative: products and sums of 8 numbers.
TEST(DiagDeposit, MapIsMassPerAreaAndInventoryIsVolume) {
  auto sim_p = make_sim(box_case(4, 0.4, 2, 0.1, "periodic", false));
  Simulation& sim = *sim_p;
  ASSERT_EQ(sim.st.deposit[0].size(), 8u);
  ASSERT_EQ(sim.st.deposit[1].size(), 8u);
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 4; ++i) {
      sim.st.deposit[0][i + 4 * k] = 1e-4 * (1 + i + 4 * k);
      sim.st.deposit[1][i + 4 * k] = 2e-4 * (4 - i) + 1e-4 * k;
    }
  const std::vector<double> ma = deposit_map(sim, 0), mb = deposit_map(sim, 1);
  ASSERT_EQ(ma.size(), 8u);
  EXPECT_NEAR(ma[2 + 4 * 1], 1.855, 1e-14 * 1.855);
  EXPECT_NEAR(mb[0 + 4 * 1], 1.8, 1e-14 * 1.8);
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(ma[i + 4 * k], 2650.0 * 1e-4 * (1 + i + 4 * k), 1e-12) << i << "," << k;
      EXPECT_NEAR(mb[i + 4 * k], 2000.0 * (2e-4 * (4 - i) + 1e-4 * k), 1e-12) << i << "," << k;
    }
  EXPECT_NEAR(deposit_inventory(sim, 0), 1.8e-5, 1e-14 * 1.8e-5);
  EXPECT_NEAR(deposit_inventory(sim, 1), 2.2e-5, 1e-14 * 2.2e-5);
}

// ---------------------------------------------------------------------------------------------
// Dynamic SGS diffusivity
// ---------------------------------------------------------------------------------------------

namespace {

// Reference alpha = nu_t / Sc of eq. 5-7 written out with libm: Delta the cube root of the cell
// volume (the square root of the cell area in 2-D), N^2 = g R G for a stratification
// c = G (H - y) (G > 0: density decreasing upward, stable); Sc = 1 for N^2 <= 0.
double reference_alpha(double nu_t, double dx, double dy, double dz, bool two_d, double n2) {
  if (!(n2 > 0.0)) return nu_t;
  const double delta = two_d ? std::sqrt(dx * dy) : std::cbrt(dx * dy * dz);
  const double fk = 1.048 * nu_t / (0.094 * delta * delta * std::sqrt(n2));
  return nu_t / (0.4 * std::exp(-2.5 * fk) + 1.0);
}

double reference_schmidt(double nu_t, double dx, double dy, double dz, bool two_d, double n2) {
  return nu_t / reference_alpha(nu_t, dx, dy, dz, two_d, n2);
}

// Index of the interior cell that a ghost of a Neumann (zero-gradient copy) face holds:
// -m -> m-1, n-1+m -> n-m; on a periodic axis -m -> n-m, n-1+m -> m-1.
int ghost_source(int i, int n, bool periodic) {
  if (i >= 0 && i < n) return i;
  if (periodic) return i < 0 ? i + n : i - n;
  return i < 0 ? -i - 1 : 2 * n - 1 - i;
}

}  // namespace

// One class (R = 1.65, g = 9.81), Smagorinsky with schmidt_sgs_model = "dynamic"; nx = 4,
// dx = 0.01 (x periodic), the y faces above, nz = 2, dz = 0.02 (walls in z; dz != dx, so the
// filter width must take all three spacings), so
// Delta_j = (dx dyf_j dz)^(1/3) = (2e-4 dyf_j)^(1/3) = 0.0126, 0.0159, 0.0182, 0.0200 m.
// nu_t = 3e-6 (1 + 0.1 i + 0.2 k) m2/s; c = G (0.1 - y) with G = 1 / (9.81 * 1.65) per m, so
// N^2 = g R G = 1 s^-2 (the code's centred difference of a linear field is exact up to rounding,
// one-sided at the bed and top rows). Then F_k = 11.15 nu_t / Delta^2 lies in 0.084 .. 0.32 and
// Sc = 0.4 exp(-2.5 F_k) + 1 in 1.18 .. 1.32 at every cell: the stratification correction is
// well away from both of its limits (asserted below). Row (j = 3, k = 1) instead gets
// nu_t = 1e-3 (F_k = 27.9, Sc = 1 to the last bit): the row shortcut (alpha = nu_t) there.
// Buoyancy as advance() passes it for one scalar: {&c[0], R}.
// Tolerance 1e-12 relative: the code's N^2 differs from g R G by the rounding of c and of the
// difference (about 1e-15 relative here), its exp by an ulp or two.
// The ghosts must hold the Neumann copy (periodic in x), so alpha(ghost) = alpha(source cell).
TEST(DynamicSgsDiffusivity, StableUnstableAndGhostsOneClass) {
  auto sim_p =
      make_sim(box_case(4, 0.04, 2, 0.04, "wall", true, "model = \"smagorinsky\"\nschmidt_sgs_model = \"dynamic\""));
  Simulation& sim = *sim_p;
  const Grid& g = sim.grid;
  ASSERT_TRUE(sim.dynamic_schmidt);
  ASSERT_EQ(sim.st.c.size(), 1u);
  ASSERT_DOUBLE_EQ(sim.momentum.excess_density_ratio[0], 1.65);
  ASSERT_DOUBLE_EQ(sim.momentum.gravity[1], -9.81);
  const double R = 1.65, G = 1.0 / (9.81 * 1.65);
  auto nu_of = [](int i, int j, int k) { return (j == 3 && k == 1) ? 1e-3 : 3e-6 * (1.0 + 0.1 * i + 0.2 * k); };
  Field& nt = sim.st.nu_t;
  nt.fill(-1.0);  // the code must not read nu_t's ghosts
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) nt(i, j, k) = nu_of(i, j, k);

  for (int sign : {+1, -1}) {  // +1: c decreasing upward (stable); -1: increasing (unstable)
    Field& c = sim.st.c[0];
    c.fill(0.0);
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) c(i, j, k) = sign > 0 ? G * (0.1 - g.yc[j]) : G * g.yc[j];
    apply_scalar_bc(sim.bnd, sim.decomp, c, 0);
    sim.sediment.alpha_sgs.fill(12345.0);
    dynamic_sgs_diffusivity(sim, Buoyancy{&sim.st.c[0], R});
    const Field& al = sim.sediment.alpha_sgs;
    const double n2 = sign * 9.81 * R * G;  // = +1 or -1
    double sc_min = 10, sc_max = 0, worst = 0;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          const double nu = nu_of(i, j, k);
          if (sign < 0) {
            EXPECT_EQ(al(i, j, k), nu) << i << "," << j << "," << k;  // Sc = 1 exactly
            continue;
          }
          const double ref = reference_alpha(nu, g.dx, kDyf[j], g.dz, false, n2);
          worst = std::max(worst, rel(al(i, j, k), ref));
          EXPECT_LT(rel(al(i, j, k), ref), 1e-12) << i << "," << j << "," << k << ": " << al(i, j, k) << " vs " << ref;
          const double sc = reference_schmidt(nu, g.dx, kDyf[j], g.dz, false, n2);
          if (j == 3 && k == 1) {
            EXPECT_EQ(sc, 1.0);
            EXPECT_EQ(al(i, j, k), nu);
          } else {
            sc_min = std::min(sc_min, sc);
            sc_max = std::max(sc_max, sc);
          }
        }
    if (sign > 0) {  // the case is meaningful: Sc well inside (1, 1.4) at every stratified cell
      std::printf("dynamic Sc (3-D, one class): Sc in [%.4f, %.4f], max relative error of alpha %.2e\n", sc_min,
                  sc_max, worst);
      EXPECT_GT(sc_min, 1.1);
      EXPECT_LT(sc_max, 1.35);
      // One cell by hand: (i, j, k) = (0, 0, 0), Delta = 2e-6^(1/3) = 0.01259921, nu_t = 3e-6:
      // F_k = 1.048 * 3e-6 / (0.094 * 1.587401e-4) = 0.2107017; Sc = 0.4 exp(-0.5267542) + 1
      // = 1.2362074, alpha = 2.4267772e-6 m2/s.
      EXPECT_NEAR(al(0, 0, 0), 2.4267772e-6, 1e-13);
    }
    // Ghosts (all layers, edges and corners): the Neumann copy of alpha, periodic in x.
    int checked = 0;
    for (int k = -al.ng; k < 2 + al.ng; ++k)
      for (int j = -al.ng; j < 4 + al.ng; ++j)
        for (int i = -al.ng; i < 4 + al.ng; ++i) {
          const int si = ghost_source(i, 4, true), sj = ghost_source(j, 4, false), sk = ghost_source(k, 2, false);
          if (si == i && sj == j && sk == k) continue;
          ++checked;
          EXPECT_EQ(al(i, j, k), al(si, sj, sk)) << "ghost " << i << "," << j << "," << k << " sign " << sign;
        }
    EXPECT_EQ(checked, 8 * 8 * 6 - 32);
  }
}

// Two classes on a 2-D grid (nz = 1, periodic z): the mixture field that advance() passes,
// buoyancy = {&sed.mixture[0], 1} after update_stage_sums, with c_a = G_a (0.1 - y) and
// c_b = G_b (0.1 - y): N^2 = g (R_a G_a + R_b G_b) = 9.81 (1.65 * 0.02 + 1.0 * 0.03) = 0.61803 s^-2,
// and Delta = sqrt(dx dyf_j) (2-D), dx = 0.01. nu_t = 2e-6 (1 + 0.25 i):
// F_k = 1.048 nu_t / (0.094 Delta^2 N) lies in 0.071 .. 0.50, Sc in 1.116 .. 1.335.
// The bed and top rows use one-sided differences; for a linear c they give the same N^2.
// Tolerance 1e-12 relative, as above.
TEST(DynamicSgsDiffusivity, TwoClassMixture2D) {
  auto sim_p = make_sim(
      box_case(4, 0.04, 1, 0.05, "periodic", false, "model = \"smagorinsky\"\nschmidt_sgs_model = \"dynamic\""));
  Simulation& sim = *sim_p;
  const Grid& g = sim.grid;
  ASSERT_TRUE(sim.ext.two_d);
  ASSERT_EQ(sim.sediment.mixture.size(), 1u);
  const double Ga = 0.02, Gb = 0.03;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      sim.st.c[0](i, j, 0) = Ga * (0.1 - g.yc[j]);
      sim.st.c[1](i, j, 0) = Gb * (0.1 - g.yc[j]);
      sim.st.nu_t(i, j, 0) = 2e-6 * (1.0 + 0.25 * i);
    }
  apply_scalar_bc(sim.bnd, sim.decomp, sim.st.c[0], 0);
  apply_scalar_bc(sim.bnd, sim.decomp, sim.st.c[1], 1);
  update_stage_sums(sim.sediment, sim.momentum.excess_density_ratio, sim.st.c, false);
  dynamic_sgs_diffusivity(sim, Buoyancy{&sim.sediment.mixture[0], 1.0});
  const double n2 = 9.81 * (1.65 * Ga + 1.0 * Gb);
  double sc_min = 10, sc_max = 0, worst = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const double nu = 2e-6 * (1.0 + 0.25 * i);
      const double ref = reference_alpha(nu, g.dx, kDyf[j], g.dz, true, n2);
      worst = std::max(worst, rel(sim.sediment.alpha_sgs(i, j, 0), ref));
      EXPECT_LT(rel(sim.sediment.alpha_sgs(i, j, 0), ref), 1e-12) << i << "," << j;
      const double sc = reference_schmidt(nu, g.dx, kDyf[j], g.dz, true, n2);
      sc_min = std::min(sc_min, sc);
      sc_max = std::max(sc_max, sc);
    }
  std::printf("dynamic Sc (2-D, mixture): Sc in [%.4f, %.4f], max relative error of alpha %.2e\n", sc_min, sc_max,
              worst);
  EXPECT_GT(sc_min, 1.1);
  EXPECT_LT(sc_max, 1.35);
}

// What the sweeps read as the SGS diffusivity (scalar_sgs_diffusivity): with a constant Sc_sgs
// nu_t itself, scaled by 1 / Sc_sgs (no field of its own is allocated), with the dynamic one the
// field the step forms, unscaled; without an SGS model nu_t (zero), scaled by 1 / Sc_sgs. After
// a step of each (a stably stratified class at rest but for a shear, so that nu_t > 0), the
// dynamic run's field lies between nu_t / 1.4 and nu_t, so the two must not be mixed up.
TEST(SgsDiffusivity, ConstantSchmidtReadsNuTScaledDynamicItsField) {
  struct Expect {
    std::string les;
    bool own_field;
    double scale;
  };
  const Expect cases[3] = {{"model = \"smagorinsky\"\nschmidt_sgs = 0.7", false, 1.0 / 0.7},
                           {"model = \"smagorinsky\"\nschmidt_sgs_model = \"dynamic\"", true, 1.0},
                           {"model = \"none\"\nschmidt_sgs = 0.7", false, 1.0 / 0.7}};
  for (const Expect& x : cases) {
    auto sim_p = make_sim(box_case(4, 0.04, 2, 0.04, "wall", true, x.les));
    Simulation& sim = *sim_p;
    const Grid& g = sim.grid;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          sim.st.c[0](i, j, k) = 0.01 * (0.1 - g.yc[j]);
          sim.st.u(i, j, k) = 0.05 * g.yc[j] / 0.1 + 0.01 * k;
        }
    advance(sim, 1e-3);
    const SgsDiffusivity sgs = scalar_sgs_diffusivity(sim);
    EXPECT_EQ(sgs.field, x.own_field ? &sim.sediment.alpha_sgs : &sim.st.nu_t) << x.les;
    EXPECT_EQ(sgs.scale, x.scale) << x.les;
    EXPECT_EQ(sim.sediment.alpha_sgs.a.empty(), !x.own_field) << x.les;
    if (!x.own_field) continue;
    double lo = 2.0, hi = 0.0;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          ASSERT_GT(sim.st.nu_t(i, j, k), 0.0);
          const double r = sim.sediment.alpha_sgs(i, j, k) / sim.st.nu_t(i, j, k);
          lo = std::min(lo, r);
          hi = std::max(hi, r);
        }
    EXPECT_GE(lo, 1.0 / 1.4);
    EXPECT_LE(hi, 1.0);
  }
}

// The step applies a constant Sc_sgs to the scalars' SGS diffusion, in the sweep and in the
// implicit vertical diffusion: a step with Sc_sgs = 0.5 must move the scalar exactly as a step
// of twice the length with Sc_sgs = 1. The flow is a shear u(y) (v = w = 0, periodic x and z),
// the scalar varies in y only, it neither settles nor has molecular diffusivity or buoyancy:
// then its only tendency is d/dy(nu_t / Sc d c/dy), with nu_t formed once per step from u^n
// (the same in both runs), and each SSP-RK3 stage and each backward-Euler solve depends on dt
// and 1 / Sc only through dt / Sc. Tolerance 1e-12 of the change (the two runs round dt / Sc
// differently); a step that dropped the scale would differ by a third of the change or more.
TEST(SgsDiffusivity, ConstantSchmidtStepScalesTheSgsDiffusion) {
  for (bool implicit : {false, true}) {
    double change = 0.0, diff = 0.0;
    std::vector<double> after[2];
    for (int run = 0; run < 2; ++run) {
      const std::string toml = std::string(R"(
[domain]
length = [0.04, 0.1, 0.02]
[grid]
cells = [4, 16, 2]
stretching = "tanh_bottom"
beta = 1.5
[time]
end = 1.0
implicit_vertical_diffusion = )") + (implicit ? "true" : "false") + R"(
[les]
model = "smagorinsky"
schmidt_sgs = )" + (run == 0 ? "0.5" : "1.0") + R"(
[[scalars]]
name = "c"
diffusivity = 0.0
excess_density_ratio = 0.0
[boundary]
)" + kPeriodicXZ;
      auto sim_p = make_sim(toml);
      Simulation& sim = *sim_p;
      const Grid& g = sim.grid;
      const Extents& e = sim.ext;
      for (int k = -1; k <= e.nz; ++k)
        for (int j = 0; j < e.ny; ++j)
          for (int i = -1; i <= e.nx; ++i) {
            sim.st.u(i, j, k) = 0.2 * g.yc[j] / 0.1 + 2.0 * g.yc[j] * g.yc[j];
            sim.st.c[0](i, j, k) = 0.01 * (1.0 + std::cos(3.14159 * g.yc[j] / 0.1));
          }
      const Field c0 = sim.st.c[0];
      advance(sim, run == 0 ? 0.01 : 0.02);
      ASSERT_GT(sim.st.nu_t(1, 8, 0), 0.0);
      for (int k = 0; k < e.nz; ++k)
        for (int j = 0; j < e.ny; ++j)
          for (int i = 0; i < e.nx; ++i) {
            after[run].push_back(sim.st.c[0](i, j, k));
            change = std::max(change, std::abs(sim.st.c[0](i, j, k) - c0(i, j, k)));
          }
    }
    for (std::size_t q = 0; q < after[0].size(); ++q) diff = std::max(diff, std::abs(after[0][q] - after[1][q]));
    std::printf("Sc_sgs = 0.5 for dt against 1 for 2 dt (%s vertical diffusion): max change %.3e, difference %.1e\n",
                implicit ? "implicit" : "explicit", change, diff);
    EXPECT_GT(change, 1e-6) << implicit;
    EXPECT_LT(diff, 1e-12 * change) << implicit;
  }
}

// ---------------------------------------------------------------------------------------------
// Bed shear velocity
// ---------------------------------------------------------------------------------------------

namespace {

// Independent log-law root: u* with u* (ln(y1 u*/nu)/0.41 + 5.2) = U, by bisection on
// [nu / y1, U] (y+ from 1 up; the function increases for y+ > 1/e; signs checked at the ends).
double log_law_bisection(double U, double y1, double nu) {
  auto f = [&](double us) { return us * (std::log(y1 * us / nu) / 0.41 + 5.2) - U; };
  double lo = nu / y1, hi = U;  // y+ = 1 (f < 0 when U > 5.2 nu / y1) .. y+ = U y1 / nu
  EXPECT_LT(f(lo), 0.0);
  EXPECT_GT(f(hi), 0.0);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

// Viscous sublayer: U = 0.01 m/s, y1 = 1e-3 m, nu = 1e-6: u*^2 = nu U / y1 = 1e-5,
// u* = 3.16228e-3 m/s, y1+ = 3.16 <= 11.06. Log law: U = 0.5, y1 = 0.01: the sublayer value
// sqrt(5e-5) would give y1+ = 70.7 > 11.06, so u* solves U/u* = ln(y1 u*/nu)/0.41 + 5.2;
// the independent bisection gives it to the last bits (u* = 0.0265734 m/s, y1+ = 266).
// Also U = 2, y1 = 0.05 (y1+ = 3938) and U = 0.1, y1 = 2e-3 (y1+ = 16.6, not far above the
// switch; the sublayer value would give 14.1). No flow: u* = 0.
// Tolerances: 1e-15 relative for the sublayer's one square root; 1e-12 relative for the log law
// (Newton stops at a 1e-14 step, bisection converges to an ulp).
TEST(BedShearVelocity, SublayerAndLogLawBranches) {
  const double nu = 1e-6;
  EXPECT_NEAR(bed_shear_velocity(0.01, 1e-3, nu), std::sqrt(1e-5), 1e-15 * std::sqrt(1e-5));
  EXPECT_NEAR(bed_shear_velocity(0.01, 1e-3, nu), 3.16227766e-3, 1e-11);
  for (auto [U, y1] : {std::pair{0.5, 0.01}, std::pair{2.0, 0.05}, std::pair{0.1, 2e-3}}) {
    ASSERT_GT(y1 * std::sqrt(nu * U / y1) / nu, 11.06) << U;  // the log-law branch
    const double us = bed_shear_velocity(U, y1, nu), ref = log_law_bisection(U, y1, nu);
    std::printf("log law U = %g, y1 = %g: u* = %.12g (bisection %.12g, relative difference %.1e)\n", U, y1, us, ref,
                rel(us, ref));
    EXPECT_LT(rel(us, ref), 1e-12) << U << " " << y1 << ": " << us << " vs " << ref;
    EXPECT_NEAR(U / us, std::log(y1 * us / nu) / 0.41 + 5.2, 1e-11) << U;
    EXPECT_GT(y1 * us / nu, 11.06) << U;
  }
  EXPECT_NEAR(bed_shear_velocity(0.5, 0.01, nu), 0.0265734, 1e-7);  // the value quoted above
  EXPECT_EQ(bed_shear_velocity(0.0, 0.01, nu), 0.0);
  EXPECT_EQ(bed_shear_velocity(-0.1, 0.01, nu), 0.0);
}

// Continuity at the switch: y+ = 11.0623 is where the sublayer line u+ = y+ meets the log law
// u+ = ln(y+)/0.41 + 5.2 (the root of y = ln(y)/0.41 + 5.2), and U_s = 11.0623^2 nu / y1 is the
// speed where the sublayer value has that y1+. Just below it u* is the sublayer value, just above
// it the log-law root; the two meet, so the jump is round-off (1e-12 relative). A switch at the
// rounded 11.06 gave a jump of 1.3e-4, and B = 5.0 one of 1.5e-2.
TEST(BedShearVelocity, ContinuousAtTheSublayerEdge) {
  const double edge = 11.062299784340413, nu = 1e-6, y1 = 2e-3, Us = edge * edge * nu / y1;
  const double below = bed_shear_velocity(Us * (1 - 1e-9), y1, nu), above = bed_shear_velocity(Us * (1 + 1e-9), y1, nu);
  EXPECT_NEAR(below, std::sqrt(nu * Us * (1 - 1e-9) / y1), 1e-15);
  EXPECT_LT(rel(above, log_law_bisection(Us * (1 + 1e-9), y1, nu)), 1e-12);
  std::printf("u* at the sublayer edge: %.10f (sublayer) %.10f (log law), jump %.3e relative\n", below, above,
              rel(above, below));
  EXPECT_LT(rel(above, below), 1e-8) << below << " " << above;  // the 1e-9 step in U moves u* by 5e-10
}

// Field version: a 3-D box, x and z periodic, nx = 4, nz = 2; first cell centre y1 = 0.005 m.
// u faces alternate 0.3 (1 + 0.5, 1 - 0.5, ...) in x and w faces 0.4 (1 + 0.5, 1 - 0.5) in z, so
// the cell-centre values (the average of the two faces, with the periodic ghosts at i = 0 and
// k = 0) are u = 0.3 and w = 0.4 everywhere and the tangential speed is 0.5: u* at every bed
// column is the log-law root for U = 0.5, y1 = 0.005 (u* = 0.0288577 m/s, y1+ = 144). Reading one face instead
// of the average would give 0.45 or 0.15 for u. Tolerance 1e-12 relative (bisection vs Newton).
TEST(BedShearVelocity, FieldVersionUsesCellCentreTangentialSpeed) {
  auto sim_p = make_sim(box_case(4, 0.4, 2, 0.1, "periodic", true));
  Simulation& sim = *sim_p;
  const Grid& g = sim.grid;
  ASSERT_DOUBLE_EQ(g.yc[0], 0.005);
  sim.st.u.fill(0.0);
  sim.st.v.fill(0.0);
  sim.st.w.fill(0.0);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        sim.st.u(i, j, k) = 0.3 * (i % 2 == 0 ? 1.5 : 0.5);
        sim.st.w(i, j, k) = 0.4 * (k % 2 == 0 ? 1.5 : 0.5);
      }
  apply_velocity_bc(sim.bnd, sim.decomp, sim.st.u, sim.st.v, sim.st.w, sim.st.outflow_velocity);
  std::vector<double> ustar;
  bed_shear_velocity(g, sim.ext, sim.st.u, sim.st.w, sim.cfg.nu, ustar);
  ASSERT_EQ(ustar.size(), 8u);
  const double ref = log_law_bisection(0.5, 0.005, 1e-6);
  for (std::size_t q = 0; q < 8; ++q) EXPECT_LT(rel(ustar[q], ref), 1e-12) << q << ": " << ustar[q] << " vs " << ref;
}
