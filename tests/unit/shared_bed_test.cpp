// One bed for the Eulerian classes and the particles (coupling/shared_bed.hpp, issue 25): the
// particles at rest enter the eroding class's bed: its fraction of the bed and the mixture's
// straining and hiding. A case with a 20 um eroding class and 200 um quartz particles placed by
// hand (3.3 phi apart, so that the straining factor 1 - 0.288 sigma_phi stays positive): three resting on the floor of one bed column, one resting in another column, one
// suspended, one on the floor but moving. After one coupled step the particle bed holds the
// resting ones' volume per bed area in their columns (to round-off), and the class's erosion
// flux there is the flux of a bed of the class alone times F = D / (D + P) and the ratio of
// E_s at Z lambda (d/d50)^0.2 to E_s at Z, with sigma_phi and d50 of the two-size bed by hand.
// With particles.join_bed = false the flux is the class-alone one everywhere. The two runs'
// water differs by the buoyancy of the different erosion within the step (1e-9 relative), and
// the flux is of the step's last stage, whose deposit has eroded by < 1e-4 from the start's.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "diagnostics/particle_diagnostics.hpp"
#include "sediment/entrainment.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

std::string case_text(bool join) {
  return R"(
[domain]
length = [0.04, 0.03, 0.02]
[grid]
cells = [4, 6, 2]
)" + testing::kLaminarWater + R"(
[[scalars]]
name = "fine"
diameter = 20e-6
erosion = true
[boundary]
y_lo = { type = "wall" }
y_hi = { type = "free_slip" }
)" + testing::kPeriodicXZ + R"(
[initial]
velocity = [0.3, 0.0, 0.0]
[particles]
coupling = "one_way"
join_bed = )" + (join ? "true" : "false") + "\n" + testing::hand_placed_quartz("2e-4", "5e6");
}

struct Result {
  std::vector<double> erosion, bed_total, ustar, deposit;
  size_t bins = 0;
};

Result run(bool join) {
  auto sim = testing::make_coupled_sim(case_text(join), MPI_COMM_SELF);
  DemSystem& dem = *sim->particles->dem;
  const double r = 1e-4, y = 0.999 * r;  // resting: touching the floor
  for (double x : {0.002, 0.005, 0.008}) dem.add_particle(r, 0, {x, y, 0.004}, {0, 0, 0});  // column (0, 0)
  dem.add_particle(r, 0, {0.025, y, 0.015}, {0, 0, 0});                                    // column (2, 1)
  dem.add_particle(r, 0, {0.015, 0.02, 0.005}, {0, 0, 0});                                 // suspended
  dem.add_particle(r, 0, {0.035, y, 0.005}, {0.05, 0, 0});                                 // moving on the floor
  dem.initialize();
  for (std::vector<double>& d : sim->st.deposit) std::fill(d.begin(), d.end(), 1e-8);  // m3/m2 of fines: less than the particles'
  testing::coupled_step(*sim, 1e-7);  // short: the deposit changes by < 1e-4 within it
  Result out;
  out.erosion = sim->sediment.erosion[0];
  out.ustar = sim->sediment.ustar;
  out.deposit = sim->st.deposit[0];
  out.bins = sim->particles->bed.diameter.size();
  out.bed_total = sim->particles->bed.total;
  return out;
}

TEST(SharedBed, RestingParticlesJoinTheClassBed) {
  const Result joined = run(true), alone = run(false);
  EXPECT_EQ(alone.bins, 0u);
  ASSERT_GT(joined.bins, 0u);
  const double vp = std::numbers::pi / 6 * 8e-12, area = 0.01 * 0.01;
  const size_t c00 = 0, c21 = 2 + 4 * 1;
  ASSERT_EQ(joined.bed_total.size(), 8u);
  EXPECT_NEAR(joined.bed_total[c00] / (3 * vp / area), 1.0, 1e-14);
  EXPECT_NEAR(joined.bed_total[c21] / (vp / area), 1.0, 1e-14);
  double others = 0;
  for (size_t q = 0; q < 8; ++q)
    if (q != c00 && q != c21) others += joined.bed_total[q];
  EXPECT_EQ(others, 0.0);  // the suspended and the moving particle are not bed
  // By hand: the bed of a column with fines D and particles P (a bin of quarter phi around 1 mm)
  const GarciaParker law;
  const double d = 20e-6, rs = 2650 / 998.2 - 1, ws = 9.81 * d * d * rs / (18 * 1e-6);
  EntrainmentConditions ec{1.0, ws, d, rs, 1e-6, 9.81};
  const double z1 = law.similarity_variable(ec);
  ASSERT_GT(alone.erosion[c00], 0.0);
  for (size_t q : {c00, c21}) {
    const double D = 1e-8, P = joined.bed_total[q], f = D / (D + P);
    // the particles' bin: quarter phi around the injector's 200 um (phi 2.32), [2.25, 2.5], at
    // its geometric mean
    const double phi1 = -std::log2(d / 1e-3), phib = 2.375;
    const double sigma = std::abs(phi1 - phib) * std::sqrt(f * (1 - f));
    ASSERT_LT(f, 0.5);
    const double t = (0.5 - f) / (1 - f);  // d50 between the fines (cumulative f) and the particles (1)
    const double d50 = 1e-3 * std::exp2(-(phi1 + t * (phib - phi1)));
    const double mix = std::max(0.0, 1 - 0.288 * sigma) * std::pow(d / d50, 0.2);
    const double u = alone.ustar[q];
    EXPECT_NEAR(joined.ustar[q] / u, 1.0, 1e-9);
    const double want = alone.erosion[q] * f * law.rate_from_z(z1 * mix * u) / law.rate_from_z(z1 * u);
    EXPECT_NEAR(joined.erosion[q] / want, 1.0, 1e-4) << "column " << q;
    EXPECT_LT(joined.erosion[q], 0.5 * alone.erosion[q]);
  }
  for (size_t q = 0; q < 8; ++q) {
    if (q == c00 || q == c21) continue;
    EXPECT_NEAR(joined.erosion[q] / alone.erosion[q], 1.0, 1e-9) << "column " << q;
  }
}


// Re-suspension by drag: a 200 um grain at rest on the floor under water flowing at 0.3 m/s is
// on the bed before the water acts and has left it (moving faster than the bed speed, 1 mm/s)
// after 20 fluid steps of 1 ms: drag moves bed particles (the DEM's own re-suspension), and the
// shared bed then no longer holds it.
TEST(SharedBed, DragMovesARestingParticleOffTheBed) {
  auto sim = testing::make_coupled_sim(case_text(true), MPI_COMM_SELF);
  DemSystem& dem = *sim->particles->dem;
  dem.add_particle(1e-4, 0, {0.02, 0.999e-4, 0.01}, {0, 0, 0});
  dem.initialize();
  sim->particles->dem->advance(1e-6);  // contacts found, the water not yet felt
  ASSERT_EQ(particles_on_bed(dem, sim->cfg.particle_bed_speed).at(0), 1);
  for (int n = 0; n < 20; ++n) testing::coupled_step(*sim, 1e-3);
  ASSERT_EQ(dem.particles().n_local, 1u);
  EXPECT_GT(dem.particles().vel[0].x, 10 * sim->cfg.particle_bed_speed);
  EXPECT_EQ(particles_on_bed(dem, sim->cfg.particle_bed_speed).at(0), 0);
  EXPECT_EQ(sim->particles->bed.total[2 + 4 * 1], 0.0);
}

}  // namespace
}  // namespace turbid
