// Particles inside a flow case on 2 ranks against the same case on 1 rank, with the particle
// partition derived from the fluid's Decomp (x split and z split) and both horizontal axes
// periodic: particles drift across the rank borders and across the periodic faces (as images
// on the neighbour, or on the rank itself along an unsplit axis), settle and touch with friction
// and tangential history. The physics is the same on both layouts; only the order in which a
// particle's contact forces are summed differs, and dense collisions amplify that round-off
// (DemTwoRank.cpp: ~1e-15 m after 800 steps), so the run is 1200 DEM steps and positions must
// agree to 1e-12 m, counts exactly. A ghost or image lost, or placed one period off, moves a
// particle by >= 1e-8 m within a few steps of the contact it misses.
#include <gtest/gtest.h>

#include "support/flow_case.hpp"
#include <mpi.h>

#include <cmath>
#include <map>

#include "coupling/particles_setup.hpp"
#include "solver/simulation.hpp"
#include "support/particle_gather.hpp"

namespace turbid {
namespace {

std::string case_text(const std::string& ranks, const std::string& side = "periodic") {
  return R"(
[domain]
length = [0.04, 0.03, 0.02]
[grid]
cells = [16, 12, 8]
ranks = )" + ranks + R"(
[time]
end = 1.0
[les]
model = "none"
[boundary]
x_lo = { type = ")" + side + R"(" }
x_hi = { type = ")" + side + R"(" }
z_lo = { type = ")" + side + R"(" }
z_hi = { type = ")" + side + R"(" }
[particles]
dt = 9e-6
skin = 2e-4
[[particles.materials]]
density = 2500.0
youngs_modulus = 5e6
[particles.wall_material]
youngs_modulus = 5e6
[particles.contact]
restitution = 0.5
friction = 0.5
[[particles.injection]]
max = [0.04, 0.01, 0.02]  # a layer near the floor
velocity = [0.3, 0.0, 0.1]
count = 120
distribution = "uniform"
d_min = 1.6e-3
d_max = 2.4e-3
seed = 4242
[[particles.injection]]  # the same layer driven the other way: head-on collisions
max = [0.04, 0.01, 0.02]
velocity = [-0.3, 0.0, -0.1]
count = 120
distribution = "uniform"
d_min = 1.6e-3
d_max = 2.4e-3
seed = 4343
)";
}

struct Run {
  std::unique_ptr<Simulation> sim;
  DemSystem* dem = nullptr;
};

Run make_run(const std::string& ranks, MPI_Comm comm, const std::string& side) {
  Run r;
  r.sim = testing::make_coupled_sim(case_text(ranks, side), comm);  // coupling "none": no fluid forces
  r.dem = r.sim->particles->dem.get();
  return r;
}


void compare_layouts(const std::string& ranks, int px, int pz, const std::string& side = "periodic") {
  int size = 0, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  ASSERT_EQ(size, 2);
  Run par = make_run(ranks, MPI_COMM_WORLD, side), ser = make_run("[1, 1]", MPI_COMM_SELF, side);
  ASSERT_EQ(par.dem->partition().px, px);
  ASSERT_EQ(par.dem->partition().pz, pz);
  // The particle blocks are the fluid's column blocks.
  const Decomp& d = par.sim->decomp;
  EXPECT_DOUBLE_EQ(par.dem->partition().x_lo, d.i0 * par.sim->grid.dx);
  EXPECT_DOUBLE_EQ(par.dem->partition().z_hi, (d.k0 + d.nzl) * par.sim->grid.dz);
  par.dem->initialize();
  ser.dem->initialize();
  const auto start = ser.dem->particles().pos;
  const auto start_id = ser.dem->particles().id;
  long touches_par = 0, touches_ser = 0;  // contacts open after each outer step, summed
  for (int n = 0; n < 24; ++n) {  // 24 outer steps of 50 DEM steps
    par.dem->advance(4.5e-4);
    ser.dem->advance(4.5e-4);
    touches_par += par.dem->totals().contacts;
    touches_ser += ser.dem->totals().contacts;
  }
  EXPECT_EQ(touches_par, touches_ser);
  EXPECT_GT(touches_ser, 100);  // collisions all along, across the borders and periodic faces
  EXPECT_EQ(par.dem->steps(), 1200);
  const DemTotals tp = par.dem->totals(), ts = ser.dem->totals();
  EXPECT_EQ(tp.particles, 240);
  EXPECT_EQ(tp.particles, ts.particles);
  EXPECT_EQ(tp.contacts, ts.contacts);
  EXPECT_EQ(tp.wall_contacts, ts.wall_contacts);
  const auto a = testing::gather_positions(*par.dem, true), b = testing::gather_positions(*ser.dem, true);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (const auto& [id, x] : a) {
    ASSERT_TRUE(b.count(id));
    worst = std::max(worst, norm(x - b.at(id)));
  }
  // Particles that crossed a periodic face in the serial run (unwrapped position outside the box).
  long crossed = 0;
  const ParticleStore& sp = ser.dem->particles();
  std::map<int64_t, Vec3> at_start;
  for (size_t i = 0; i < start_id.size(); ++i) at_start[start_id[i]] = start[i];
  for (size_t i = 0; i < sp.n_local; ++i) {  // a crossing shows as a jump of about a period
    const Vec3 x0 = at_start.at(sp.id[i]), x = sp.pos[i];
    if (std::abs(x0.x - x.x) > 0.02 || std::abs(x0.z - x.z) > 0.01) ++crossed;
  }
  EXPECT_LT(worst, 1e-12);
  if (rank == 0)
    std::printf("grid.ranks = %s, %s sides: largest position difference to 1 rank %.3g m; %ld particle(s) crossed a "
                "periodic face; %ld contacts summed over the outer steps\n", ranks.c_str(), side.c_str(), worst, crossed,
                touches_ser);
  if (side == "periodic") {
    EXPECT_GT(crossed, 20);
  }
}

TEST(ParticlesInFlow, XSplitMatchesOneRank) { compare_layouts("[2, 1]", 2, 1); }
TEST(ParticlesInFlow, ZSplitMatchesOneRank) { compare_layouts("[1, 2]", 1, 2); }
TEST(ParticlesInFlow, XSplitWallsMatchesOneRank) { compare_layouts("[2, 1]", 2, 1, "wall"); }

}  // namespace
}  // namespace turbid
