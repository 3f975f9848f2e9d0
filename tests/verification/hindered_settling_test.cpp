// Hindered settling of a homogeneous suspension against Richardson & Zaki (1954).
//
// Set-up: quartz spheres (d = 100 um, 2650 kg/m3) in water, four-way coupled with the
// volume-filtered equations and the Wen & Yu drag, in a box periodic along gravity (x, with
// domain.vertical = "x") and across it in z, between free-slip walls in y (parallel to gravity:
// they take no weight and, free of shear stress, no drag). In a box periodic along gravity
// nothing carries the suspension's weight but the mean pressure gradient: the body force
// G = phi (rho_p / rho_f - 1) g upwards on the water (domain.body_force), which the particles
// feel too (the pressure-gradient force), balances it, so the mixture's momentum stays zero and
// the particles settle through a return flow of water. The particles start at rest in still
// water, one in each cell of an 8^3 lattice at a random place inside it (a homogeneous random
// suspension without empty or crowded cells), 8 to a fluid cell of a 4^3 grid; the box size
// sets the solid fraction phi (1 % to 20 %).
//
// Measured: the particles' mean velocity relative to the zero-volume-flux frame (the frame of a
// settling column with a bottom, which is Richardson-Zaki's),
//   u_s = <v_p> - j,   j = phi <v_p> + <eps u>   (the mean volume flux of particles and water),
// averaged over the second half of 60 ms (34 particle response times; the slip settles within
// a few), against u_t eps^n, u_t the single sphere's terminal velocity (Schiller-Naumann,
// Re_t = 0.80) and n from Rowe (1987), n = (4.7 + 0.41 Re_t^0.75) / (1 + 0.175 Re_t^0.75) = 4.40.
// (Relative to the water the particles slip at u_s / eps.)
// The Wen & Yu law itself, balanced at the mean fraction, lies within 0.5 % of this reference
// at these fractions; the simulation adds what the coupling does to it: the fraction each
// particle sees through the transfer kernel (its own volume included), the water's disturbance
// around each particle and the velocity fluctuations of the suspension.
// Achieved: +0.18, +0.56, +0.75, +0.67, +0.36 % at phi = 1, 5, 10, 15, 20 % (the law's own
// offset +0.08 to +0.46 %); a run four times as long (averaged over 120-240 ms, the velocity
// fluctuations grown to 25 % of u_s, thousands of contacts) gives at most +0.81 %. Tolerance
// 3 %: four times the worst, well inside the issue's 10 %; the dilute form (eps = 1 in the
// water's equations, the particles without the mean pressure gradient) misses by +1.2 to +35 %,
// the dilute Schiller-Naumann drag by +2.6 to +74 % (measured, phi = 1 to 20 %).
// The Beetstra law (fixed random arrays) is run at two fractions and printed: at low Re it drags
// more than a mobile suspension feels (25 % and 43 % slower settling than Richardson-Zaki at
// phi = 5 and 20 % by its own force balance), so it is checked against that balance, within the
// same 3 % (achieved +0.30 and +0.62 %).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "coupling/fluid_forces.hpp"
#include "sediment/settling.hpp"
#include "support/flow_case.hpp"

namespace turbid {
namespace {

constexpr double kD = 100e-6, kRhoP = 2650.0, kRho = 998.2, kNu = 1.0e-6, kG = 9.81;
constexpr int kCells = 4, kLattice = 8;  // fluid cells and particle lattice cells per side

std::string suspension_case(double length, double phi, const std::string& drag) {
  const double G = phi * (kRhoP / kRho - 1.0) * kG;
  char b[1600];
  std::snprintf(b, sizeof b, R"(
[domain]
length = [%.17g, %.17g, %.17g]
vertical = "x"
body_force = [%.17g, 0.0, 0.0]
[grid]
cells = [%d, %d, %d]
)", length, length, length, G, kCells, kCells, kCells);
  return b + testing::kLaminarWater + R"(
)" + testing::kFreeSlipYPeriodicXZ + R"(
[particles]
coupling = "four_way"
drag = ")" + drag + R"("
volume_filtered = true
impact_velocity = 0.02
)" + testing::hand_placed_quartz("100e-6", "5e4");
}

struct Settling {
  double u_s = 0;       // mean settling velocity in the zero-volume-flux frame, m/s (positive down)
  double phi = 0;       // the solid fraction
  double fluctuation = 0;  // rms of the particles' velocity about their mean, over u_s
  long contacts = 0;       // particle contacts summed over the fluid steps
  double overlap = 0;      // the largest overlap over the radius
};

Settling settle(double phi_target, const std::string& drag) {
  const double a = kD * std::cbrt(std::numbers::pi / (6.0 * phi_target));  // lattice cell
  const double length = kLattice * a;
  auto sim = testing::make_coupled_sim(suspension_case(length, phi_target, drag), MPI_COMM_SELF);
  DemSystem& dem = *sim->particles->dem;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(0.5 * kD, a - 0.5 * kD);
  for (int k = 0; k < kLattice; ++k)
    for (int j = 0; j < kLattice; ++j)
      for (int i = 0; i < kLattice; ++i)
        dem.add_particle(0.5 * kD, 0, {i * a + jitter(rng), j * a + jitter(rng), k * a + jitter(rng)}, {});
  dem.initialize();
  const Grid& g = sim->grid;
  const double volume = length * length * length;
  Settling out;
  out.phi = double(kLattice * kLattice * kLattice) * std::numbers::pi / 6.0 * kD * kD * kD / volume;
  const double dt = 5e-4;
  const int steps = 120, from = steps / 2;
  double v2 = 0;
  for (int n = 0; n < steps; ++n) {
    testing::coupled_step(*sim, dt);
    const DemTotals totals = dem.totals();
    out.contacts += totals.contacts;
    out.overlap = std::max(out.overlap, totals.max_overlap_ratio);
    if (n == 0) {
      EXPECT_GT(exchange_dt_limit(*sim->particles, g, sim->decomp, kRho), dt);
    }
    if (n < from) continue;
    const ParticleStore& p = dem.particles();
    double vp = 0, vv = 0;
    for (size_t i = 0; i < p.n_local; ++i) {
      vp += p.vel[i].x;
      vv += p.vel[i].x * p.vel[i].x;
    }
    vp /= double(p.n_local);
    double flux = 0;  // <eps u> over the box
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          flux += (sim->particles->setup.volume_filtered ? sim->particles->fraction.u(i, j, k) : 1.0) * sim->st.u(i, j, k);
    flux /= g.cells();
    const double j_total = out.phi * vp + flux;
    out.u_s += -(vp - j_total) / (steps - from);
    v2 += (vv / double(p.n_local) - vp * vp) / (steps - from);
  }
  out.fluctuation = std::sqrt(v2) / out.u_s;
  return out;
}

// The settling velocity a drag law gives a homogeneous suspension at fraction phi, in the
// zero-volume-flux frame: the drag balances eps times the buoyant weight (the mean pressure
// gradient carries the rest), 3 pi mu d f(Re_s, eps) s = eps (rho_p - rho_f) g pi d^3 / 6 for
// the slip s, and u_s = eps s.
double homogeneous_settling(const DragLaw& law, double phi) {
  const double eps = 1.0 - phi, ar = kG * kD * kD * kD * (kRhoP / kRho - 1.0) / (kNu * kNu);
  double lo = 1e-9, hi = 1e4;  // slip Reynolds number
  for (int it = 0; it < 200; ++it) {
    const double re = std::sqrt(lo * hi);
    const double f = std::visit([&](const auto& l) { return l.factor(re, eps); }, law);
    (f * re > eps * ar / 18.0 ? hi : lo) = re;
  }
  return eps * lo * kNu / kD;
}

TEST(HinderedSettling, RichardsonZakiWithWenYu) {
  const double mu = kNu * kRho;
  const double ut = SchillerNaumann{}.terminal_velocity({kD, kRhoP}, {kRho, mu, kG});
  const double re_t = ut * kD / kNu;
  const double n = (4.7 + 0.41 * std::pow(re_t, 0.75)) / (1 + 0.175 * std::pow(re_t, 0.75));  // Rowe (1987)
  const double n_ga = (5.1 + 0.27 * std::pow(re_t, 0.9)) / (1 + 0.1 * std::pow(re_t, 0.9));  // Garside & Al-Dibouni
  std::printf("u_t = %.5g m/s, Re_t = %.3f: n = %.3f (Rowe), %.3f (Garside & Al-Dibouni), %.3f (Richardson-Zaki)\n",
              ut, re_t, n, n_ga, RichardsonZaki::exponent(re_t));
  double worst = 0;
  for (double phi : {0.01, 0.05, 0.1, 0.15, 0.2}) {
    const Settling s = settle(phi, "wen_yu");
    const double eps = 1 - s.phi, rz = ut * std::pow(eps, n);
    const double law = homogeneous_settling(WenYuDrag{}, s.phi);
    const double err = s.u_s / rz - 1;
    worst = std::max(worst, std::abs(err));
    std::printf("wen_yu, phi = %.4f: u_s = %.5g m/s = %.4f u_t; Richardson-Zaki %.4f u_t: error %+.2f %% "
                "(the law's own balance %+.2f %%); velocity fluctuation %.2f u_s; %ld contacts, overlap <= %.1e R\n",
                s.phi, s.u_s, s.u_s / ut, rz / ut, 100 * err, 100 * (law / rz - 1), s.fluctuation, s.contacts, s.overlap);
    EXPECT_NEAR(s.u_s / rz, 1.0, 0.03);
  }
  std::printf("largest error against Richardson-Zaki (Rowe's n): %.2f %%\n", 100 * worst);
}

TEST(HinderedSettling, BeetstraFollowsItsOwnBalance) {
  const double mu = kNu * kRho;
  const double ut = SchillerNaumann{}.terminal_velocity({kD, kRhoP}, {kRho, mu, kG});
  const double re_t = ut * kD / kNu;
  const double n = (4.7 + 0.41 * std::pow(re_t, 0.75)) / (1 + 0.175 * std::pow(re_t, 0.75));
  for (double phi : {0.05, 0.2}) {
    const Settling s = settle(phi, "beetstra");
    const double law = homogeneous_settling(BeetstraDrag{}, s.phi), rz = ut * std::pow(1 - s.phi, n);
    std::printf("beetstra, phi = %.4f: u_s = %.4f u_t, its own balance %.4f u_t (error %+.2f %%), "
                "Richardson-Zaki %.4f u_t\n", s.phi, s.u_s / ut, law / ut, 100 * (s.u_s / law - 1), rz / ut);
    EXPECT_NEAR(s.u_s / law, 1.0, 0.03);
  }
}

}  // namespace
}  // namespace turbid
