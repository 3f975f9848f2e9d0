// Two-way coupling on 2 ranks against 1 rank: spheres thrown through water across the rank
// border and the periodic faces hand momentum to the water through the reaction spread onto the
// velocity nodes around them, including ghost nodes that reverse_halo_sum hands to the owning
// rank. After 10 fluid steps the water's velocity (gathered) and the particles' positions agree
// with the 1-rank run to round-off amplified by the steps: 1e-10 relative and 1e-12 m (FlowMpi
// holds the flow alone to 1e-11). A reaction left in a ghost node, or added twice, moves the
// water by the size of the source itself (1e-3 of its velocity and more). With the lift and the
// water's acceleration on (their vorticity and Du/Dt formed on each rank's cells, ghosts from the
// neighbour), the same.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/fluid_forces.hpp"
#include "coupling/particles_setup.hpp"
#include "support/flow_case.hpp"
#include "support/mpi_fields.hpp"
#include "support/particle_gather.hpp"

namespace turbid {
namespace {

std::string two_way_case(const std::string& ranks, const std::string& forces) {
  return R"(
[domain]
length = [0.02, 0.02, 0.02]
gravity = 9.81
[grid]
cells = [12, 12, 12]
ranks = )" + ranks + R"(
[time]
end = 1.0
[les]
model = "smagorinsky"
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
y_lo = { type = "wall" }
y_hi = { type = "free_slip" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
[particles]
coupling = "four_way"  # two-way reaction and collisions
)" + forces + R"(
[[particles.materials]]
density = 2500.0
youngs_modulus = 5e6
[[particles.injection]]
min = [0.0, 0.006, 0.0]
max = [0.02, 0.016, 0.02]
velocity = [0.3, 0.0, 0.2]
count = 60
diameter = 1e-3
)";
}

struct CoupledRun {
  std::unique_ptr<Simulation> sim;
  Config cfg;
};

CoupledRun run(const std::string& ranks, MPI_Comm comm, const std::string& forces = "") {
  CoupledRun r;
  r.sim = testing::make_coupled_sim(two_way_case(ranks, forces), comm);
  r.cfg = r.sim->cfg;
  Simulation& s = *r.sim;
  s.particles->dem->initialize();
  for (int n = 0; n < 10; ++n) testing::coupled_step(s, 2e-3);
  return r;
}

void compare(const std::string& ranks, const std::string& forces = "") {
  const CoupledRun par = run(ranks, MPI_COMM_WORLD, forces), ser = run("[1, 1]", MPI_COMM_SELF, forces);
  double fluid = 0;
  for (auto f : {&FlowState::u, &FlowState::v, &FlowState::w})
    fluid = std::max(fluid, testing::max_rel_diff(testing::gather(*ser.sim, ser.sim->st.*f),
                                                  testing::gather(*par.sim, par.sim->st.*f)));
  const auto a = testing::gather_positions(*par.sim->particles->dem, true);
  const auto b = testing::gather_positions(*ser.sim->particles->dem, true);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (const auto& [id, x] : a) worst = std::max(worst, norm(x - b.at(id)));
  // The water moved by the particles: its largest speed against the particles' initial speed.
  double umax = 0;
  for (double q : testing::gather(*ser.sim, ser.sim->st.u)) umax = std::max(umax, std::abs(q));
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("two-way%s, grid.ranks = %s: water %.2e relative, particles %.2e m; water speed up to %.3g m/s\n",
                forces.empty() ? "" : " with lift and Du/Dt", ranks.c_str(), fluid, worst, umax);
  EXPECT_GT(umax, 1e-3);
  EXPECT_LT(fluid, 1e-10);
  EXPECT_LT(worst, 1e-12);
}

// The volume fraction on the grid holds the particles' volume: sum of eps_p times cell volume
// over all ranks equals the sum of the particles' volumes to round-off (1e-12), and agrees with
// the 1-rank field to 1e-12.
TEST(TwoWayMpi, VolumeFractionHoldsTheParticlesVolume) {
  const CoupledRun par = run("[2, 1]", MPI_COMM_WORLD), ser = run("[1, 1]", MPI_COMM_SELF);
  for (const CoupledRun* r : {&par, &ser}) {
    const Simulation& s = *r->sim;
    const Grid& g = s.grid;
    Field eps(s.decomp.nxl, g.ny, s.decomp.nzl, g.ng);
    particle_volume_fraction(g, s.decomp, s.particles->dem->particles(), eps);
    double grid_volume = 0, particle_volume = 0;
    for (int k = 0; k < s.decomp.nzl; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < s.decomp.nxl; ++i) grid_volume += eps(i, j, k) * g.dx * g.dyf[j] * g.dz;
    const ParticleStore& p = s.particles->dem->particles();
    for (size_t i = 0; i < p.n_local; ++i) particle_volume += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
    EXPECT_NEAR(global_sum(s.decomp, grid_volume) / global_sum(s.decomp, particle_volume), 1.0, 1e-12);
    if (r == &par) {
      Field e1(ser.sim->decomp.nxl, g.ny, ser.sim->decomp.nzl, g.ng);
      particle_volume_fraction(g, ser.sim->decomp, ser.sim->particles->dem->particles(), e1);
      EXPECT_LT(testing::max_rel_diff(testing::gather(*ser.sim, e1), testing::gather(s, eps)), 1e-12);
    }
  }
}

TEST(TwoWayMpi, XSplitMatchesOneRank) { compare("[2, 1]"); }
TEST(TwoWayMpi, ZSplitMatchesOneRank) { compare("[1, 2]"); }
TEST(TwoWayMpi, LiftAndFluidAccelerationMatchOneRank) {
  compare("[2, 1]", "lift = \"saffman_mei\"\nfluid_acceleration = true");
}

}  // namespace
}  // namespace turbid
