// The transfer kernel and the Langevin sub-grid dispersion on 2 ranks against 1 rank.
//  - The diffusion filter alone (coupling/kernel_filter.hpp): a field of the global indices on
//    every node layout, filtered with halo exchanges between the ranks and across the periodic
//    faces, equals the 1-rank result to 1e-12 (each node's update takes the same operands on any
//    layout; measured: identical).
//  - A coupled run (four-way, volume-filtered, a kernel 2.1 cells wide, Langevin dispersion in a
//    Smagorinsky LES of perturbed water): after 10 fluid steps the water's velocity, the
//    particles' force on it, their volume fraction and its rate (all through the kernel), the
//    particles' positions and their sub-grid velocities agree with the 1-rank run to round-off
//    amplified by the steps (1e-10 relative for the fields, 1e-12 m, 1e-10 of the largest u').
//    The random numbers hash id and step, so any difference beyond round-off is a defect.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "coupling/kernel_filter.hpp"
#include "coupling/particles_setup.hpp"
#include "support/flow_case.hpp"
#include "support/mpi_fields.hpp"
#include "support/particle_gather.hpp"

namespace turbid {
namespace {

std::string coupled_case(const std::string& ranks) {
  return R"(
[domain]
length = [0.02, 0.02, 0.02]
gravity = 9.81
[grid]
cells = [12, 12, 12]
stretching = "tanh_bottom"
ranks = )" + ranks + R"(
[time]
end = 1.0
[les]
model = "smagorinsky"
[initial]
velocity = [0.02, 0.0, 0.0]
perturbation = 0.01
[boundary]
y_lo = { type = "wall" }
y_hi = { type = "free_slip" }
)" + testing::kPeriodicXZ + R"(
[particles]
coupling = "four_way"
volume_filtered = true
sgs_dispersion = "langevin"
kernel_width = 3.5e-3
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

std::unique_ptr<Simulation> run(const std::string& ranks, MPI_Comm comm) {
  auto sim = testing::make_coupled_sim(coupled_case(ranks), comm);
  sim->particles->dem->initialize();
  for (int n = 0; n < 10; ++n) testing::coupled_step(*sim, 2e-3);
  return sim;
}

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

void compare_filter(const std::string& ranks) {
  auto par = testing::make_sim(coupled_case(ranks), MPI_COMM_WORLD);
  auto ser = testing::make_sim(coupled_case("[1, 1]"), MPI_COMM_SELF);
  const Grid& g = par->grid;
  const double variance = kernel_filter_variance(3.5 * g.dx);
  double worst = 0;
  for (NodeLayout at : {NodeLayout::centres, NodeLayout::x_faces, NodeLayout::y_faces, NodeLayout::z_faces}) {
    std::vector<double> out[2];
    for (Simulation* s : {par.get(), ser.get()}) {
      const Decomp& d = s->decomp;
      Field f(d.nxl, g.ny, d.nzl, g.ng), scratch;
      for (int k = 0; k < d.nzl; ++k)
        for (int j = 0; j < g.ny; ++j)
          for (int i = 0; i < d.nxl; ++i) {
            const int ig = d.i0 + i, kg = d.k0 + k;
            f(i, j, k) = (at == NodeLayout::y_faces && j == g.ny - 1) ? 0.0 : 1.0 + ((ig * 7 + j * 3 + kg * 11) % 13);
          }
      kernel_filter(g, d, at, variance, f, scratch);
      out[s == ser.get()] = testing::gather(*s, f);
    }
    worst = std::max(worst, testing::max_rel_diff(out[1], out[0]));
  }
  if (world_rank() == 0) std::printf("kernel filter, grid.ranks = %s: %.2e relative to 1 rank\n", ranks.c_str(), worst);
  EXPECT_LT(worst, 1e-12);
}

void compare_coupled(const std::string& ranks) {
  const auto par = run(ranks, MPI_COMM_WORLD), ser = run("[1, 1]", MPI_COMM_SELF);
  const ParticleSystem &pp = *par->particles, &ps = *ser->particles;
  double fields = 0;
  for (auto f : {&FlowState::u, &FlowState::v, &FlowState::w})
    fields = std::max(fields, testing::max_rel_diff(testing::gather(*ser, ser->st.*f), testing::gather(*par, par->st.*f)));
  for (const Field ParticleSystem::*f : {&ParticleSystem::su, &ParticleSystem::sv, &ParticleSystem::sw,
                                         &ParticleSystem::eps_p, &ParticleSystem::eps_p_end})
    fields = std::max(fields, testing::max_rel_diff(testing::gather(*ser, ps.*f), testing::gather(*par, pp.*f)));
  fields = std::max(fields, testing::max_rel_diff(testing::gather(*ser, ps.fraction.rate),
                                                  testing::gather(*par, pp.fraction.rate)));
  const auto xa = testing::gather_positions(*pp.dem, true), xb = testing::gather_positions(*ps.dem, true);
  auto sgs = [](const ParticleStore& p, size_t i) { return p.sgs_velocity[i]; };
  const auto ua = testing::gather_by_id(*pp.dem, sgs), ub = testing::gather_by_id(*ps.dem, sgs);
  ASSERT_EQ(xa.size(), xb.size());
  ASSERT_EQ(ua.size(), ub.size());
  double dx = 0, du = 0, u_max = 0;
  for (const auto& [id, x] : xa) dx = std::max(dx, norm(x - xb.at(id)));
  for (const auto& [id, u] : ub) {
    du = std::max(du, norm(u - ua.at(id)));
    u_max = std::max(u_max, norm(u));
  }
  double eps_max = 0;
  for (double e : testing::gather(*ser, ps.eps_p_end)) eps_max = std::max(eps_max, e);
  if (world_rank() == 0)
    std::printf("coupled with kernel and Langevin, grid.ranks = %s: fields %.2e relative, positions %.2e m, u' %.2e "
                "of its largest %.3g m/s; largest eps_p %.3g\n",
                ranks.c_str(), fields, dx, du / u_max, u_max, eps_max);
  EXPECT_GT(u_max, 0.0);   // the dispersion acted
  EXPECT_GT(eps_max, 0.0);  // and the particles reached the grid
  EXPECT_LT(fields, 1e-10);
  EXPECT_LT(dx, 1e-12);
  EXPECT_LT(du, 1e-10 * u_max);
}

TEST(SgsKernelMpi, FilterXSplitMatchesOneRank) { compare_filter("[2, 1]"); }
TEST(SgsKernelMpi, FilterZSplitMatchesOneRank) { compare_filter("[1, 2]"); }
TEST(SgsKernelMpi, CoupledXSplitMatchesOneRank) { compare_coupled("[2, 1]"); }
TEST(SgsKernelMpi, CoupledZSplitMatchesOneRank) { compare_coupled("[1, 2]"); }

}  // namespace
}  // namespace turbid
