// DEM dynamics checks: free fall (integrator order), energy conservation of elastic
// collisions, and the solid fraction of a poured, settled packing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "dem_test_util.hpp"
#include "particles/time_step.hpp"

namespace turbid {
namespace {

using namespace demtest;

// Free fall from rest for 0.1 s: velocity Verlet is exact for constant acceleration
// (round-off only: 1e-12 m); the paper's explicit Euler (eq. 12-14, v first then x) has error
// g t dt / 2 in position, so halving dt halves it (first order, checked to 1 %).
TEST(DemDynamics, FreeFallVerletExactEulerFirstOrder) {
  auto fall = [](Integrator integ, double dt) {
    DemSettings s = free_space(1.0);
    s.gravity = {0, -9.81, 0};
    s.integrator = integ;
    s.dt = dt;
    DemSystem dem(MPI_COMM_SELF, s);
    dem.add_particle(1e-3, 0, {0, 0.5, 0}, {0, 0, 0});
    dem.initialize();
    const long n = std::lround(0.1 / dt);
    for (long k = 0; k < n; ++k) dem.step(dt);
    return dem.particles().pos[0].y - (0.5 - 0.5 * 9.81 * 0.1 * 0.1);
  };
  EXPECT_NEAR(fall(Integrator::velocity_verlet, 1e-3), 0.0, 1e-12);
  const double e1 = fall(Integrator::euler, 1e-3), e2 = fall(Integrator::euler, 5e-4);
  EXPECT_NEAR(e1, -0.5 * 9.81 * 0.1 * 1e-3, 1e-9);  // v first: x_n = x0 - g dt^2 n(n+1)/2
  EXPECT_NEAR(e1 / e2, 2.0, 0.02);
}

// The coupling interface: advance(dt_outer) sub-cycles ceil(dt_outer / dt) equal steps, and an
// external force callback (the fluid's drag later) acts every sub-step. A force of -m g on every
// particle cancels gravity exactly (state unchanged to round-off, 1e-15); a force of +m g doubles
// it (Verlet is exact for constant acceleration, 1e-12 m).
TEST(DemDynamics, SubCyclingAndExternalForce) {
  auto make = [] {
    DemSettings s = free_space(1.0);
    s.gravity = {0, -9.81, 0};
    s.dt = 1e-4;
    auto dem = std::make_unique<DemSystem>(MPI_COMM_SELF, s);
    dem->add_particle(1e-3, 0, {0, 0.5, 0}, {0, 0, 0});
    dem->add_particle(2e-3, 0, {0.1, 0.5, 0}, {0, 0, 0});
    return dem;
  };
  long calls = 0;
  auto cancel = [&](ParticleStore& p) {
    ++calls;
    for (size_t i = 0; i < p.n_local; ++i) p.force[i] += p.mass(i) * Vec3{0, 9.81, 0};
  };
  auto dem = make();
  dem->initialize(cancel);
  calls = 0;
  dem->advance(2.5e-4, cancel);
  EXPECT_EQ(dem->steps(), 3);
  EXPECT_NEAR(dem->time(), 2.5e-4, 1e-18);
  EXPECT_EQ(calls, 3);
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(dem->particles().pos[i].y, 0.5, 1e-15);
  auto twice = [&](ParticleStore& p) {
    for (size_t i = 0; i < p.n_local; ++i) p.force[i] -= p.mass(i) * Vec3{0, 9.81, 0};
  };
  auto dem2 = make();
  dem2->initialize(twice);
  dem2->advance(0.1, twice);
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(dem2->particles().pos[i].y, 0.5 - 9.81 * 0.1 * 0.1, 1e-12);
}

// The skin only sets how often the lists are rebuilt (and particles re-sorted), not the physics:
// with the tangential history carried exactly through every rebuild, a frictional settling run
// with skin 0.05 mm (a rebuild every few steps) and with 0.5 mm must agree to round-off (the
// force summation order differs: measured 5e-16 m after 1000 steps, growing ~10x per 100 steps
// after that, smoothly: chaos, not error). Losing the history at a rebuild moves particles by
// >= 1e-7 m at once.
TEST(DemDynamics, HistorySurvivesRebuilds) {
  auto run = [](double skin) {
    DemSettings s;
    s.box_hi = {0.03, 0.03, 0.03};
    s.materials.front().density = 2500;
    s.wall_material = s.materials.front();
    s.dt = 2e-5;
    s.skin = skin;
    auto dem = std::make_unique<DemSystem>(MPI_COMM_SELF, s);
    InjectorSpec j;
    j.hi = {0.03, 0.012, 0.03};  // a loose layer near the floor: contacts form within 0.02 s
    j.velocity = {0.2, 0, 0};
    j.count = 400;
    j.size = UniformSize{1.6e-3, 2.4e-3};
    j.density = 2500;
    j.seed = 77;
    dem->add_injector(j);
    dem->initialize();
    dem->advance_steps(1000, 2e-5);
    return dem;
  };
  auto a = run(5e-5), b = run(5e-4);
  EXPECT_GT(a->totals().rebuilds, 5 * b->totals().rebuilds);
  EXPECT_GT(a->totals().contacts, 20);
  const ParticleStore &p = a->particles(), &q = b->particles();
  ASSERT_EQ(p.n_local, q.n_local);
  double worst = 0;
  for (size_t i = 0; i < p.n_local; ++i) worst = std::max(worst, norm(p.pos[i] - q.pos[index_of(q, p.id[i])]));
  EXPECT_LT(worst, 1e-12);
}

// Linear spring-dashpot alternative: two spheres meeting head-on rebound with exactly e
// (zeta = -ln e / sqrt(ln^2 e + pi^2) is exact for the linear law) after the damped half period
// t_c = pi / sqrt(k/m* (1 - zeta^2)); dt = t_c/2000. Restitution: achieved +1.7e-4 (e = 0.3),
// +2.6e-4 (0.7); 1e-3 is 4x. Contact time: achieved -5.0e-4 for both, one step (the crossings
// are dated to the step); 1e-3 is 2x, i.e. two steps.
TEST(DemDynamics, LinearSpringDashpotRestitution) {
  for (double e : {0.3, 0.7}) {
    DemSettings s = free_space(0.1);
    s.model.normal = LinearNormal{2e3};
    s.model.tangential = NoTangential{};
    s.particle_props = {e, 0.0};
    const double r = 1e-3, m = sphere_mass(r, s.materials[0].density), ms = 0.5 * m;
    const double z = linear_zeta(e), tc = std::numbers::pi / std::sqrt(2e3 / ms * (1 - z * z));
    s.dt = tc / 2000;
    DemSystem dem(MPI_COMM_SELF, s);
    dem.add_particle(r, 0, {-r - 1e-7, 0, 0}, {0.1, 0, 0});
    dem.add_particle(r, 0, {r + 1e-7, 0, 0}, {-0.1, 0, 0});
    dem.initialize();
    double t_in = -1, t_out = -1;
    for (int n = 0; n < 6000 && t_out < 0; ++n) {
      dem.step(s.dt);
      const ParticleStore& p = dem.particles();
      const bool touching = norm(p.pos[index_of(p, 1)] - p.pos[index_of(p, 0)]) < 2 * r;
      if (touching && t_in < 0) t_in = dem.time();
      if (!touching && t_in >= 0) t_out = dem.time();
    }
    const ParticleStore& p = dem.particles();
    EXPECT_NEAR(-p.vel[index_of(p, 0)].x / 0.1, e, 1e-3 * e);
    EXPECT_NEAR((t_out - t_in) / tc, 1.0, 1e-3);
  }
}

// Rolling resistance: a sphere rolling on the floor (no slip) under a resistance torque
// mu_r R |F_n| decelerates at (5/7) mu_r g, so from v0 it stops after 7 v0^2 / (10 mu_r g) and
// then stays at rest (the cap keeps the torque from reversing its spin). mu_r = 0.1, v0 = 5 cm/s:
// 1.784 mm (achieved +1.2e-4; tolerance 1e-3). Without rolling resistance it rolls on at v0.
TEST(DemDynamics, RollingResistanceStopsARollingSphere) {
  for (double mu_r : {0.1, 0.0}) {
    DemSettings s;
    s.box_hi = {0.1, 0.01, 0.01};
    s.materials.front().density = 2500;
    s.wall_material = s.materials.front();
    s.wall_props.rolling = mu_r;
    s.dt = 1e-5;
    DemSystem dem(MPI_COMM_SELF, s);
    const double r = 1e-3, v0 = 0.05;
    dem.add_particle(r, 0, {0.01, r, 0.005}, {0, 0, 0});
    dem.initialize();
    dem.advance_steps(20000, s.dt);  // settle on the floor: 0.2 s
    ParticleStore& p = dem.particles();
    const double x0 = p.pos[0].x;
    p.vel[0] = {v0, 0, 0};
    p.omega[0] = {0, 0, -v0 / r};
    dem.advance_steps(30000, s.dt);  // 0.3 s: it stops within 0.073 s
    const double expected = 7 * v0 * v0 / (10 * 0.1 * 9.81);
    if (mu_r > 0) {
      EXPECT_NEAR((p.pos[0].x - x0) / expected, 1.0, 1e-3);
      EXPECT_LT(norm(p.vel[0]), 1e-6);
      EXPECT_LT(norm(p.omega[0]) * r, 1e-6);
    } else {
      EXPECT_NEAR(p.vel[0].x, v0, 1e-6);
    }
  }
}

// The water's forces held over an outer step (fluid_every_step = false): the hook runs once per
// advance() of 10 sub-steps (and again after a list build), not at every sub-step, and a sphere
// relaxing towards a still fluid under gravity reaches the same terminal velocity, g / rate, to
// round-off (the kick integrates the held relaxation exactly).
TEST(DemDynamics, FluidForcesHeldOverAnOuterStep) {
  for (bool every : {true, false}) {
    DemSettings s = free_space(0.1);
    s.gravity = {0, -9.81, 0};
    s.dt = 1e-4;
    s.fluid_every_step = every;
    DemSystem dem(MPI_COMM_SELF, s);
    dem.add_particle(1e-4, 0, {0, 0.05, 0}, {0, 0, 0});
    long calls = 0;
    const double rate = 200.0;  // 1/s
    dem.set_fluid([&](const ParticleStore& p, FluidRelaxation& r) {
      ++calls;
      for (size_t i = 0; i < p.n_local; ++i) r.rate[i] = rate;
    });
    dem.initialize();
    calls = 0;
    for (int n = 0; n < 200; ++n) dem.advance(1e-3);  // 10 sub-steps each
    const long rebuilds = dem.totals().rebuilds;
    if (every) EXPECT_EQ(calls, 2000);
    else EXPECT_LE(calls, 200 + rebuilds);
    EXPECT_NEAR(dem.particles().vel[0].y, -9.81 / rate, 1e-12);
  }
}

// A wall patch is a bounded plate: a sphere dropped from 1 cm on it rebounds to e^2 of the
// height (e = 0.5; 2 % on e: gravity acts during the 1e-4 s contact), a sphere dropped beside
// it falls past (reaches y < 0).
TEST(DemDynamics, WallPatchIsBounded) {
  auto drop = [](double x) {
    DemSettings s = free_space(0.2);
    s.gravity = {0, -9.81, 0};
    s.model.tangential = NoTangential{};
    s.wall_props = {0.5, 0.0};
    s.dt = 2e-6;
    s.patches = {wall_patch({0, 0, 0}, {0, 1, 0}, 0.01, 0.01, "plate")};
    DemSystem dem(MPI_COMM_SELF, s);
    dem.add_particle(1e-3, 0, {x, 0.011, 0}, {0, 0, 0});
    dem.initialize();
    double ymax_after = 0, ymin = 1;
    bool bounced = false;
    for (int n = 0; n < 40000; ++n) {
      dem.step(s.dt);
      const double y = dem.particles().pos[0].y;
      bounced = bounced || dem.particles().vel[0].y > 0;
      if (bounced) ymax_after = std::max(ymax_after, y);
      ymin = std::min(ymin, y);
    }
    return std::pair{ymax_after, ymin};
  };
  const auto [h_on, y_on] = drop(0.0);
  EXPECT_NEAR(std::sqrt((h_on - 1e-3) / 0.01), 0.5, 0.01);
  EXPECT_GT(y_on, 0.0);
  const auto [h_off, y_off] = drop(0.015);
  EXPECT_LT(y_off, 0.0);
  EXPECT_EQ(h_off, 0.0);
}

// Elastic, frictionless Hertz spheres (unequal radii) in a box with elastic walls, no
// gravity: total kinetic energy after ~100 collisions must equal the initial value. The
// Verlet energy error of one resolved contact (dt = t_c/100) is O((dt/t_c)^2) ~ 1e-4 during
// contact and returns to ~1e-6 after it: achieved -2.6e-7 after 20000 steps (9728 with a
// contact open); 1e-6 is 4x.
TEST(DemDynamics, ElasticCollisionsConserveEnergy) {
  DemSettings s;
  s.box_lo = {0, 0, 0};
  s.box_hi = {0.02, 0.02, 0.02};
  s.gravity = {0, 0, 0};
  s.model.damping = NoDamping{};
  s.model.tangential = NoTangential{};
  s.materials = {material(5e6, 0.3, 2500)};
  s.wall_material = s.materials[0];
  const double v = 0.5;
  const double tc = hertz_contact_time(0.5 * sphere_mass(1e-3, 2500), 0.5e-3, effective_modulus(s.materials[0], s.materials[0]), 2 * v);
  s.dt = tc / 100;
  s.skin = 2e-4;
  DemSystem dem(MPI_COMM_SELF, s);
  Rng rng(7);
  int placed = 0;
  for (int i = 0; i < 5 && placed < 64; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5 && placed < 64; ++k, ++placed) {
        const Vec3 x{0.002 + 0.004 * i, 0.002 + 0.004 * j, 0.002 + 0.004 * k};
        const Vec3 u{rng.uniform(-v, v), rng.uniform(-v, v), rng.uniform(-v, v)};
        dem.add_particle(placed % 2 ? 1e-3 : 0.8e-3, 0, x, u);
      }
  dem.initialize();
  const double e0 = dem.totals().kinetic_energy;
  long contacts_seen = 0;
  for (int n = 0; n < 20000; ++n) {
    dem.step(s.dt);
    contacts_seen += dem.totals().contacts > 0;
  }
  // Wait until no contact is open, so that no energy is stored elastically.
  for (int n = 0; n < 20000 && dem.totals().contacts + dem.totals().wall_contacts > 0; ++n) dem.step(s.dt);
  ASSERT_EQ(dem.totals().contacts + dem.totals().wall_contacts, 0);
  EXPECT_GT(contacts_seen, 500);  // collisions did happen (steps with an open contact)
  EXPECT_NEAR(dem.totals().kinetic_energy / e0, 1.0, 1e-6);
}

// Spheres poured under gravity with friction settle into a random packing. The solid fraction
// of the bed interior (away from walls by 3 d, from the floor by 3 d, below the surface by
// 3 d) must lie between random loose packing (0.555, Onoda & Liniger 1990, PRL 64:2727) and
// random close packing (0.64, Scott & Kilgour 1969) for mu = 0.5: about 0.58-0.60 in poured
// DEM packs (Silbert et al. 2002). Soft contacts add their small overlap (<1 %). Besides that
// band, a regression pin: this set-up (seed 99) gives 0.6021. The run is deterministic, but the
// packing is chaotic, so a different summation order (compiler, -march) gives another packing
// from the same ensemble: injector seeds 91-103 gave 0.5947-0.6089 (standard deviation 0.0037),
// so the pin is 0.602 +- 0.012 (about 3 standard deviations). Losing friction fails it (mu = 0
// gave 0.648, outside the band as well).
TEST(DemDynamics, SettledPackingSolidFraction) {
  DemSettings s;
  const double d = 2e-3, r = 1e-3;
  s.box_lo = {0, 0, 0};
  s.box_hi = {0.03, 0.08, 0.03};
  s.materials = {material(5e6, 0.45, 2500)};
  s.wall_material = s.materials[0];
  s.particle_props = s.wall_props = {0.3, 0.5};
  s.dt = 2e-5;
  s.skin = 4e-4;
  DemSystem dem(MPI_COMM_SELF, s);
  InjectorSpec j;
  j.lo = {0, 0, 0};
  j.hi = s.box_hi;
  j.count = 2400;
  j.size = UniformSize{0.95 * d, 1.05 * d};  // slight polydispersity prevents crystallisation
  j.density = 2500;
  j.seed = 99;
  dem.add_injector(j);
  dem.initialize();
  double ke = 1;
  for (int n = 0; n < 25000 && (n < 5000 || ke > 1e-7); ++n) {
    dem.step(s.dt);
    if (n % 500 == 0) ke = dem.totals().kinetic_energy;
  }
  const ParticleStore& p = dem.particles();
  double top = 0;
  for (size_t i = 0; i < p.n_local; ++i) top = std::max(top, p.pos[i].y);
  const double x0 = 3 * d, x1 = 0.03 - 3 * d, y0 = 3 * d, y1 = top - 3 * d;
  ASSERT_GT(y1 - y0, 3 * d);
  // Volume of spheres inside the window, by sampling points (exact spheres straddle the window).
  Rng rng(3);
  long inside = 0;
  const long samples = 200000;
  CellGrid g = make_cell_grid({0, 0, 0}, {0.03, top + r, 0.03}, 2.2 * r);
  CellBins bins;
  bins.build(g, p, p.n_local);
  for (long k = 0; k < samples; ++k) {
    const Vec3 q{rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(x0, x1)};
    const int ci = g.clamp_index(q.x, 0, g.nx), cj = g.clamp_index(q.y, 0, g.ny), ck = g.clamp_index(q.z, 0, g.nz);
    bool hit = false;
    for (int kk = std::max(0, ck - 1); kk <= std::min(g.nz - 1, ck + 1) && !hit; ++kk)
      for (int jj = std::max(0, cj - 1); jj <= std::min(g.ny - 1, cj + 1) && !hit; ++jj)
        for (int ii = std::max(0, ci - 1); ii <= std::min(g.nx - 1, ci + 1) && !hit; ++ii) {
          const size_t c = (static_cast<size_t>(kk) * g.ny + jj) * g.nx + ii;
          for (uint32_t q2 = bins.start[c]; q2 < bins.start[c + 1] && !hit; ++q2) {
            const uint32_t b = bins.index[q2];
            hit = norm2(p.pos[b] - q) < p.radius[b] * p.radius[b];
          }
        }
    inside += hit;
  }
  const double phi = static_cast<double>(inside) / samples;  // sampling error ~0.003
  std::printf("settled solid fraction %.4f (bed top %.4f m, %zu particles)\n", phi, top, p.n_local);
  EXPECT_GT(phi, 0.555);
  EXPECT_LT(phi, 0.645);
  EXPECT_NEAR(phi, 0.602, 0.012);
  EXPECT_LT(dem.totals().max_overlap_ratio, 0.05);
}

}  // namespace
}  // namespace turbid
