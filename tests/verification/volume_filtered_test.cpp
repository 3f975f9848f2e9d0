// The volume-filtered equations of the coupling (particles.volume_filtered):
//  - Packed bed against Ergun (1952): fixed spheres of d = 0.9 mm, one at each cell centre of a
//    periodic box with free-slip floor and lid (a uniform fluid fraction eps = 1 - pi/6 0.9^3 =
//    0.618), water driven through it by a body force G along x (the mean pressure gradient).
//    In the steady state the water's momentum balance per volume, eps rho G = n F_drag, with the
//    Gidaspow drag (its Ergun branch below eps = 0.8) is Ergun's law
//      rho G = 150 mu (1 - eps)^2 U / (eps^3 d^2) + 1.75 rho (1 - eps) U^2 / (eps^3 d)
//    for the superficial velocity U = eps u. At three speeds (Re_p = 0.9-9) the measured U must
//    satisfy it to 1e-6 (achieved ~1e-9: the steady state is reached to round-off; the
//    tolerance leaves room for the residual transient). Without the fluid fraction in the
//    exchange term (the dilute form) U is off by a factor of about eps: the test sees it.
//  - Continuity: with particles settling through the water, after every fluid step
//    div(eps u) + d eps / dt = 0 to 1e-12 of max|u| / h (the projection of the superficial
//    velocity; achieved ~1e-16).
//  - The pressure-gradient force: a particle in a uniform kinematic pressure gradient gp with a
//    body force G feels -(rho_f / rho_p)(g - G + gp) per unit mass besides the drag (hand value).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coupling/fluid_forces.hpp"
#include "coupling/particles_setup.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

constexpr double kRho = 998.2, kNu = 1.0e-6, kMu = kRho * kNu, kH = 1e-3, kD = 0.9e-3;

std::string bed_case(double body_force) {
  return R"(
[domain]
length = [0.008, 0.004, 0.004]
gravity = 0.0
body_force = [)" + std::to_string(body_force) + R"(, 0.0, 0.0]
[grid]
cells = [8, 4, 4]
)" + testing::kLaminarWater + R"()" + testing::kFreeSlipYPeriodicXZ + R"(
[particles]
coupling = "two_way"
drag = "gidaspow"
volume_filtered = true
dt = 1e-3
[[particles.materials]]
density = 2650.0
fixed = true
[[particles.injection]]  # never due: the bed is placed by hand on the cell centres
start = 100.0
count = 1
diameter = 0.9e-3
)";
}

double ergun_gradient(double U, double eps) {  // pressure gradient over density, m/s2
  return (150.0 * kMu * (1 - eps) * (1 - eps) * U / (eps * eps * eps * kD * kD) +
          1.75 * kRho * (1 - eps) * U * U / (eps * eps * eps * kD)) /
         kRho;
}

TEST(VolumeFiltered, PackedBedFollowsErgun) {
  const double eps = 1.0 - std::numbers::pi / 6.0 * std::pow(kD / kH, 3);
  for (double U_target : {1e-3, 3e-3, 1e-2}) {
    const double G = ergun_gradient(U_target, eps);
    auto sim = testing::make_coupled_sim(bed_case(G), MPI_COMM_SELF);
    DemSystem& dem = *sim->particles->dem;
    const Grid& g = sim->grid;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) dem.add_particle(0.5 * kD, 0, {(i + 0.5) * kH, g.yc[j], (k + 0.5) * kH}, {});
    dem.initialize();
    // Relaxation rate of the water in the bed: (1 - eps) 18 nu f / (eps d^2) with f of Ergun
    // (~70-130 /s here); 400 steps of 1 ms are > 25 e-folding times.
    for (int n = 0; n < 400; ++n) testing::coupled_step(*sim, 1e-3);
    double U = 0.0;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) U += sim->particles->fraction.u(i, j, k) * sim->st.u(i, j, k);
    U /= g.cells();
    const ParticleStore& p = dem.particles();
    double vmax = 0;
    for (size_t i = 0; i < p.n_local; ++i) vmax = std::max(vmax, norm(p.vel[i]));
    const double err = std::abs(ergun_gradient(U, eps) - G) / G;
    std::printf("U = %.6e m/s (Ergun at rho G: %.6e), eps = %.4f, Re_p = %.3f: relative error of the gradient %.2e\n",
                U, U_target, eps, U / eps * kD / kNu, err);
    EXPECT_EQ(p.n_local, size_t(g.cells()));
    EXPECT_EQ(vmax, 0.0);  // the bed is held in place
    EXPECT_LT(err, 1e-6);
  }
}

TEST(VolumeFiltered, ProjectionKeepsFilteredContinuity) {
  std::string text = bed_case(0.0);
  // Heavy particles settling through the water: a fluid fraction that changes every step.
  text.replace(text.find("gravity = 0.0"), 13, "gravity = 9.81");
  text.replace(text.find("fixed = true"), 12, "fixed = false");
  text.replace(text.find("y_lo = { type = \"free_slip\" }"), 29, "y_lo = { type = \"wall\" }     ");
  text.replace(text.find("dt = 1e-3"), 9, "dt = 0.0");
  auto sim = testing::make_coupled_sim(text, MPI_COMM_SELF);
  DemSystem& dem = *sim->particles->dem;
  const Grid& g = sim->grid;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 1; j < g.ny; ++j)
      for (int i = 0; i < g.nx; i += 2)
        dem.add_particle(0.4 * kD, 0, {(i + 0.3 + 0.1 * j) * kH, g.yc[j] + 0.1 * kH * k, (k + 0.6) * kH}, {});
  dem.initialize();
  const FluidFraction& ff = sim->particles->fraction;
  double worst = 0, changed = 0;
  for (int n = 0; n < 30; ++n) {
    testing::coupled_step(*sim, 2e-3);
    const FlowState& st = sim->st;
    double umax = 0, res = 0;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const double div = (ff.u(i, j, k) * st.u(i, j, k) - ff.u(i - 1, j, k) * st.u(i - 1, j, k)) / g.dx +
                             (ff.v(i, j, k) * st.v(i, j, k) - ff.v(i, j - 1, k) * st.v(i, j - 1, k)) / g.dyf[j] +
                             (ff.w(i, j, k) * st.w(i, j, k) - ff.w(i, j, k - 1) * st.w(i, j, k - 1)) / g.dz;
          res = std::max(res, std::abs(div + ff.rate(i, j, k)));
          changed = std::max(changed, std::abs(ff.rate(i, j, k)));
          umax = std::max({umax, std::abs(st.u(i, j, k)), std::abs(st.v(i, j, k)), std::abs(st.w(i, j, k))});
        }
    worst = std::max(worst, res * kH / umax);
  }
  std::printf("largest |div(eps u) + d eps/dt| h / max|u| over 30 steps: %.2e; largest |d eps/dt| %.3g /s\n", worst,
              changed);
  EXPECT_GT(changed, 1e-3);  // the particles do move the fraction
  EXPECT_LT(worst, 1e-12);
}

TEST(VolumeFiltered, PressureGradientForce) {
  auto sim = testing::make_coupled_sim(bed_case(0.5), MPI_COMM_SELF);
  const Grid& g = sim->grid;
  Field gp[3] = {Field(g.nx, g.ny, g.nz, g.ng, 0.2), Field(g.nx, g.ny, g.nz, g.ng, -3.0),
                 Field(g.nx, g.ny, g.nz, g.ng, 0.05)};
  FluidAtParticles f;
  f.grid = &g;
  f.decomp = &sim->decomp;
  f.u = &sim->st.u;
  f.v = &sim->st.v;
  f.w = &sim->st.w;
  f.rho = kRho;
  f.mu = kMu;
  f.gravity = {0.0, -9.81, 0.0};
  f.grad_p = gp;
  f.body_force = {0.5, 0.0, 0.0};
  DemSystem& dem = *sim->particles->dem;
  dem.add_particle(0.5 * kD, 0, {0.0031, 0.0017, 0.0022}, {});
  FluidRelaxation r;
  r.u_fluid.assign(1, {});
  r.accel.assign(1, {});
  r.rate.assign(1, 0.0);
  fluid_relaxation(f, dem.particles(), r);
  const double s = kRho / 2650.0;
  EXPECT_NEAR(r.accel[0].x, -s * (0.0 - 0.5 + 0.2), 1e-14);
  EXPECT_NEAR(r.accel[0].y, -s * (-9.81 - 3.0), 1e-13);
  EXPECT_NEAR(r.accel[0].z, -s * 0.05, 1e-14);
}

}  // namespace
}  // namespace turbid
