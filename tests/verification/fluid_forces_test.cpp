// The lift and the water's acceleration on the particles (particles.lift, fluid_acceleration),
// through the coupling as a case uses it.
//  - The water's velocity gradients at the cell centres (FluidKinematics) of a linear velocity
//    field on a stretched grid are exact: the vorticity and the advective acceleration
//    (u . grad) u to 1e-12 relative.
//  - Saffman-Mei lift on a sphere held at rest in a linear shear flow u = G y: the coupled
//    acceleration times the mass is the hand value 6.46/4 d^2 sqrt(rho mu / G) C G s, s = G y_p,
//    with Mei's C, to 1e-12 relative (round-off; measured 2e-16); it points to +y, the faster side, for the
//    lagging sphere and to -y for one leading the flow; a free sphere released there gains a
//    velocity towards +y, and none without the lift.
//  - Uniformly accelerating water (u = G t along x, from a body force in a periodic box) and a
//    quartz sphere (rho_p / rho_f = 2.65, C_A = 1/2, Stokes drag) released at rest in it. With
//    the added-mass force C_A m_f (Du/Dt - dv/dt) and the fluid-acceleration force m_f Du/Dt,
//    the slip s = u - v obeys (rho_p + C_A rho_f) ds/dt = (rho_p - rho_f) G - rho_p s / tau_d,
//    tau_d = rho_p d^2 / (18 mu), so s -> s_inf = G d^2 (rho_p - rho_f) / (18 mu) (the settling
//    velocity under a gravity G, whatever C_A) with the time constant
//    tau = (rho_p + C_A rho_f) d^2 / (18 mu). Without the water's acceleration the slip goes to
//    (rho_p + C_A rho_f) / (rho_p - rho_f) = 1.91 times that.
//    The particles see the water of the start of each fluid step (the exponential kick is exact
//    for it; the first half DEM step of a fluid step takes the water of the step before), so
//    the velocity follows the step-by-step solution of that piecewise-constant water to
//    round-off (1e-10 of s_inf; measured 7e-14), the closed form within G dt (the lag of the
//    held water: measured 0.52 G dt), and the slip at the end of each step tends to
//    s_inf + G (dt + h) / 2, h the DEM step (within 2e-4 of s_inf; measured 5e-5, the second-order
//    term G dt^2 / (12 tau)).
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/fluid_forces.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

constexpr double kD = 100e-6, kRhoP = 2650.0, kRho = 998.2, kNu = 1.0e-6, kMu = kNu * kRho;

std::string held_case(const std::string& particle_lines, const std::string& body_force = "0.0") {
  return R"(
[domain]
length = [0.004, 0.008, 0.004]
gravity = 0.0
body_force = [)" + body_force + R"(, 0.0, 0.0]
[grid]
cells = [4, 8, 4]
stretching = "tanh_bottom"
)" + testing::kLaminarWater + R"(
)" + testing::kFreeSlipYPeriodicXZ + R"(
[particles]
coupling = "one_way"
drag = "stokes"
)" + particle_lines + testing::hand_placed_quartz("100e-6", "5e6");
}

// Sets u, v, w on every node, ghosts included, to a linear field A x + c (exact for the
// interpolation and the differences).
void set_linear(Simulation& sim, const double A[3][3], const Vec3& c) {
  auto component = [&](int r) {
    return [&, r](double x, double y, double z) { return A[r][0] * x + A[r][1] * y + A[r][2] * z + c[r]; };
  };
  testing::set_velocity_all_nodes(sim, component(0), component(1), component(2));
}

TEST(FluidForces, VelocityGradientsOfALinearField) {
  auto sim = testing::make_coupled_sim(held_case("lift = \"saffman_mei\"\nfluid_acceleration = true"), MPI_COMM_SELF);
  const double A[3][3] = {{0.3, -1.2, 0.5}, {0.7, 0.1, -0.4}, {-0.2, 0.9, -0.4}};  // trace-free
  const Vec3 c{0.01, -0.02, 0.005};
  set_linear(*sim, A, c);
  FluidKinematics& kin = sim->particles->kinematics;
  update_fluid_kinematics(kin, sim->grid, sim->decomp);
  const Grid& g = sim->grid;
  const Vec3 omega{A[2][1] - A[1][2], A[0][2] - A[2][0], A[1][0] - A[0][1]};
  double worst_w = 0, worst_a = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Vec3 x{(i + 0.5) * g.dx, g.yc[j], (k + 0.5) * g.dz};
        Vec3 uc = c, adv{};
        for (int r = 0; r < 3; ++r) uc[r] += A[r][0] * x.x + A[r][1] * x.y + A[r][2] * x.z;
        for (int r = 0; r < 3; ++r) adv[r] = A[r][0] * uc.x + A[r][1] * uc.y + A[r][2] * uc.z;
        for (int r = 0; r < 3; ++r) {
          worst_w = std::max(worst_w, std::abs(kin.vorticity[r](i, j, k) - omega[r]) / norm(omega));
          // The first update has no earlier velocity: Du/Dt is the advective part alone.
          worst_a = std::max(worst_a, std::abs(kin.acceleration[r](i, j, k) - adv[r]) / norm(adv));
        }
      }
  std::printf("linear field: vorticity error %.2e, advective acceleration error %.2e (relative)\n", worst_w, worst_a);
  EXPECT_LT(worst_w, 1e-12);
  EXPECT_LT(worst_a, 1e-12);
}

// The lift on a sphere at rest (or moving with velocity vel) at height y in u = G y.
struct ShearLift {
  Vec3 force;      // N, from the coupled acceleration
  Vec3 velocity;   // after a short free flight
};
ShearLift shear_lift(double G, const Vec3& x, const Vec3& vel, bool lift) {
  auto sim = testing::make_coupled_sim(held_case(lift ? "lift = \"saffman_mei\"" : ""), MPI_COMM_SELF);
  const double A[3][3] = {{0, G, 0}, {0, 0, 0}, {0, 0, 0}};
  set_linear(*sim, A, {});
  DemSystem& dem = *sim->particles->dem;
  dem.add_particle(0.5 * kD, 0, x, vel);
  start_particle_source(*sim->particles, sim->grid, sim->decomp, sim->st.p);
  dem.initialize();
  ShearLift out;
  const FluidRelaxation& r = dem.fluid();
  if (!r.coupled.empty()) out.force = dem.particles().mass(0) * r.coupled[0];
  dem.advance(2e-4);  // a tenth of the response time
  out.velocity = dem.particles().vel[0];
  return out;
}

TEST(FluidForces, SaffmanMeiLiftInALinearShearFlow) {
  const double G = 20.0;
  const Vec3 x{0.0021, 0.0037, 0.0018};
  const ShearLift lag = shear_lift(G, x, {}, true);
  // By hand: slip s = G y along x, vorticity (0, 0, -G), (s x) x (-G z) = s G y.
  const double s = G * x.y, re_p = s * kD / kNu, re_w = G * kD * kD / kNu, beta = 0.5 * re_w / re_p;
  ASSERT_LT(re_p, 40.0);
  const double C = (1 - 0.3314 * std::sqrt(beta)) * std::exp(-0.1 * re_p) + 0.3314 * std::sqrt(beta);
  const double want = 6.46 / 4 * kD * kD * std::sqrt(kRho * kMu / G) * C * s * G;
  std::printf("Saffman-Mei lift at rest in shear G = %g /s, slip %.4g m/s (Re_p = %.3f, Re_w = %.3f, C = %.4f): "
              "%.6e N, by hand %.6e N (relative difference %.1e)\n", G, s, re_p, re_w, C, lag.force.y, want,
              lag.force.y / want - 1);
  EXPECT_NEAR(lag.force.y / want, 1.0, 1e-12);
  EXPECT_NEAR(lag.force.x, 0.0, 1e-12 * want);
  EXPECT_NEAR(lag.force.z, 0.0, 1e-12 * want);
  EXPECT_GT(lag.velocity.y, 0.0);  // the lagging sphere drifts to the faster side
  const ShearLift lead = shear_lift(G, x, {2 * s, 0, 0}, true);
  EXPECT_LT(lead.force.y, 0.0);  // the leading one to the slower side
  EXPECT_LT(lead.velocity.y, 0.0);
  const ShearLift none = shear_lift(G, x, {}, false);
  EXPECT_EQ(none.velocity.y, 0.0);
}

// The slip of a sphere released at rest in water accelerating at G, after n_steps fluid steps
// of dt; also the worst errors against the step-by-step and the closed-form solutions.
struct Accelerating {
  double slip_end = 0, err_discrete = 0, err_closed = 0;
  double dem_dt = 0;
};
Accelerating accelerating_water(bool fluid_acceleration, double G, double dt, int n_steps) {
  auto sim = testing::make_coupled_sim(
      held_case(fluid_acceleration ? "fluid_acceleration = true" : "", std::to_string(G)), MPI_COMM_SELF);
  DemSystem& dem = *sim->particles->dem;
  dem.add_particle(0.5 * kD, 0, {0.002, 0.004, 0.002}, {});
  // The water's first step alone, so that Du/Dt has an earlier velocity from the particles' first step on.
  start_particle_source(*sim->particles, sim->grid, sim->decomp, sim->st.p);
  dem.initialize();
  advance(*sim, dt);
  const double ca = 0.5, inertia = kRhoP / (kRhoP + ca * kRho), tau_d = kRhoP * kD * kD / (18 * kMu);
  const double rate = inertia / tau_d, b = fluid_acceleration ? (1 + ca) * kRho / kRhoP * G : 0.0;
  const double tau = tau_d / inertia, s_inf = G * kD * kD * (kRhoP - kRho) / (18 * kMu);
  const double u0 = sim->st.u(0, 0, 0);
  // The first half DEM step of each fluid step takes the forces of the step before (DemSystem).
  const long n_sub = std::max(1L, static_cast<long>(std::ceil(dt / dem.settings().dt - 1e-9)));
  const double half = 0.5 * dt / double(n_sub);
  auto relax = [&](double v, double uf, double acc, double t) {
    const double w = uf + inertia * acc / rate;
    return w + (v - w) * std::exp(-rate * t);
  };
  double v_ref = 0, u_old = 0, b_old = 0;  // initialize() saw still water and no acceleration
  Accelerating out;
  out.dem_dt = 2 * half;
  for (int n = 0; n < n_steps; ++n) {
    const double un = sim->st.u(1, 2, 3);
    v_ref = relax(relax(v_ref, u_old, b_old, half), un, b, dt - half);
    u_old = un;
    b_old = b;
    testing::coupled_step(*sim, dt);
    const double t = dem.time(), v = dem.particles().vel[0].x;
    const double s = s_inf + (u0 - s_inf) * std::exp(-t / tau);  // s(0) = u0
    const double v_closed = u0 + G * t - s;
    out.err_discrete = std::max(out.err_discrete, std::abs(v - v_ref) / s_inf);
    out.err_closed = std::max(out.err_closed, std::abs(v - v_closed) / (G * dt));
    out.slip_end = sim->st.u(2, 5, 1) - v;
  }
  out.slip_end /= s_inf;
  EXPECT_NEAR(dem.particles().vel[0].y, 0.0, 1e-15);
  return out;
}

TEST(FluidForces, SphereInUniformlyAcceleratingWater) {
  const double G = 1.0, tau = (kRhoP + 0.5 * kRho) * kD * kD / (18 * kMu), dt = tau / 50;
  const double s_inf = G * kD * kD * (kRhoP - kRho) / (18 * kMu);
  const Accelerating with = accelerating_water(true, G, dt, 600);  // 12 tau
  const Accelerating without = accelerating_water(false, G, dt, 600);
  // The slip against the water at the end of a step: the water held over the step (G dt / 2),
  // and over the first half DEM step the water of the step before (G h / 2).
  const double lag = 0.5 * G * (dt + with.dem_dt) / s_inf;
  std::printf("accelerating water, G = %g m/s2, s_inf = %.5e m/s, tau = %.4g s, dt = tau/50:\n"
              "  with Du/Dt: slip at 12 tau %.6f s_inf (s_inf + G (dt + h)/2: %.6f), step-by-step error %.2e s_inf, "
              "closed-form error %.3f G dt\n  without: slip %.4f s_inf (closed form %.4f)\n",
              G, s_inf, tau, with.slip_end, 1 + lag, with.err_discrete, with.err_closed, without.slip_end,
              (kRhoP + 0.5 * kRho) / (kRhoP - kRho) + lag);
  EXPECT_LT(with.err_discrete, 1e-10);
  EXPECT_LT(with.err_closed, 1.0);
  EXPECT_NEAR(with.slip_end, 1 + lag, 2e-4);
  EXPECT_NEAR(without.slip_end, (kRhoP + 0.5 * kRho) / (kRhoP - kRho) + lag, 2e-4);
}

}  // namespace
}  // namespace turbid
