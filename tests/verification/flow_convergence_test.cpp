// Verification of the flow solver against analytic solutions, with the observed order of
// accuracy asserted. Each test halves the grid spacing twice; the expected order of the
// second-order discretisation is 2, and the tolerance (>= 1.8, or 1.7 for the limited scalar
// scheme) leaves room for the pre-asymptotic range on these small grids.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnostics/diagnostics.hpp"
#include "support/flow_case.hpp"

using namespace turbid;
using namespace turbid::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Taylor-Green vortex in the (x, z) plane, uniform in y between free-slip walls: an exact
// Navier-Stokes solution decaying as exp(-2 nu k^2 t). Tests advection, viscous terms,
// projection and time stepping together.
double taylor_green_error(int n) {
  const double L = 2 * kPi, nu = 0.05, T = 1.0;
  const std::string text = R"(
[domain]
length = [6.283185307179586, 1.0, 6.283185307179586]
gravity = 0.0
[grid]
cells = [)" + std::to_string(n) + ", 2, " + std::to_string(n) + R"(]
[fluid]
viscosity = 0.05
[time]
end = 1.0
[les]
model = "none"
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
y_lo = { type = "free_slip" }
y_hi = { type = "free_slip" }
)";
  auto sim = make_sim(text);
  set_velocity(
      *sim, [](double x, double, double z) { return std::sin(x) * std::cos(z); }, [](double, double, double) { return 0.0; },
      [](double x, double, double z) { return -std::cos(x) * std::sin(z); });
  const double dt = 0.25 * (L / n);  // CFL 0.25 at unit speed: the O(dt^3) time error stays below the O(h^2) one
  run_to(*sim, T, dt);
  const double decay = std::exp(-2.0 * nu * T);
  double err = 0.0;
  const Grid& g = sim->grid;
  const Decomp& d = sim->decomp;
  for (int k = 0; k < d.nzl; ++k)
    for (int i = 0; i < d.nxl; ++i) {
      const double xf = (d.i0 + i + 1) * g.dx, zc = g.z_centre(d.k0 + k);
      err = std::max(err, std::abs(sim->st.u(i, 0, k) - decay * std::sin(xf) * std::cos(zc)));
    }
  return global_max(sim->decomp, err);
}

}  // namespace

TEST(FlowVerification, TaylorGreenSecondOrder) {
  const double e16 = taylor_green_error(16), e32 = taylor_green_error(32), e64 = taylor_green_error(64);
  const double p1 = observed_order(e16, e32), p2 = observed_order(e32, e64);
  // Achieved max error 7.26e-5 on 64^2 (1.14e-3, 2.89e-4 on 16^2, 32^2); 2e-4 is 2.8x.
  EXPECT_LT(e64, 2e-4);
  EXPECT_GT(p1, 1.8) << "errors " << e16 << " " << e32;
  EXPECT_GT(p2, 1.8) << "errors " << e32 << " " << e64;
}

namespace {

// Plane Poiseuille flow between no-slip walls driven by a uniform body force f on a stretched
// (two-sided tanh) grid: u(y) = f / (2 nu) y (H - y). Run to the steady state with implicit
// vertical diffusion (large steps), which also verifies that option.
double poiseuille_error(int ny, const std::string& stretching) {
  const std::string text = R"(
[domain]
length = [1.0, 1.0, 1.0]
gravity = 0.0
body_force = [1.0, 0.0, 0.0]
[grid]
cells = [4, )" + std::to_string(ny) + R"(, 1]
stretching = ")" + stretching + R"("
beta = 1.5
[fluid]
viscosity = 0.1
[time]
end = 1.0
implicit_vertical_diffusion = true
[les]
model = "none"
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)";
  auto sim = make_sim(text);
  // 4 viscous times H^2/nu: the slowest mode has decayed by exp(-4 pi^2), far below the
  // discretisation error.
  run_to(*sim, 40.0, 0.5);
  double err = 0.0, umax = 0.0;
  const Grid& g = sim->grid;
  for (int j = 0; j < g.ny; ++j) {
    const double exact = 1.0 / (2.0 * 0.1) * g.yc[j] * (1.0 - g.yc[j]);
    err = std::max(err, std::abs(sim->st.u(0, j, 0) - exact));
    umax = std::max(umax, exact);
  }
  return global_max(sim->decomp, err) / umax;
}

}  // namespace

TEST(FlowVerification, PoiseuilleStretchedGridSecondOrder) {
  const double e16 = poiseuille_error(16, "tanh_both"), e32 = poiseuille_error(32, "tanh_both"),
               e64 = poiseuille_error(64, "tanh_both");
  EXPECT_LT(e64, 1e-3);
  EXPECT_GT(observed_order(e16, e32), 1.8) << e16 << " " << e32;
  EXPECT_GT(observed_order(e32, e64), 1.8) << e32 << " " << e64;
  // On a uniform grid the discrete steady solution of the parabola is exact (second difference
  // of a quadratic) up to the half-cell wall treatment, which is also second order.
  EXPECT_GT(observed_order(poiseuille_error(16, "uniform"), poiseuille_error(32, "uniform")), 1.8);
}

namespace {

// Advection-diffusion of a sine wave by a uniform stream in a periodic box:
// c = 1 + 0.5 exp(-kappa k^2 t) sin(k (x - U t)). L1 error of the MUSCL/van Leer scheme.
double scalar_error(int n) {
  const std::string text = R"(
[domain]
length = [1.0, 1.0, 1.0]
gravity = 0.0
[grid]
cells = [)" + std::to_string(n) + R"(, 2, 1]
[fluid]
viscosity = 1.0e-3
[time]
end = 1.0
[les]
model = "none"
[[scalars]]
name = "tracer"
diffusivity = 2.0e-3
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
y_lo = { type = "free_slip" }
y_hi = { type = "free_slip" }
)";
  auto sim = make_sim(text);
  const double k = 2 * kPi, U = 1.0, kappa = 2e-3, T = 1.0;
  set_velocity(
      *sim, [](double, double, double) { return 1.0; }, [](double, double, double) { return 0.0; },
      [](double, double, double) { return 0.0; });
  set_scalar(*sim, 0, [&](double x, double, double) { return 1.0 + 0.5 * std::sin(k * x); });
  run_to(*sim, T, 0.2 / n);
  double err = 0.0;
  const Grid& g = sim->grid;
  const Decomp& d = sim->decomp;
  for (int i = 0; i < d.nxl; ++i) {
    const double x = g.x_centre(d.i0 + i);
    err += std::abs(sim->st.c[0](i, 0, 0) - (1.0 + 0.5 * std::exp(-kappa * k * k * T) * std::sin(k * (x - U * T)))) / n;
  }
  return global_sum(sim->decomp, err);
}

}  // namespace

TEST(FlowVerification, ScalarAdvectionDiffusionOrder) {
  const double e32 = scalar_error(32), e64 = scalar_error(64), e128 = scalar_error(128);
  // Limiters clip the extrema, so the L1 order of MUSCL/van Leer on a sine is a little below 2.
  EXPECT_GT(observed_order(e32, e64), 1.7) << e32 << " " << e64;
  EXPECT_GT(observed_order(e64, e128), 1.7) << e64 << " " << e128;
  EXPECT_LT(e128, 1e-3);
}

namespace {

// Start-up Couette flow on a stretched (two-sided tanh) grid: fluid at rest between a fixed bed
// and a lid moving at U from t = 0. Exact solution
//   u = U eta - U sum_n 2 (-1)^(n+1) / (n pi) sin(n pi eta) exp(-n^2 pi^2 nu t / H^2),  eta = y/H.
// Explicit diffusion with a small fixed step (the time error stays far below the space error).
std::string couette_case(int ny, bool implicit = false) {
  return R"(
[domain]
length = [1.0, 1.0, 1.0]
gravity = 0.0
[grid]
cells = [4, )" + std::to_string(ny) + R"(, 1]
stretching = "tanh_both"
beta = 1.5
[fluid]
viscosity = 0.01
[time]
end = 1.0
implicit_vertical_diffusion = )" + std::string(implicit ? "true" : "false") + R"(
[les]
model = "none"
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
y_hi = { type = "wall", velocity = [1.0, 0.0, 0.0] }
)";
}

double couette_exact(double eta, double t) {
  double u = eta;
  for (int n = 1; n < 400; ++n)
    u -= 2.0 * ((n % 2) ? 1.0 : -1.0) / (n * kPi) * std::sin(n * kPi * eta) * std::exp(-n * n * kPi * kPi * 0.01 * t);
  return u;
}

double couette_error(int ny, double t_end) {
  auto sim = make_sim(couette_case(ny));
  const Grid& g = sim->grid;
  double hmin = 1.0;
  for (int j = 0; j < g.ny; ++j) hmin = std::min(hmin, g.dyf[j]);
  run_to(*sim, t_end, 0.1 * hmin * hmin / 0.01);
  double err = 0.0;
  for (int j = 0; j < g.ny; ++j) err = std::max(err, std::abs(sim->st.u(0, j, 0) - couette_exact(g.yc[j], t_end)));
  return global_max(sim->decomp, err);
}

}  // namespace

TEST(FlowVerification, CouetteStretchedGrid) {
  // Transient: second order in space.
  const double e16 = couette_error(16, 5.0), e32 = couette_error(32, 5.0), e64 = couette_error(64, 5.0);
  EXPECT_GT(observed_order(e16, e32), 1.8) << e16 << " " << e32;
  EXPECT_GT(observed_order(e32, e64), 1.8) << e32 << " " << e64;
  // Steady state: the linear profile is the exact discrete solution on any grid, including the
  // mirrored wall ghosts (2 U - u) of the moving lid; after 10 viscous times only round-off and
  // exp(-10 pi^2) remain (implicit vertical diffusion, large steps: same steady state).
  auto sim = make_sim(couette_case(24, true));
  const Grid& g = sim->grid;
  run_to(*sim, 1000.0, 5.0);
  double err = 0.0;
  for (int j = 0; j < g.ny; ++j) err = std::max(err, std::abs(sim->st.u(1, j, 0) - g.yc[j]));
  EXPECT_LT(err, 1e-10);
}
