// A 2-rank DEM run against the same run on 1 rank: particles injected across the rank border
// with a sideways velocity, settling under gravity with friction and tangential history, so that
// migration, ghosts and history carried across ranks are all exercised. Every rank also runs the
// serial reference (MPI_COMM_SELF). The physics is the same on both layouts; only the order in
// which the contact forces of a particle are summed differs (round-off, 1e-18 m after 200
// steps), which the dense collisions at the far wall amplify ~10x per 100 steps (measured:
// 1e-15 m at step 800, 1e-9 m at 1200, 1e-4 m at 2000: chaos, not error). So the run is 800
// steps, positions must agree to 1e-12 m and the counts exactly; a lost ghost contact or
// history changes positions by >= 1e-8 m within a few steps of the contact.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "particles/dem_system.hpp"
#include "support/particle_gather.hpp"

namespace turbid {
namespace {

DemSettings settings() {
  DemSettings s;
  s.box_lo = {0, 0, 0};
  s.box_hi = {0.04, 0.03, 0.02};
  s.materials.front().density = 2500;
  s.materials.front().youngs_modulus = 5e6;
  s.wall_material = s.materials.front();
  s.particle_props = s.wall_props = {0.5, 0.5};
  s.dt = 2e-5;
  s.skin = 2e-4;
  return s;
}

InjectorSpec injector() {
  InjectorSpec j;
  j.lo = {0, 0, 0};
  j.hi = {0.04, 0.03, 0.02};
  j.velocity = {0.3, 0, 0.1};  // drift towards +x: particles cross the border at x = 0.02
  j.count = 1000;
  j.size = UniformSize{1.6e-3, 2.4e-3};
  j.density = 2500;
  j.seed = 4242;
  return j;
}


TEST(DemTwoRank, MatchesOneRank) {
  int size = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ASSERT_EQ(size, 2);
  DemSystem par(MPI_COMM_WORLD, settings()), ser(MPI_COMM_SELF, settings());
  ASSERT_EQ(par.partition().px, 2);
  par.add_injector(injector());
  ser.add_injector(injector());
  par.initialize();
  ser.initialize();
  long crossed = 0;
  const auto start = testing::gather_positions(par);
  for (int n = 0; n < 800; ++n) {
    par.step(2e-5);
    ser.step(2e-5);
  }
  const DemTotals tp = par.totals(), ts = ser.totals();
  EXPECT_EQ(tp.particles, ts.particles);
  EXPECT_EQ(tp.contacts, ts.contacts);
  EXPECT_EQ(tp.wall_contacts, ts.wall_contacts);
  EXPECT_GT(tp.contacts, 50);  // a real test of contacts and history across the border
  EXPECT_NEAR(tp.kinetic_energy / ts.kinetic_energy, 1.0, 1e-9);
  const auto a = testing::gather_positions(par), b = testing::gather_positions(ser);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (const auto& [id, x] : a) {
    ASSERT_TRUE(b.count(id));
    worst = std::max(worst, norm(x - b.at(id)));
    if ((start.at(id).x < 0.02) != (x.x < 0.02)) ++crossed;
  }
  EXPECT_GT(crossed, 20);  // migration happened
  EXPECT_LT(worst, 1e-12);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::printf("2-rank vs 1-rank: %ld crossed the border, largest position difference %.3g m\n", crossed, worst);
}

}  // namespace
}  // namespace turbid
