// One-way coupling: the fluid's velocity at a particle and the drag and buoyancy it feels.
//  - Interpolation: u, v, w set to linear functions of x, y, z at their own staggered nodes
//    (ghosts included) on a stretched grid are read back exactly at random points (trilinear
//    interpolation is exact for linear fields): to 1e-12 relative.
//  - A quartz sphere of 100 um released at rest in still water with Stokes drag follows
//    v(t) = w_t (1 - exp(-t / tau)), w_t = g (rho_p - rho_f) d^2 / (18 mu),
//    tau = (rho_p + C_A rho_f) d^2 / (18 mu) (eq. 41 and 42 of the seed paper, C_A = 1/2 and 0):
//    the DEM's kick integrates constant drag and buoyancy exactly, so to 1e-12 of w_t at every
//    output, through 20 tau.
//  - With Schiller-Naumann drag (Re_p ~ 0.6) the sphere reaches the law's terminal velocity
//    (SchillerNaumann::terminal_velocity, a Newton solve of the force balance) to 1e-9, and its
//    velocity history follows an RK4 solution of dv/dt = g' - v / tau(Re(v)) to the measured
//    error of the drag rate frozen over each DEM step (measured 3.6e-6 of w_t, tolerance 2e-5).
//  - In a uniform stream U along x, the sphere's horizontal velocity relaxes to U as
//    U (1 - exp(-t / tau)) (Stokes), to 1e-12 of U.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "coupling/fluid_forces.hpp"
#include "sediment/settling.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

constexpr double kD = 100e-6, kRhoP = 2650.0, kRho = 998.2, kNu = 1.0e-6, kG = 9.81;

std::string settling_case(const std::string& drag, double u0, double added_mass = 0.5) {
  return R"(
[domain]
length = [0.004, 0.02, 0.004]
[grid]
cells = [4, 16, 4]
stretching = "tanh_bottom"
)" + testing::kLaminarWater + R"([initial]
velocity = [)" + std::to_string(u0) + R"(, 0.0, 0.0]
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
y_lo = { type = "free_slip" }
y_hi = { type = "free_slip" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
[particles]
coupling = "one_way"
drag = ")" + drag + R"("
added_mass = )" + std::to_string(added_mass) + R"(
[[particles.materials]]
density = 2650.0
youngs_modulus = 5e6
[[particles.injection]]
min = [0.002, 0.015, 0.002]
max = [0.002001, 0.015001, 0.002001]
count = 1
diameter = 100e-6
)";
}

struct Sphere {
  std::unique_ptr<Simulation> sim;
  DemSystem* dem = nullptr;
};

Sphere release(const std::string& drag, double u0 = 0.0, double added_mass = 0.5) {
  Sphere s;
  s.sim = testing::make_coupled_sim(settling_case(drag, u0, added_mass), MPI_COMM_SELF);
  s.dem = s.sim->particles->dem.get();
  s.dem->initialize();
  return s;
}

TEST(ParticleFluid, InterpolationIsExactForLinearFields) {
  auto sim = testing::make_sim(settling_case("stokes", 0.0), MPI_COMM_SELF);
  const Grid& g = sim->grid;
  auto lin = [](double x, double y, double z, double a) { return a + 2.0 * x - 3.0 * y + 0.5 * z; };
  testing::set_velocity_all_nodes(
      *sim, [&](double x, double y, double z) { return lin(x, y, z, 1.0); },
      [&](double x, double y, double z) { return lin(x, y, z, 2.0); },
      [&](double x, double y, double z) { return lin(x, y, z, 3.0); });
  FluidAtParticles f;
  f.grid = &g;
  f.decomp = &sim->decomp;
  f.u = &sim->st.u;
  f.v = &sim->st.v;
  f.w = &sim->st.w;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0, g.lx), uy(0, g.ly), uz(0, g.lz);
  double worst = 0;
  for (int n = 0; n < 2000; ++n) {
    const Vec3 x{ux(rng), uy(rng), uz(rng)};
    const Vec3 got = fluid_velocity_at(f, x);
    const Vec3 want{lin(x.x, x.y, x.z, 1.0), lin(x.x, x.y, x.z, 2.0), lin(x.x, x.y, x.z, 3.0)};
    worst = std::max(worst, norm(got - want) / norm(want));
  }
  EXPECT_LT(worst, 1e-12);
}

// Stokes drag: tau = (2 rho_p + rho_f) d^2 / (36 mu) with the added mass of a sphere (C_A = 1/2,
// the seed paper's eq. 41), rho_p d^2 / (18 mu) without (eq. 42).
void stokes_settling(double added_mass) {
  Sphere s = release("stokes", 0.0, added_mass);
  const double mu = kNu * kRho, tau = (kRhoP + added_mass * kRho) * kD * kD / (18 * mu);
  const double wt = kG * (kRhoP - kRho) * kD * kD / (18 * mu);
  double worst = 0;
  for (int n = 1; n <= 40; ++n) {
    s.dem->advance(0.5 * tau);  // outer steps of tau/2, each many DEM steps
    const double t = s.dem->time(), v = s.dem->particles().vel[0].y;
    worst = std::max(worst, std::abs(v - (-wt * (1 - std::exp(-t / tau)))) / wt);
    EXPECT_NEAR(s.dem->particles().vel[0].x, 0.0, 1e-15);
  }
  std::printf("Stokes settling, C_A = %g: w_t = %.6g m/s, tau = %.4g s, largest error %.2e w_t over 20 tau\n",
              added_mass, wt, tau, worst);
  EXPECT_LT(worst, 1e-12);
}
TEST(ParticleFluid, StokesSettlingFromRest) { stokes_settling(0.5); }
TEST(ParticleFluid, StokesSettlingWithoutAddedMass) { stokes_settling(0.0); }

TEST(ParticleFluid, SchillerNaumannTerminalVelocityAndHistory) {
  Sphere s = release("schiller_naumann");
  const double mu = kNu * kRho;
  const double wt = SchillerNaumann{}.terminal_velocity({kD, kRhoP}, {kRho, mu, kG});
  // Reference: RK4 of dv/dt = g' - (18 mu f(Re) / (rho_p d^2)) v, 1e5 steps over the run.
  const double gp = kG * (1 - kRho / kRhoP), inertia = kRhoP / (kRhoP + 0.5 * kRho);
  auto accel = [&](double v) {
    const double re = std::abs(v) * kD / kNu;
    return inertia * (-gp - 18 * mu * SchillerNaumannDrag{}.factor(re, 1.0) / (kRhoP * kD * kD) * v);
  };
  const double tau = (kRhoP + 0.5 * kRho) * kD * kD / (18 * mu), t_end = 20 * tau;  // C_A = 1/2
  double v_ref = 0, t_ref = 0, worst = 0;
  const int per_output = 2500;
  for (int n = 1; n <= 40; ++n) {
    s.dem->advance(t_end / 40);
    for (int q = 0; q < per_output; ++q) {
      const double h = t_end / 40 / per_output;
      const double k1 = accel(v_ref), k2 = accel(v_ref + 0.5 * h * k1), k3 = accel(v_ref + 0.5 * h * k2),
                   k4 = accel(v_ref + h * k3);
      v_ref += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t_ref += h;
    }
    worst = std::max(worst, std::abs(s.dem->particles().vel[0].y - v_ref) / wt);
  }
  const double v_end = -s.dem->particles().vel[0].y;
  std::printf("Schiller-Naumann settling: terminal %.8g m/s (law %.8g, Re = %.3f), history error %.2e w_t, DEM dt %.3g s\n",
              v_end, wt, wt * kD / kNu, worst, s.dem->settings().dt);
  EXPECT_NEAR(v_end / wt, 1.0, 1e-9);
  EXPECT_LT(worst, 2e-5);  // measured 3.6e-6 (the rate frozen over each DEM step of 7e-7 s)
}

// Stiff drag at the LES step: a 12 um quartz grain (response time 2.5e-5 s) settling in still
// water with two-way coupling, stepped with fluid steps of 1 ms (the paper channel's LES steps
// are 2-5 ms), reaches the Schiller-Naumann terminal velocity and stays there, with no
// instability of the drag at 40 response times per step: within 2e-3 from the fifth step on
// (the issue asks 1 %; measured 3.3e-4, the water the grain drags down with it in two-way
// coupling; the exponential kick itself is exact for the drag held over a DEM sub-step).
TEST(ParticleFluid, TwelveMicronsAtTheLesStep) {
  std::string text = settling_case("schiller_naumann", 0.0);
  text.replace(text.find("coupling = \"one_way\""), 20, "coupling = \"two_way\"");
  text.replace(text.find("diameter = 100e-6"), 17, "diameter = 12e-6");
  auto sim = testing::make_coupled_sim(text, MPI_COMM_SELF);
  DemSystem& dem = *sim->particles->dem;
  dem.initialize();
  const double d = 12e-6, mu = kNu * kRho;
  const double wt = SchillerNaumann{}.terminal_velocity({d, kRhoP}, {kRho, mu, kG});
  double worst = 0;
  for (int n = 1; n <= 50; ++n) {
    testing::coupled_step(*sim, 1e-3);
    if (n >= 5) worst = std::max(worst, std::abs(-dem.particles().vel[0].y / wt - 1.0));
  }
  std::printf("12 um at 1 ms fluid steps: terminal velocity %.6e m/s (law %.6e), worst relative error after 5 steps %.2e\n",
              -dem.particles().vel[0].y, wt, worst);
  EXPECT_LT(worst, 2e-3);
}

TEST(ParticleFluid, RelaxesToAUniformStream) {
  const double u0 = 0.05;
  Sphere s = release("stokes", u0);
  const double tau = (kRhoP + 0.5 * kRho) * kD * kD / (18 * kNu * kRho);
  double worst = 0;
  for (int n = 1; n <= 20; ++n) {
    s.dem->advance(0.5 * tau);
    const double t = s.dem->time();
    worst = std::max(worst, std::abs(s.dem->particles().vel[0].x - u0 * (1 - std::exp(-t / tau))) / u0);
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace turbid

namespace turbid {
namespace {

// Two-way coupling conserves momentum: spheres thrown through still water in a box periodic in x
// and z, between free-slip walls, without gravity. The water's horizontal momentum changes only
// through the particles' reaction (advection, viscosity and the pressure of a periodic box
// conserve it), so the total of water and particles must stay at the particles' initial
// momentum: to round-off (1e-12 of it) after each of 40 fluid steps, while the particles hand
// most of it to the water. In every step, the force the water receives (its momentum source) and
// the particles' change of momentum add to zero in x, y and z to 1e-12 of that momentum.
// With "four_way" the particles also collide (contacts conserve momentum too); with "two_way"
// they do not touch each other (no particle contact in the whole run). `keys` go into
// [particles]: with a transfer kernel 3 cells wide (kernel_width: the reaction smoothed by the
// diffusion filter, across the periodic faces and against the walls) the force the water
// receives is still what the particles lose; with the lift and the water's acceleration the water
// takes their reaction too: the total stays to round-off while the lift acts (its largest
// acceleration on a particle is printed and must be more than 1e-3 of the drag's).
void conserves_momentum(const std::string& coupling, const std::string& keys = "") {
  std::string text = R"(
[domain]
length = [0.02, 0.02, 0.02]
gravity = 0.0
[grid]
cells = [12, 12, 12]
stretching = "tanh_both"
beta = 1.0
[time]
end = 1.0
[les]
model = "smagorinsky"
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
y_lo = { type = "free_slip" }
y_hi = { type = "free_slip" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
[particles]
coupling = "COUPLING"
[[particles.materials]]
density = 2500.0
youngs_modulus = 5e6
[[particles.injection]]
min = [0.0, 0.006, 0.0]
max = [0.02, 0.014, 0.02]
velocity = [0.3, 0.05, 0.1]
count = 150
diameter = 0.6e-3
[[particles.injection]]  # thrown against the first: collisions (four-way)
min = [0.0, 0.006, 0.0]
max = [0.02, 0.014, 0.02]
velocity = [-0.1, -0.05, -0.05]
count = 150
diameter = 0.6e-3
)";
  text.replace(text.find("\"COUPLING\""), 10, "\"" + coupling + "\"\n" + keys);
  auto sim = testing::make_coupled_sim(text, MPI_COMM_SELF);
  const Config& c = sim->cfg;
  DemSystem& dem = *sim->particles->dem;
  dem.initialize();
  const Grid& g = sim->grid;
  long touches = 0;
  auto momentum = [&](int axis) {  // [water, particles], kg m/s
    double water = 0, grains = 0;
    const Field& f = axis == 0 ? sim->st.u : sim->st.w;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) water += c.density * f(i, j, k) * g.dx * g.dyf[j] * g.dz;
    const ParticleStore& p = dem.particles();
    for (size_t i = 0; i < p.n_local; ++i) grains += p.mass(i) * (axis == 0 ? p.vel[i].x : p.vel[i].z);
    return std::array<double, 2>{water, grains};
  };
  // The force the water receives over a step (the source per unit mass times rho, the nodes'
  // volume and dt; y: the v nodes below the top face) against what the particles lose.
  auto particle_momentum = [&] {
    Vec3 m;
    const ParticleStore& p = dem.particles();
    for (size_t i = 0; i < p.n_local; ++i) m += p.mass(i) * p.vel[i];
    return m;
  };
  auto water_received = [&](double dt) {
    const ParticleSystem& ps = *sim->particles;
    Vec3 f;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const double v = c.density * g.dx * g.dz * dt;
          f += Vec3{v * g.dyf[j] * ps.su(i, j, k), j < g.ny - 1 ? v * g.dyc[j] * ps.sv(i, j, k) : 0.0,
                    v * g.dyf[j] * ps.sw(i, j, k)};
        }
    return f;
  };
  const auto x0 = momentum(0), z0 = momentum(2);
  const double dt = 2e-3;
  double ex = 0, ez = 0, exchange = 0, coupled_max = 0, drag_max = 0;
  long wall_touches = 0;
  for (int n = 0; n < 40; ++n) {
    const Vec3 p0 = particle_momentum();
    testing::coupled_step(*sim, dt);
    touches += dem.totals().contacts;
    wall_touches += dem.totals().wall_contacts;
    const Vec3 balance = water_received(dt) + particle_momentum() - p0;
    exchange = std::max({exchange, std::abs(balance.x), std::abs(balance.y), std::abs(balance.z)});
    const auto x1 = momentum(0), z1 = momentum(2);
    ex = std::max(ex, std::abs(x1[0] + x1[1] - x0[0] - x0[1]) / x0[1]);
    ez = std::max(ez, std::abs(z1[0] + z1[1] - z0[0] - z0[1]) / z0[1]);
    const FluidRelaxation& r = dem.fluid();
    const ParticleStore& p = dem.particles();
    for (size_t i = 0; i < r.coupled.size(); ++i) coupled_max = std::max(coupled_max, norm(r.coupled[i]));
    for (size_t i = 0; i < p.n_local; ++i) drag_max = std::max(drag_max, r.rate[i] * norm(r.u_fluid[i] - p.vel[i]));
  }
  exchange /= x0[1];
  const auto x1 = momentum(0);
  std::printf("%s%s: x momentum handed to the water %.1f %%, largest error of the total %.2e (x), %.2e (z), of the "
              "exchange %.2e, %ld contacts; largest lift and fluid-acceleration force %.3g m/s2 (drag %.3g m/s2)\n",
              coupling.c_str(), keys.empty() ? "" : (", " + keys).c_str(), 100 * x1[0] / x0[1], ex, ez, exchange,
              touches, coupled_max, drag_max);
  if (keys.find("lift") != std::string::npos) {
    EXPECT_GT(coupled_max, 1e-3 * drag_max);
  }
  EXPECT_GT(x1[0] / x0[1], 0.3);  // a real exchange
  EXPECT_LT(ex, 1e-12);
  EXPECT_LT(ez, 1e-12);
  EXPECT_EQ(wall_touches, 0);      // the particles' momentum changes by the water's force alone
  EXPECT_LT(exchange, 1e-12);
  if (coupling == "two_way") {
    EXPECT_EQ(touches, 0);
  } else {
    EXPECT_GT(touches, 0);
  }
}
TEST(ParticleFluid, TwoWayCouplingConservesMomentum) { conserves_momentum("two_way"); }
TEST(ParticleFluid, FourWayCouplingConservesMomentum) { conserves_momentum("four_way"); }
TEST(ParticleFluid, MomentumIsConservedThroughAWideKernel) { conserves_momentum("four_way", "kernel_width = 5e-3"); }
TEST(ParticleFluid, LiftAndFluidAccelerationConserveMomentum) {
  conserves_momentum("four_way", "lift = \"saffman_mei\"\nfluid_acceleration = true");
}

}  // namespace
}  // namespace turbid

namespace turbid {
namespace {

// The dense-bed drag (Gidaspow: Ergun below a fluid fraction of 0.8, Wen-Yu above) against its
// formulas by hand, Schiller-Naumann in the dilute limit, and read by the coupling at a particle
// from the volume-fraction field.
TEST(ParticleFluid, GidaspowDragFactor) {
  const GidaspowDrag law;
  // Ergun, eps = 0.5, Re = 2: 150 (1 - eps) / (18 eps) + 1.75 Re / 18
  EXPECT_NEAR(law.factor(2.0, 0.5), 8.527777777777779, 1e-13);
  // Wen-Yu, eps = 0.9, Re = 2: (1 + 0.15 (eps Re)^0.687) eps^-2.65
  EXPECT_NEAR(law.factor(2.0, 0.9), 1.6190544619743596, 1e-13);
  // the dilute limit is the isolated sphere's law
  for (double re : {0.0, 0.1, 5.0, 300.0, 2000.0})
    EXPECT_DOUBLE_EQ(law.factor(re, 1.0), SchillerNaumannDrag{}.factor(re, 1.0));
  // below eps_min the fraction is held at eps_min
  EXPECT_DOUBLE_EQ(law.factor(1.0, 0.1), law.factor(1.0, GidaspowDrag::eps_min));
  // more particles around, more drag
  EXPECT_GT(law.factor(1.0, 0.6), law.factor(1.0, 0.85));
  // Wen-Yu at any fraction: (1 + 0.15 (eps Re)^0.687) eps^-2.65, here eps = 0.5, Re = 2
  EXPECT_NEAR(WenYuDrag{}.factor(2.0, 0.5), 7.218173700650105, 1e-13);
  EXPECT_DOUBLE_EQ(WenYuDrag{}.factor(2.0, 0.9), law.factor(2.0, 0.9));
  // Di Felice: C_D Re eps^(2 - chi) / 24 with C_D and chi of Re_p = eps Re
  EXPECT_NEAR(DiFeliceDrag{}.factor(2.0, 0.9), 1.7099796163985597, 1e-13);
  EXPECT_NEAR(DiFeliceDrag{}.factor(50.0, 0.6), 8.08337973738478, 1e-12);
}

TEST(ParticleFluid, DenseDragReadsTheVolumeFraction) {
  Sphere s = release("stokes");  // a particle at rest in still water
  const Grid& g = s.sim->grid;
  Field eps(g.nx, g.ny, g.nz, g.ng, 0.4);  // a packing of 40 % solids everywhere, ghosts included
  FluidAtParticles f;
  f.grid = &g;
  f.decomp = &s.sim->decomp;
  f.u = &s.sim->st.u;
  f.v = &s.sim->st.v;
  f.w = &s.sim->st.w;
  f.rho = kRho;
  f.mu = kNu * kRho;
  f.drag = GidaspowDrag{};
  f.volume_fraction = &eps;
  const ParticleStore& p = s.dem->particles();
  ParticleStore at_rest = p;
  at_rest.vel[0] = {};
  f.added_mass = 0.0;
  FluidRelaxation r{std::vector<Vec3>(1), std::vector<Vec3>(1), std::vector<double>(1), {}, {}, {}};
  fluid_relaxation(f, at_rest, r);
  // Re = 0, eps = 0.6: f = 150 * 0.4 / (18 * 0.6)
  const double want = 18 * f.mu * 5.555555555555556 / (kRhoP * kD * kD);
  EXPECT_NEAR(r.rate[0] / want, 1.0, 1e-12);
}

}  // namespace
}  // namespace turbid

namespace turbid {
namespace {

// Sub-grid dispersion: with a uniform SGS viscosity nu_t in still water, particles that relax
// within the fluid step take the random sub-grid velocity of the LES closure, whose variance per
// component is 2 k / 3, k = (nu_t / (C_k Delta))^2 (Yoshizawa, C_k = 0.094). Over 1000
// particles the sample variance of the horizontal velocities must be within 15 % of it (the
// standard error of a variance from 1000 normal samples is 4.5 %), their mean within 0.15 sigma,
// and the draws of two steps uncorrelated (|r| < 0.13, 4 standard errors).
TEST(ParticleFluid, SubgridDispersionHasTheClosuresVariance) {
  std::string text = settling_case("stokes", 0.0);
  text.replace(text.find("coupling = \"one_way\""), 20, "coupling = \"one_way\"\nsgs_dispersion = \"white\"");
  text.replace(text.find("max = [0.002001, 0.015001, 0.002001]"), 36, "max = [0.004, 0.019, 0.004]\nmin = [0.0, 0.005, 0.0]");
  text.replace(text.find("min = [0.002, 0.015, 0.002]"), 27, "");
  text.replace(text.find("count = 1\n"), 10, "count = 1000\n");
  text.replace(text.find("stretching = \"tanh_bottom\""), 26, "stretching = \"uniform\"");  // one Delta
  text.replace(text.find("youngs_modulus = 5e6"), 20, "youngs_modulus = 5e5");  // a 3x longer DEM step
  auto sim = testing::make_coupled_sim(text, MPI_COMM_SELF);
  const double nu_t = 1e-5;
  std::fill(sim->st.nu_t.a.begin(), sim->st.nu_t.a.end(), nu_t);
  const Grid& g = sim->grid;
  DemSystem& dem = *sim->particles->dem;
  dem.initialize();
  std::vector<std::map<int64_t, Vec3>> draws;
  for (int step = 1; step <= 2; ++step) {
    sim->st.step = step;  // a new draw
    dem.advance(15e-3);   // 8.6 relaxation times: the particles move with the water they see
    std::map<int64_t, Vec3> v;
    const ParticleStore& p = dem.particles();
    for (size_t i = 0; i < p.n_local; ++i) v[p.id[i]] = p.vel[i];
    draws.push_back(v);
  }
  ASSERT_EQ(draws[0].size(), 1000u);
  const double delta = std::cbrt(g.dx * g.dyf[0] * g.dz);
  const double sigma2 = 2.0 / 3.0 * std::pow(nu_t / (0.094 * delta), 2);
  for (int comp : {0, 2}) {
    double mean = 0, var = 0, cov = 0, var1 = 0;
    for (const auto& [id, v] : draws[0]) mean += v[comp];
    mean /= 1000;
    for (const auto& [id, v] : draws[0]) {
      var += (v[comp] - mean) * (v[comp] - mean);
      cov += v[comp] * draws[1].at(id)[comp];
      var1 += draws[1].at(id)[comp] * draws[1].at(id)[comp];
    }
    var /= 999;
    const double r = cov / std::sqrt(var * 999 * var1);
    std::printf("sub-grid dispersion, component %d: variance %.4g of 2k/3 = %.4g (ratio %.3f), mean %.2f sigma, "
                "step-to-step correlation %.3f\n", comp, var, sigma2, var / sigma2, mean / std::sqrt(sigma2), r);
    EXPECT_NEAR(var / sigma2, 1.0, 0.15);
    EXPECT_LT(std::abs(mean) / std::sqrt(sigma2), 0.15);
    EXPECT_LT(std::abs(r), 0.13);
  }
}

}  // namespace
}  // namespace turbid
