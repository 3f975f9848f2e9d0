// Convective outflow (src/flow/outflow.cpp): a vortex carried by a uniform stream leaves the
// domain through it. The reference is the same vortex in a domain twice as long (same cells, same
// fixed step), whose outflow is far away; where the two domains overlap, their difference is what
// the outflow of the short one sends back into the flow (in incompressible flow through the
// pressure, at once, and through the boundary values), and on the face x = L, how far the
// convected boundary value is from the velocity that should pass there. Measured relative to the
// vortex's peak disturbance speed.
//
// Set-up: 2-D channel L x H = 2 x 1 m, free-slip bed and top, uniform inflow U = 0.1 m/s at x_lo,
// convective outflow at x_hi, no SGS model, nu = 1e-5 m2/s (U R / nu = 1000; the vortex's decay
// is the same in both domains), 64 cells per metre. Gaussian vortex, streamfunction
// psi = U y + A R exp(-r^2 / (2 R^2)), R = 0.1 m = 6.4 dx, A = 0.25 U, centre at (1.2, 0.5): peak
// disturbance speed A e^(-1/2) at r = R. The field is set from psi at the cell corners, so it is
// discretely divergence-free. Its centre reaches the outflow after (L - 1.2) / U = 8 s; the run
// goes to 14 s (centre 6 R beyond the outflow).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "support/flow_case.hpp"

using namespace turbid;
using namespace turbid::testing;

namespace {

constexpr double kU = 0.1, kR = 0.1, kA = 0.25 * kU, kX0 = 1.2, kY0 = 0.5, kH = 1.0, kL = 2.0;
constexpr int kCellsPerMetre = 64;

std::string channel(double length) {
  const int nx = int(std::lround(length * kCellsPerMetre));
  return R"(
[domain]
length = [)" + std::to_string(length) + R"(, 1.0, 0.01]
gravity = 0.0
[grid]
cells = [)" + std::to_string(nx) + R"(, 64, 1]
[fluid]
viscosity = 1.0e-5
[time]
end = 100.0
[les]
model = "none"
[boundary]
x_lo = { type = "inflow", velocity = 0.1 }
x_hi = { type = "outflow" }
y_lo = { type = "free_slip" }
y_hi = { type = "free_slip" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)";
}

double psi(double x, double y) {
  const double r2 = (x - kX0) * (x - kX0) + (y - kY0) * (y - kY0);
  return kU * y + kA * kR * std::exp(-0.5 * r2 / (kR * kR));
}

// u = d(psi)/dy and v = -d(psi)/dx as differences of psi between the corners of each face.
void set_vortex(Simulation& sim) {
  const Grid& g = sim.grid;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double xf = (i + 1) * g.dx;
      sim.st.u(i, j, 0) = (psi(xf, g.yf[j + 1]) - psi(xf, g.yf[j])) / g.dyf[j];
      sim.st.v(i, j, 0) = j < g.ny - 1 ? -(psi(xf, g.yf[j + 1]) - psi(i * g.dx, g.yf[j + 1])) / g.dx : 0.0;
      sim.st.w(i, j, 0) = 0.0;
    }
  apply_velocity_bc(sim.bnd, sim.decomp, sim.st.u, sim.st.v, sim.st.w, sim.st.outflow_velocity);
}

// worst = max(worst, d), NaN sticking (a blown-up field must not read as a quiet one).
void take(double& worst, double d) {
  if (!(d <= worst)) worst = d;
}

// Largest |u - u_ref|, |v - v_ref| over the faces of the first nx cells of a (the short domain, its
// outflow face included).
double difference(const Simulation& a, const Simulation& ref) {
  double worst = 0.0;
  for (int j = 0; j < a.grid.ny; ++j)
    for (int i = 0; i < a.grid.nx; ++i) {
      take(worst, std::abs(a.st.u(i, j, 0) - ref.st.u(i, j, 0)));
      if (j < a.grid.ny - 1) take(worst, std::abs(a.st.v(i, j, 0) - ref.st.v(i, j, 0)));
    }
  return worst;
}

// Largest |u_b - u_ref| on the outflow face x = L: the boundary value the convective condition
// predicts against the velocity the long domain has there.
double outflow_difference(const Simulation& a, const Simulation& ref) {
  double worst = 0.0;
  const int i = a.grid.nx - 1;  // u(nx - 1) sits on x = (nx) dx = L
  for (int j = 0; j < a.grid.ny; ++j) take(worst, std::abs(a.st.u(i, j, 0) - ref.st.u(i, j, 0)));
  return worst;
}

// Largest disturbance speed |u - U|, |v| over the first nx cells of a domain.
double disturbance(const Simulation& a, int nx) {
  double worst = 0.0;
  for (int j = 0; j < a.grid.ny; ++j)
    for (int i = 0; i < nx; ++i) {
      take(worst, std::abs(a.st.u(i, j, 0) - kU));
      if (j < a.grid.ny - 1) take(worst, std::abs(a.st.v(i, j, 0)));
    }
  return worst;
}

}  // namespace

TEST(ConvectiveOutflow, VortexLeavesWithSmallReflection) {
  auto sim = make_sim(channel(kL));
  auto ref = make_sim(channel(2 * kL));
  set_vortex(*sim);
  set_vortex(*ref);
  const double peak = kA * std::exp(-0.5);
  // The sampled peak, within the grid's resolution of it.
  ASSERT_NEAR(disturbance(*sim, sim->grid.nx), peak, 0.05 * peak);
  const double dt = 0.02;  // CFL (U + A) dt / dx = 0.16
  double during = 0.0, at_outflow = 0.0;
  for (int n = 0; n < 700; ++n) {  // to t = 14 s
    advance(*sim, dt);
    advance(*ref, dt);
    take(during, difference(*sim, *ref));
    take(at_outflow, outflow_difference(*sim, *ref));
  }
  const double after = difference(*sim, *ref);
  // The reference's vortex is 6 R beyond x = L by now: the shared region is quiet there (achieved
  // 4.9e-4 of the peak, the dispersive trail of the vortex), well below what is measured.
  const double ref_left = disturbance(*ref, sim->grid.nx);
  std::printf("outflow reflection (of the vortex's peak speed): largest during the passage %.3e, left after it "
              "%.3e; outflow velocity error %.3e; the reference's disturbance left in [0, L] %.1e\n",
              during / peak, after / peak, at_outflow / peak, ref_left / peak);
  ASSERT_LT(ref_left, 0.01 * peak);
  // Achieved: 0.124 of the peak at most while the vortex crosses x = L (t = 8-9 s; the boundary
  // changes the flow next to it), and 0.048 left at t = 14 s. What is left is a wave packet of v
  // alternating in sign from cell to cell, 0.2-0.3 m long, going upstream at about U (the
  // 2 dx mode of central advection has group velocity -U), emitted where the vortex's v meets
  // the outflow's zero-gradient tangential condition; nu damps it slowly (0.08 at t = 11 s). Bounds
  // at 2x the achieved values: a phase speed x 0.5 or x 2 gives 0.47 and 0.31 during the passage,
  // a frozen outflow (no convection, only the flux correction) 1.4, the boundary value convected
  // from the wrong face 0.40; the tangential velocity mirrored as at a wall (v ghost = -v) 6.0
  // during and 2.5 after.
  EXPECT_LT(during, 0.25 * peak);
  EXPECT_LT(after, 0.10 * peak);
  // The outflow's normal velocity follows the long domain's at x = L to 5.7e-3 of the peak at
  // worst (the fixed phase speed U ignores the vortex's own velocity). This is the sharpest
  // measure of the condition itself: a phase speed x 1.1 gives 3.3e-2, x 1.25 8.0e-2, x 0.8
  // 9.0e-2. Bound 1.5e-2, 2.6x the achieved value.
  EXPECT_LT(at_outflow, 1.5e-2 * peak);
  EXPECT_LT(max_divergence(*sim), 1e-10);
}
