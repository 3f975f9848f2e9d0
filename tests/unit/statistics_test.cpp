// The time statistics ([statistics], diagnostics/statistics.hpp) against hand values of known
// signals:
//  - RunningMoments: N samples of x_n = A + a sin(theta_n) and y_n = B + b sin(theta_n + phi),
//    theta_n = 2 pi n / N, have the mean A (and B), the variances a^2/2 and b^2/2 and the
//    covariance a b cos(phi) / 2 exactly (sum_n sin^2 = N/2, sum_n sin = 0 for N > 2);
//  - the profiles written by write_statistics pool the cells of a row over the periodic x and z:
//    u = U(y) + a sin(theta_n) + s sin(2 pi z_k / Lz) on every face has the row mean U(y) and
//    the pooled variance a^2/2 + s^2/2 (the spatial part counts: Chan et al.'s combination),
//    v = c sin(theta_n + phi) the covariance <u'v'> = a c cos(phi) / 2 and w = 0.
//  - with particles, the profile's mean particle velocity is the particles' velocity averaged over
//    the samples (fixed positions, the velocity set per sample: the flux over the fraction) and
//    the volume fraction integrates to the particles' volume (the spreading conserves it).
// Tolerances: 1e-13 relative, a few hundred round-offs of the sums of 1000 samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "diagnostics/statistics.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

TEST(Statistics, RunningMomentsOfASineAgainstHandValues) {
  const int n = 1000;
  const double A = 3.0, a = 0.5, B = -1.25, b = 2.0, phi = 0.7;
  RunningMoments m(2, 2, {{0, 0}, {1, 1}, {0, 1}});
  for (int s = 0; s < n; ++s) {
    const double theta = kTwoPi * s / n;
    m.begin_sample();
    for (std::size_t point = 0; point < 2; ++point) {
      const double scale = 1.0 + double(point);  // the second point: twice the amplitudes
      const double x[2] = {A + scale * a * std::sin(theta), B + scale * b * std::sin(theta + phi)};
      m.add(point, x);
    }
  }
  EXPECT_EQ(m.samples, n);
  for (std::size_t point = 0; point < 2; ++point) {
    const double scale = 1.0 + double(point);
    EXPECT_NEAR(m.mean[point * 2 + 0], A, 1e-13 * A);
    EXPECT_NEAR(m.mean[point * 2 + 1], B, 1e-13 * std::abs(B));
    const double var_x = scale * scale * a * a / 2, var_y = scale * scale * b * b / 2;
    const double cov = scale * scale * a * b * std::cos(phi) / 2;
    EXPECT_NEAR(m.covariance(point, 0), var_x, 1e-13 * var_x);
    EXPECT_NEAR(m.covariance(point, 1), var_y, 1e-13 * var_y);
    EXPECT_NEAR(m.covariance(point, 2), cov, 1e-13 * std::abs(cov));
  }
}

// One row of a profile CSV: the column values by name.
std::vector<std::vector<std::string>> read_csv(const std::string& path, std::vector<std::string>& header) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header.empty()) header = cells;
    else rows.push_back(cells);
  }
  return rows;
}

// Writes the statistics of sim into a temporary run folder and reads back profiles_final.csv
// (its header into header); fields: whether fields_final.pvtr was written too.
std::vector<std::vector<std::string>> final_profiles(const Simulation& sim, std::vector<std::string>& header,
                                                     bool* fields = nullptr) {
  const std::string dir = std::filesystem::temp_directory_path() / ("turbid_statistics_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_statistics(sim, dir, "final");
  auto rows = read_csv(dir + "/statistics/profiles_final.csv", header);
  if (fields) *fields = std::filesystem::exists(dir + "/statistics/fields_final.pvtr");
  std::filesystem::remove_all(dir);
  return rows;
}

TEST(Statistics, ProfilesPoolTimeAndThePeriodicDirections) {
  auto sim = testing::make_sim(R"([domain]
length = [1.0, 0.4, 0.5]
[grid]
cells = [6, 4, 8]
[boundary]
)" + testing::kPeriodicXZ + testing::kLaminarWater + R"(
[statistics]
start = 0.0
)");
  Simulation& s = *sim;
  s.statistics = make_statistics(s);
  const Grid& g = s.grid;
  const int n = 1000, ng = g.ng;
  const double a = 0.3, sz = 0.2, c = 0.8, phi = 1.1;
  auto U = [](double y) { return 1.0 + 2.0 * y; };
  for (int t = 0; t < n; ++t) {
    const double theta = kTwoPi * t / n;
    for (int k = -ng; k < s.decomp.nzl + ng; ++k)
      for (int j = -ng; j < g.ny + ng; ++j)
        for (int i = -ng; i < s.decomp.nxl + ng; ++i) {
          s.st.u(i, j, k) = U(g.yc[j]) + a * std::sin(theta) + sz * std::sin(kTwoPi * g.z_centre(s.decomp.k0 + k) / g.lz);
          s.st.v(i, j, k) = c * std::sin(theta + phi);
          s.st.w(i, j, k) = 0.0;
        }
    s.st.time = 0.01 * (t + 1);
    sample_statistics(s, 1e-12);
  }
  std::vector<std::string> header;
  bool fields = false;
  const auto rows = final_profiles(s, header, &fields);
  EXPECT_TRUE(fields);
  ASSERT_EQ(rows.size(), std::size_t(g.ny));
  auto col = [&](const std::string& name) {
    for (std::size_t q = 0; q < header.size(); ++q)
      if (header[q] == name) return q;
    ADD_FAILURE() << "no column " << name;
    return std::size_t(0);
  };
  const double var_u = a * a / 2 + sz * sz / 2, cov_uv = a * c * std::cos(phi) / 2;
  for (int j = 0; j < g.ny; ++j) {
    const auto& r = rows[std::size_t(j)];
    EXPECT_NEAR(std::stod(r[col("y")]), g.yc[j], 1e-12);
    EXPECT_NEAR(std::stod(r[col("u_mean")]), U(g.yc[j]), 1e-13 * U(g.yc[j]));
    EXPECT_NEAR(std::stod(r[col("v_mean")]), 0.0, 1e-13);
    EXPECT_NEAR(std::stod(r[col("u_rms")]), std::sqrt(var_u), 1e-13 * std::sqrt(var_u));
    EXPECT_NEAR(std::stod(r[col("v_rms")]), c / std::sqrt(2.0), 1e-13 * c);
    EXPECT_NEAR(std::stod(r[col("w_rms")]), 0.0, 1e-13);
    EXPECT_NEAR(std::stod(r[col("uv")]), cov_uv, 1e-13 * std::abs(cov_uv));
    EXPECT_NEAR(std::stod(r[col("uw")]), 0.0, 1e-13);
  }
}

TEST(Statistics, ParticleVelocityAndVolumeFraction) {
  auto sim = testing::make_coupled_sim(R"([domain]
length = [0.004, 0.008, 0.004]
gravity = 0.0
[grid]
cells = [4, 8, 4]
stretching = "tanh_bottom"
)" + testing::kLaminarWater + testing::kFreeSlipYPeriodicXZ + R"(
[statistics]
[particles]
coupling = "one_way"
)" + testing::hand_placed_quartz("100e-6", "5e6"), MPI_COMM_SELF);
  Simulation& s = *sim;
  DemSystem& dem = *s.particles->dem;
  const double r = 50e-6;
  const Vec3 at[3] = {{0.0011, 0.0013, 0.0007}, {0.0025, 0.0052, 0.0031}, {0.0038, 0.0071, 0.0019}};
  for (const Vec3& x : at) dem.add_particle(r, 0, x, {0, 0, 0});
  s.statistics = make_statistics(s);
  const int n = 10;
  Vec3 sum{0, 0, 0};
  for (int t = 0; t < n; ++t) {
    const Vec3 v{0.1 + 0.01 * t, -0.02 * t, 0.003 * t * t};
    for (std::size_t q = 0; q < dem.particles().n_local; ++q) dem.particles().vel[q] = v;
    sum = sum + v;
    s.st.time = 0.01 * (t + 1);
    sample_statistics(s, 1e-12);
  }
  std::vector<std::string> header;
  const auto rows = final_profiles(s, header);
  const Grid& g = s.grid;
  ASSERT_EQ(rows.size(), std::size_t(g.ny));
  auto value = [&](std::size_t row, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return std::stod(rows[row][std::size_t(it - header.begin())]);
  };
  double volume = 0.0;
  const Vec3 mean{sum.x / n, sum.y / n, sum.z / n};
  for (int j = 0; j < g.ny; ++j) {
    const double eps = value(std::size_t(j), "particle_volume_fraction");
    volume += eps * g.lx * g.lz * g.dyf[j];
    if (eps == 0.0) continue;
    EXPECT_NEAR(value(std::size_t(j), "particle_u"), mean.x, 1e-13 * std::abs(mean.x));
    EXPECT_NEAR(value(std::size_t(j), "particle_v"), mean.y, 1e-13 * std::abs(mean.y));
    EXPECT_NEAR(value(std::size_t(j), "particle_w"), mean.z, 1e-13 * std::abs(mean.z));
  }
  const double expected = 3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(volume, expected, 1e-12 * expected);
}

}  // namespace
}  // namespace turbid
