// The plug model in a coupled run (particles.bed_drag = "plug", coupling/plug_model.hpp): a
// sphere resting on the floor of a channel under a uniform current takes the plug force of the
// seed paper's eq. 32 along the flow, and no drag; a sphere in the water above takes the drag
// law as in suspension. With "free" both take the drag.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <numbers>

#include "coupling/plug_model.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

std::string channel(const std::string& bed_drag) {
  return R"(
[domain]
length = [0.04, 0.02, 0.02]
gravity = 9.81
[grid]
cells = [8, 8, 4]
)" + testing::kLaminarWater + R"(
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
y_lo = { type = "wall" }
y_hi = { type = "free_slip" }
z_lo = { type = "wall" }
z_hi = { type = "wall" }
[particles]
coupling = "two_way"
bed_drag = ")" + bed_drag + R"("
)" + testing::hand_placed_quartz("2e-3", "5e6");
}

TEST(PlugBed, BedParticlesTakeThePlugForce) {
  for (const std::string mode : {"plug", "free"}) {
    auto sim = testing::make_coupled_sim(channel(mode), MPI_COMM_SELF);
    const double u0 = 0.03;
    testing::set_velocity_all_nodes(
        *sim, [&](double, double, double) { return u0; }, [](double, double, double) { return 0.0; },
        [](double, double, double) { return 0.0; });
    DemSystem& dem = *sim->particles->dem;
    const double r = 1e-3;
    dem.add_particle(r, 0, {0.01, r * (1 - 1e-4), 0.01}, {0, 0, 0});  // resting on the floor
    dem.add_particle(r, 0, {0.03, 0.012, 0.01}, {0, 0, 0});            // in the water
    dem.initialize();
    const ParticleStore& p = dem.particles();
    const FluidRelaxation& f = dem.fluid();
    const size_t bed = p.pos[0].y < p.pos[1].y ? 0 : 1, free = 1 - bed;
    EXPECT_GT(f.rate[free], 0.0);
    if (mode == "free") {
      EXPECT_GT(f.rate[bed], 0.0);
      EXPECT_TRUE(f.coupled.empty() || norm(f.coupled[bed]) == 0.0);
      continue;
    }
    // D_h = 4 A / P = 4 (0.02 x 0.02) / (0.02 + 2 x 0.02) (floor and side walls; the lid slips).
    const PlugModel m{4 * 0.02 * 0.02 / 0.06, 0.4};
    const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const Vec3 expected = plug_force(m, f.u_fluid[bed], volume, 998.2, 1e-6);
    ASSERT_EQ(f.coupled.size(), p.n_local);
    EXPECT_EQ(f.rate[bed], 0.0);
    EXPECT_NEAR(norm(p.mass(bed) * f.coupled[bed] - expected), 0.0, 1e-12 * norm(expected));
    EXPECT_GT(expected.x, 0.0);
    EXPECT_NEAR(expected.y, 0.0, 1e-12 * expected.x);
    EXPECT_EQ(norm(f.coupled[free]), 0.0);
  }
}

}  // namespace
}  // namespace turbid
