// One rank and two ranks give the same flow to round-off. A 3-D case with every ingredient
// (stretched y, Smagorinsky + van Driest, an inflow patch, convective outflow, no-slip side
// walls, a settling scalar with buoyancy, random initial noise) runs 12 steps on a 1-rank
// communicator and on both ranks, split along x and along z; the gathered fields must agree to
// 1e-11 relative; so must a periodic x-z channel with two settling classes (below). (The FFT
// plans may differ between layouts, so bitwise equality is not expected; 1e-11 is round-off
// amplified over 36 stage projections.)
#include <gtest/gtest.h>

#include <cmath>

#include "support/flow_case.hpp"
#include "support/mpi_fields.hpp"

using namespace turbid;
using namespace turbid::testing;

namespace {

std::string case_text(int px, int pz) {
  return R"(
[domain]
length = [0.4, 0.1, 0.08]
slope = 0.01
[grid]
cells = [24, 12, 8]
stretching = "tanh_bottom"
beta = 1.3
ranks = [)" + std::to_string(px) + ", " + std::to_string(pz) + R"(]
[time]
end = 10.0
[les]
model = "smagorinsky"
[[scalars]]
name = "mud"
excess_density_ratio = 0.0165
settling_velocity = 1.0e-4
[boundary]
x_lo = { type = "wall", patch = [{ type = "inflow", y = [0.0, 0.03], z = [0.0, 0.08], velocity = 0.05, scalars = { mud = 0.9 } }] }
x_hi = { type = "outflow" }
y_hi = { type = "free_slip" }
[initial]
perturbation = 0.003
)";
}

std::vector<std::vector<double>> run(int px, int pz, MPI_Comm comm, bool periodic = false) {
  // periodic: the channel benchmark's set-up with two classes (support/flow_case.hpp); on a
  // 1 x 2 grid one rank spans the periodic x, the transport sweep writes the scalars' x ghosts
  // itself, and the z halos cross the ranks.
  const std::string ranks = "ranks = [" + std::to_string(px) + ", " + std::to_string(pz) + "]";
  auto sim = make_sim(periodic ? periodic_two_class_case(ranks) : case_text(px, pz), comm);
  // (stable_dt is a global maximum, the same on any layout)
  for (int n = 0; n < 12; ++n) advance(*sim, periodic ? stable_dt(*sim) : 0.02);
  std::vector<std::vector<double>> out = {gather(*sim, sim->st.u), gather(*sim, sim->st.v), gather(*sim, sim->st.w),
                                          gather(*sim, sim->st.nu_t)};
  for (const Field& c : sim->st.c) out.push_back(gather(*sim, c));
  return out;
}

}  // namespace

TEST(FlowMpi, TwoRanksMatchOneRank) {
  int size = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ASSERT_EQ(size, 2) << "run with mpiexec -n 2";
  const auto serial = run(1, 1, MPI_COMM_SELF);
  const char* names[] = {"u", "v", "w", "nu_t", "mud"};
  for (auto [px, pz] : {std::pair{2, 1}, std::pair{1, 2}}) {
    const auto parallel = run(px, pz, MPI_COMM_WORLD);
    for (int q = 0; q < 5; ++q)
      EXPECT_LT(max_rel_diff(serial[q], parallel[q]), 1e-11) << names[q] << " with " << px << " x " << pz << " ranks";
  }
  EXPECT_GT(max_rel_diff(serial[0], std::vector<double>(serial[0].size(), 0.0)), 0.0);  // the flow is not trivial
}

TEST(FlowMpi, PeriodicChannelWithClassesMatchesOneRankOnBothSplits) {
  int size = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ASSERT_EQ(size, 2) << "run with mpiexec -n 2";
  const auto serial = run(1, 1, MPI_COMM_SELF, true);
  const char* names[] = {"u", "v", "w", "nu_t", "a", "b"};
  for (auto [px, pz] : {std::pair{1, 2}, std::pair{2, 1}}) {
    const auto parallel = run(px, pz, MPI_COMM_WORLD, true);
    for (int q = 0; q < 6; ++q)
      EXPECT_LT(max_rel_diff(serial[q], parallel[q]), 1e-11) << names[q] << " with " << px << " x " << pz << " ranks";
  }
  EXPECT_GT(max_rel_diff(serial[5], std::vector<double>(serial[5].size(), 0.0)), 0.0);
}
