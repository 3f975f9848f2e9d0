// The transfer kernel's diffusion filter (coupling/kernel_filter.hpp):
//  - second moment: a delta on one node, filtered, has the variance W^2 / (8 ln 2) per axis (the
//    Gaussian of full width at half maximum W) about the node, on every node layout. On a uniform
//    axis each explicit step adds exactly 2 D dt, so to 1e-12 (measured 1e-14); on the stretched y
//    axis exactly on the v nodes too (1e-10: 24 steps of round-off, measured 7e-12), and on the
//    cell centres within the grid's second differences (measured 2.7e-3, tolerance 1 %). Its mean
//    stays on the node (1e-12 of a cell) and its integral is 1 (1e-13).
//    At the first node of a periodic axis it spreads across the periodic face alike.
//  - conservation: a random positive field on every layout, with walls and open faces in x and y
//    and a periodic z, keeps sum V f to round-off (1e-13) and stays positive; boundary face nodes
//    stay empty.
//  - the number of steps is the fewest with weights >= 0 with a margin of two: ceil(2 sigma^2 / h^2)
//    on a uniform axis.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/kernel_filter.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

std::string box(const std::string& stretching, const std::string& x_faces) {
  return R"(
[domain]
length = [0.032, 0.032, 0.032]
[grid]
cells = [32, 32, 32]
stretching = ")" + stretching + R"("
beta = 1.2
[time]
end = 1.0
[les]
model = "none"
[boundary]
)" + x_faces + R"(z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)";
}
const std::string kPeriodicX = "x_lo = { type = \"periodic\" }\nx_hi = { type = \"periodic\" }\n";
const std::string kOpenX = "x_lo = { type = \"wall\" }\nx_hi = { type = \"outflow\" }\n";

// Node position along each axis (global index) and node length (the volume's factor).
double node_x(const Grid& g, NodeLayout at, int i) { return at == NodeLayout::x_faces ? (i + 1) * g.dx : (i + 0.5) * g.dx; }
double node_z(const Grid& g, NodeLayout at, int k) { return at == NodeLayout::z_faces ? (k + 1) * g.dz : (k + 0.5) * g.dz; }
double node_y(const Grid& g, NodeLayout at, int j) { return at == NodeLayout::y_faces ? g.yf[size_t(j + 1)] : g.yc[j]; }
double node_dy(const Grid& g, NodeLayout at, int j) { return at == NodeLayout::y_faces ? g.dyc[j] : g.dyf[j]; }

struct Moments {
  double total = 0;
  Vec3 mean, variance;
};
Moments moments(const Grid& g, NodeLayout at, const Field& f) {
  Moments m;
  auto each = [&](auto&& visit) {
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          visit(f(i, j, k) * node_dy(g, at, j), Vec3{node_x(g, at, i), node_y(g, at, j), node_z(g, at, k)});
  };
  each([&](double w, const Vec3& x) {
    m.total += w;
    m.mean += w * x;
  });
  m.mean *= 1.0 / m.total;
  each([&](double w, const Vec3& x) {
    const Vec3 r = x - m.mean;
    m.variance += w * Vec3{r.x * r.x, r.y * r.y, r.z * r.z};
  });
  m.variance *= 1.0 / m.total;
  return m;
}

void delta_spread(const std::string& stretching, NodeLayout at, double tolerance_y) {
  auto sim = testing::make_sim(box(stretching, kPeriodicX), MPI_COMM_SELF);
  const Grid& g = sim->grid;
  Field f(g.nx, g.ny, g.nz, g.ng), scratch;
  f(15, 15, 15) = 1.0 / node_dy(g, at, 15);
  // The Gaussian of full width at half maximum W: sigma = W / (2 sqrt(2 ln 2)).
  const double width = 4.5 * g.dx, want = std::pow(width / (2 * std::sqrt(2 * std::log(2.0))), 2);
  EXPECT_NEAR(kernel_filter_variance(width) / want, 1.0, 1e-15);
  const Moments before = moments(g, at, f);
  kernel_filter(g, sim->decomp, at, want, f, scratch);
  const Moments m = moments(g, at, f);
  const auto n = kernel_filter_steps(g, at, want);
  std::printf("%s y, layout %d: variance / target x %.15f y %.15f z %.15f (steps %d %d %d), mean moved %.1e cells\n",
              stretching.c_str(), int(at), m.variance.x / want, m.variance.y / want, m.variance.z / want, n[0], n[1],
              n[2], norm(m.mean - before.mean) / g.dx);
  EXPECT_NEAR(m.variance.x / want, 1.0, 1e-12);
  EXPECT_NEAR(m.variance.z / want, 1.0, 1e-12);
  EXPECT_NEAR(m.variance.y / want, 1.0, tolerance_y);
  EXPECT_NEAR(m.total, 1.0, 1e-13);
  if (stretching == "uniform" || at == NodeLayout::y_faces) {
    EXPECT_LT(norm(m.mean - before.mean), 1e-12 * g.dx);
  }
  EXPECT_EQ(n[0], int(std::ceil(2 * want / (g.dx * g.dx))));
}

TEST(KernelFilter, DeltaSpreadsToTheSetVariance) {
  for (NodeLayout at : {NodeLayout::centres, NodeLayout::x_faces, NodeLayout::y_faces, NodeLayout::z_faces})
    delta_spread("uniform", at, 1e-12);
}
TEST(KernelFilter, DeltaSpreadsToTheSetVarianceOnAStretchedGrid) {
  delta_spread("tanh_both", NodeLayout::y_faces, 1e-10);  // exact on the v nodes (measured 7e-12: round-off)
  delta_spread("tanh_both", NodeLayout::centres, 1e-2);  // measured 2.7e-3
}

// A delta on the first node of the periodic x and z axes spreads across the periodic faces as
// in the middle: the variance about the node, over the nearest images, is the target (1e-12).
TEST(KernelFilter, DeltaAtAPeriodicFaceWrapsAround) {
  auto sim = testing::make_sim(box("uniform", kPeriodicX), MPI_COMM_SELF);
  const Grid& g = sim->grid;
  const double want = kernel_filter_variance(4.5 * g.dx);
  for (NodeLayout at : {NodeLayout::centres, NodeLayout::x_faces, NodeLayout::z_faces}) {
    Field f(g.nx, g.ny, g.nz, g.ng), scratch;
    f(0, 15, 0) = 1.0;
    kernel_filter(g, sim->decomp, at, want, f, scratch);
    double total = 0, vx = 0, vz = 0;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const double rx = (i <= g.nx / 2 ? i : i - g.nx) * g.dx, rz = (k <= g.nz / 2 ? k : k - g.nz) * g.dz;
          total += f(i, j, k);
          vx += f(i, j, k) * rx * rx;
          vz += f(i, j, k) * rz * rz;
        }
    std::printf("layout %d at the periodic faces: variance / target x %.15f z %.15f\n", int(at), vx / total / want,
                vz / total / want);
    EXPECT_NEAR(vx / total / want, 1.0, 1e-12);
    EXPECT_NEAR(vz / total / want, 1.0, 1e-12);
  }
}

TEST(KernelFilter, ConservesAndStaysPositive) {
  auto sim = testing::make_sim(box("tanh_both", kOpenX), MPI_COMM_SELF);
  const Grid& g = sim->grid;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (NodeLayout at : {NodeLayout::centres, NodeLayout::x_faces, NodeLayout::y_faces, NodeLayout::z_faces}) {
    Field f(g.nx, g.ny, g.nz, g.ng), scratch;
    // x faces: the last (x = Lx, an outflow) is a boundary node; y faces: the top is the wall's
    const int nx = at == NodeLayout::x_faces ? g.nx - 1 : g.nx, ny = at == NodeLayout::y_faces ? g.ny - 1 : g.ny;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) f(i, j, k) = u(rng) * u(rng) * u(rng);  // peaks and near-empty nodes
    const double before = moments(g, at, f).total;
    kernel_filter(g, sim->decomp, at, kernel_filter_variance(5 * g.dx), f, scratch);
    const double after = moments(g, at, f).total;
    double lowest = 1, boundary = 0;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          if (i < nx && j < ny) lowest = std::min(lowest, f(i, j, k));
          else boundary = std::max(boundary, std::abs(f(i, j, k)));
        }
    std::printf("layout %d: sum V f changed by %.2e relative, lowest value %.3g\n", int(at), after / before - 1, lowest);
    EXPECT_NEAR(after / before, 1.0, 1e-13);  // round-off of the sums (measured up to 6e-15)
    EXPECT_GT(lowest, 0.0);
    EXPECT_EQ(boundary, 0.0);
  }
}

}  // namespace
}  // namespace turbid
