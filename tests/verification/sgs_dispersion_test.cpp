// The Langevin sub-grid dispersion (coupling/sgs_dispersion.hpp) against its defining statistics,
// in a steady, uniform sub-grid energy (nu_t uniform on a uniform grid, still water):
//  - a tracer (no slip): u' of every component has the variance 2k/3 at every step and the
//    autocorrelation exp(-tau / T_L), T_L = C_T Delta / (C_eps sqrt(k)), at fluid steps of 0.5 and
//    2 T_L (the update is the exact OU solution, so the step does not matter; an Euler-Maruyama
//    step would give 1 - dt/T: 0.5 instead of 0.61 at the first lag);
//  - crossing trajectories: with a slip of 5 sigma along (1, 1, 0)/sqrt(2) the component along
//    the slip decorrelates over T_L / sqrt(1 + 25 beta^2), the two across it over
//    T_L / sqrt(1 + 100 beta^2) (Csanady 1963), the variance staying 2k/3.
// The estimates average 4000 particles, each an independent realisation (its own hashed random
// numbers); the standard error of each is the spread over the particles / sqrt(4000), and each
// must lie within 4 standard errors of the formula. The draws are fixed by the hash of id and
// step, so the test is deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coupling/sgs_dispersion.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

constexpr int kParticles = 4000;

std::string still_box() {
  return R"(
[domain]
length = [0.016, 0.016, 0.016]
[grid]
cells = [8, 8, 8]
[time]
end = 1.0
[les]
model = "none"
[boundary]
)" + testing::kPeriodicXZ + R"(
)";
}

struct Box {
  std::unique_ptr<Simulation> sim;
  FluidAtParticles f;
  long step = 0;
  double k = 0, sigma2 = 0, t_l = 0;
};

Box make_box(double nu_t) {
  Box b;
  b.sim = testing::make_sim(still_box(), MPI_COMM_SELF);
  Simulation& s = *b.sim;
  std::fill(s.st.nu_t.a.begin(), s.st.nu_t.a.end(), nu_t);
  b.f.grid = &s.grid;
  b.f.decomp = &s.decomp;
  b.f.u = &s.st.u;
  b.f.v = &s.st.v;
  b.f.w = &s.st.w;
  b.f.nu_t = &s.st.nu_t;
  b.f.step = &b.step;
  b.f.sgs_langevin = true;
  const double delta = s.grid.dx;  // a cube of cells
  b.k = std::pow(nu_t / (0.094 * delta), 2);
  b.sigma2 = 2.0 * b.k / 3.0;
  b.t_l = 0.635 * delta / (1.048 * std::sqrt(b.k));
  return b;
}

ParticleStore scattered(const Grid& g) {
  ParticleStore p;
  for (int n = 0; n < kParticles; ++n) {
    const double a = (n % 97 + 0.5) / 97.0, c = (n % 89 + 0.5) / 89.0, e = (n % 83 + 0.5) / 83.0;
    p.add(n, 1e-4, 2650, {a * g.lx, c * g.ly, e * g.lz}, {}, 0.0);
  }
  return p;
}

// The series of u' projected on the axes `dirs` over `steps` fluid steps of dt, each particle's
// velocity set to u' - drift before each update (a slip of exactly `drift`).
std::vector<std::vector<std::array<double, 3>>> run(Box& b, ParticleStore& p, const LangevinDispersion& m,
                                                    const Vec3& drift, const std::array<Vec3, 3>& dirs, int steps,
                                                    double dt) {
  std::vector<std::vector<std::array<double, 3>>> series(p.n_local);
  for (int n = 0; n <= steps; ++n) {
    for (size_t i = 0; i < p.n_local; ++i) p.vel[i] = p.sgs_velocity[i] - drift;
    b.step = n;
    advance_langevin(b.f, m, p, dt);  // n = 0: the first draw, from the stationary distribution
    for (size_t i = 0; i < p.n_local; ++i)
      series[i].push_back({dot(p.sgs_velocity[i], dirs[0]), dot(p.sgs_velocity[i], dirs[1]),
                           dot(p.sgs_velocity[i], dirs[2])});
  }
  return series;
}

// Mean over particles of (1/(N - lag)) sum_t u(t) u(t + lag) / sigma2, and its standard error.
std::pair<double, double> correlation(const std::vector<std::vector<std::array<double, 3>>>& s, int comp, int lag,
                                      double sigma2) {
  double sum = 0, sum2 = 0;
  for (const auto& series : s) {
    double c = 0;
    const size_t n = series.size() - size_t(lag);
    for (size_t t = 0; t < n; ++t) c += series[t][size_t(comp)] * series[t + size_t(lag)][size_t(comp)];
    c /= double(n) * sigma2;
    sum += c;
    sum2 += c * c;
  }
  const double m = sum / double(s.size());
  const double var = sum2 / double(s.size()) - m * m;
  return {m, std::sqrt(var / double(s.size()))};
}

void expect_correlation(const std::vector<std::vector<std::array<double, 3>>>& s, int comp, int lag, double sigma2,
                        double want, const char* what) {
  const auto [got, se] = correlation(s, comp, lag, sigma2);
  std::printf("%s, component %d, lag %d: %.4f (formula %.4f, standard error %.4f, %.1f se)\n", what, comp, lag, got,
              want, se, std::abs(got - want) / se);
  EXPECT_LT(std::abs(got - want), 4 * se) << what << " component " << comp << " lag " << lag;
}

TEST(SgsDispersion, LangevinVarianceAndAutocorrelation) {
  for (double steps_per_tl : {2.0, 0.5}) {
    Box b = make_box(1e-5);
    ParticleStore p = scattered(b.sim->grid);
    const double dt = b.t_l / steps_per_tl;
    const std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
    const auto s = run(b, p, LangevinDispersion{}, {}, axes, 60, dt);
    char what[64];
    std::snprintf(what, sizeof what, "tracer, dt = %.1f T_L", 1 / steps_per_tl);
    for (int comp = 0; comp < 3; ++comp)
      for (int lag = 0; lag <= 3; ++lag)
        expect_correlation(s, comp, lag, b.sigma2, std::exp(-lag * dt / b.t_l), what);
  }
}

TEST(SgsDispersion, CrossingTrajectoriesShortenTheTimeScale) {
  Box b = make_box(1e-5);
  ParticleStore p = scattered(b.sim->grid);
  const LangevinDispersion m{0.635, 1.0};
  const double r = 5.0;  // slip / sigma
  const double t_par = b.t_l / std::sqrt(1 + r * r), t_perp = b.t_l / std::sqrt(1 + 4 * r * r);
  const double dt = 0.5 * t_perp;
  const double c = 1 / std::sqrt(2.0);
  const std::array<Vec3, 3> dirs{Vec3{c, c, 0}, Vec3{c, -c, 0}, Vec3{0, 0, 1}};  // along, across, across
  const auto s = run(b, p, m, r * std::sqrt(b.sigma2) * dirs[0], dirs, 60, dt);
  for (int lag = 0; lag <= 3; ++lag) {
    expect_correlation(s, 0, lag, b.sigma2, std::exp(-lag * dt / t_par), "slip 5 sigma, along");
    expect_correlation(s, 1, lag, b.sigma2, std::exp(-lag * dt / t_perp), "slip 5 sigma, across");
    expect_correlation(s, 2, lag, b.sigma2, std::exp(-lag * dt / t_perp), "slip 5 sigma, across (z)");
  }
  // The formulas themselves, and no crossing effect with beta = 0.
  const double delta = b.sim->grid.dx;
  const LagrangianTimes t = lagrangian_times(m, b.k, delta, r * std::sqrt(b.sigma2));
  EXPECT_NEAR(t.along / t_par, 1.0, 1e-12);
  EXPECT_NEAR(t.across / t_perp, 1.0, 1e-12);
  const LagrangianTimes t0 = lagrangian_times({0.635, 0.0}, b.k, delta, r * std::sqrt(b.sigma2));
  EXPECT_NEAR(t0.along / b.t_l, 1.0, 1e-12);
  EXPECT_NEAR(t0.across / b.t_l, 1.0, 1e-12);
}

// Where nu_t is zero the sub-grid velocity is zero; a particle that then reaches water with k > 0
// (or was just injected) starts from the stationary distribution.
TEST(SgsDispersion, NoEnergyNoVelocity) {
  Box b = make_box(0.0);
  ParticleStore p = scattered(b.sim->grid);
  p.sgs_velocity[0] = {1, 2, 3};
  advance_langevin(b.f, LangevinDispersion{}, p, 1e-3);
  for (size_t i = 0; i < p.n_local; ++i) EXPECT_EQ(norm(p.sgs_velocity[i]), 0.0);
}

}  // namespace
}  // namespace turbid
