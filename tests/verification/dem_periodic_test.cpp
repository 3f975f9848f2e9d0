// Particles across a periodic face keep their contacts: a sliding, frictional stack of two
// spheres on a floor, once in the middle of a periodic box and once placed so that it crosses
// the periodic x face (and is wrapped at a list build while its contacts are open), must follow
// the same trajectory up to the translation. The contacts between the spheres and with the floor
// carry tangential history (Mindlin, Coulomb limit); a history lost at the wrap, or an image one
// period off, changes the trajectory by far more than the round-off of the translated positions
// (~1e-17 m, measured below 1e-15 m).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "dem_test_util.hpp"
#include "particles/migration.hpp"

namespace turbid {
namespace {

constexpr double kL = 0.02, kR = 1e-3;

DemSystem stack_at(double x0) {
  DemSettings s;
  s.box_lo = {0, 0, 0};
  s.box_hi = {kL, 0.02, 0.01};
  s.face_is_wall = {false, false, true, false, false, false};  // the floor; x and z periodic
  s.materials = {demtest::material(5e6, 0.45, 2500)};
  s.wall_material = s.materials.front();
  s.particle_props = s.wall_props = {0.5, 0.5};
  s.dt = 1e-5;
  s.skin = 1e-4;
  DemPartition part = make_partition(MPI_COMM_SELF, s.box_lo, s.box_hi, {0.0, kL}, {0.0, 0.01}, true, true);
  DemSystem dem(std::move(part), s);
  // The lower sphere slides along x on the floor; the upper one rests on it, slower and spinning.
  const double lean = 0.3 * kR, rise = std::sqrt(4 * kR * kR - lean * lean);
  dem.add_particle(kR, 0, {x0, kR * 0.9999, 0.005}, {0.2, 0, 0});
  dem.add_particle(kR, 0, {x0 + lean, kR + rise * 0.9999, 0.005}, {0.19, 0, 0.002}, {0, 0, 3});
  dem.initialize();
  return dem;
}

TEST(DemPeriodic, ContactsCrossThePeriodicFace) {
  // a stays inside (x from 5 to ~9 mm); b starts 1.5 mm short of x = L and goes through it.
  const double xa = 0.25 * kL, xb = kL - 1.5e-3;
  DemSystem a = stack_at(xa), b = stack_at(xb);
  long open_a = 0, open_b = 0;
  for (int n = 0; n < 40; ++n) {
    a.advance_steps(50, 1e-5);
    b.advance_steps(50, 1e-5);
    const DemTotals ta = a.totals(), tb = b.totals();
    EXPECT_EQ(ta.contacts, tb.contacts) << "outer step " << n;
    EXPECT_EQ(ta.wall_contacts, tb.wall_contacts) << "outer step " << n;
    open_a += ta.contacts + ta.wall_contacts;
    open_b += tb.contacts + tb.wall_contacts;
  }
  EXPECT_GT(open_a, 60);  // the stack stayed in contact most of the run (two contacts a step)
  double worst = 0, crossed = 0;
  for (int64_t id : {0, 1}) {
    const size_t ia = demtest::index_of(a.particles(), id), ib = demtest::index_of(b.particles(), id);
    ASSERT_NE(ia, size_t(-1));
    ASSERT_NE(ib, size_t(-1));
    Vec3 d = b.particles().pos[ib] - a.particles().pos[ia];
    d.x -= xb - xa;                       // the translation between the two set-ups
    d.x -= kL * std::round(d.x / kL);     // b was wrapped: one period back
    worst = std::max(worst, norm(d));
    worst = std::max(worst, norm(b.particles().vel[ib] - a.particles().vel[ia]) * 1e-3);
    crossed += b.particles().pos[ib].x < 0.25 * kL;  // b's stack went through x = L
  }
  EXPECT_EQ(crossed, 2);
  EXPECT_LT(worst, 1e-12);
  std::printf("stack across the periodic face vs inside: largest difference %.3g m, %ld open contacts summed\n", worst,
              open_b);
}

}  // namespace
}  // namespace turbid
