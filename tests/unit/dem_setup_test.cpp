// Unit tests of the DEM set-up: size distributions, injection, neighbour search, case input.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "core/config_reader.hpp"
#include "core/config.hpp"
#include "coupling/particles_setup.hpp"
#include "particles/dem_config.hpp"
#include "particles/dem_system.hpp"
#include "solver/simulation.hpp"

namespace turbid {
namespace {

// Rosin-Rammler truncated to [12, 200] um with d63 = 80 um, n = 2: the empirical CDF of 20000
// samples must match the truncated analytic CDF (F(d) - F(dmin)) / (F(dmax) - F(dmin)) within
// the Kolmogorov-Smirnov 99.9 % band 1.95/sqrt(N) = 0.014, and all samples lie in the bounds.
TEST(DemSetup, RosinRammlerMatchesItsCdf) {
  RosinRammlerSize rr = make_rosin_rammler(80e-6, 2.0, 12e-6, 200e-6, false);
  Rng rng(11);
  std::vector<double> d(20000);
  for (auto& x : d) x = rr.sample(rng);
  std::sort(d.begin(), d.end());
  EXPECT_GE(d.front(), 12e-6);
  EXPECT_LE(d.back(), 200e-6);
  const double f0 = rr.cdf(12e-6), f1 = rr.cdf(200e-6);
  double ks = 0;
  for (size_t i = 0; i < d.size(); ++i)
    ks = std::max(ks, std::fabs((rr.cdf(d[i]) - f0) / (f1 - f0) - (i + 0.5) / d.size()));
  EXPECT_LT(ks, 1.95 / std::sqrt(20000.0));
}

// A Rosin-Rammler by mass (basis = "mass", d63 = 12 um, n = 0.7 on [1, 200] um: F is the mass
// fraction passing): 20000 draws of a unit of mass follow F, and 20000 grains follow the number
// CDF, the integral of F'(d) / d^3 (here by the trapezoid rule on 200 000 log-spaced points,
// independent of the library's table), both within the Kolmogorov-Smirnov 99.9 % band 0.014.
TEST(DemSetup, RosinRammlerByMassDrawsMassAndGrains) {
  const double lo = 1e-6, hi = 200e-6;
  const RosinRammlerSize rr = make_rosin_rammler(12e-6, 0.7, lo, hi, true);
  const SizeDistribution dist = rr;
  Rng rng(3);
  const size_t n = 20000;
  std::vector<double> by_mass(n), grains(n);
  for (auto& x : by_mass) x = sample_mass_weighted(dist, rng);
  for (auto& x : grains) x = sample_diameter(dist, rng);
  std::sort(by_mass.begin(), by_mass.end());
  std::sort(grains.begin(), grains.end());
  EXPECT_GE(grains.front(), lo * (1 - 1e-12));
  EXPECT_LE(grains.back(), hi * (1 + 1e-12));
  const double f0 = rr.cdf(lo), f1 = rr.cdf(hi);
  double ks = 0;
  for (size_t i = 0; i < n; ++i) ks = std::max(ks, std::fabs((rr.cdf(by_mass[i]) - f0) / (f1 - f0) - (i + 0.5) / n));
  EXPECT_LT(ks, 1.95 / std::sqrt(double(n)));
  const int m = 200000;
  std::vector<double> ld(m + 1), cum(m + 1, 0.0);
  auto density = [&](double l) {  // dN / d(ln d)
    const double d = std::exp(l), x = std::pow(d / 12e-6, 0.7);
    return 0.7 * x * std::exp(-x) / (d * d * d);
  };
  for (int k = 0; k <= m; ++k) ld[size_t(k)] = std::log(lo) + (std::log(hi) - std::log(lo)) * k / m;
  for (int k = 1; k <= m; ++k)
    cum[size_t(k)] = cum[size_t(k) - 1] + 0.5 * (density(ld[size_t(k) - 1]) + density(ld[size_t(k)])) * (ld[1] - ld[0]);
  ks = 0;
  for (size_t i = 0; i < n; ++i) {
    const double t = (std::log(grains[i]) - ld[0]) / (ld[1] - ld[0]);
    const size_t k = std::min(size_t(t), size_t(m) - 1);
    const double c = (cum[k] + (t - double(k)) * (cum[k + 1] - cum[k])) / cum.back();
    ks = std::max(ks, std::fabs(c - (i + 0.5) / n));
  }
  EXPECT_LT(ks, 1.95 / std::sqrt(double(n)));
  // most grains are fine: the number median lies well below the mass median (12 um x ln2^(1/0.7))
  EXPECT_LT(grains[n / 2], 0.5 * by_mass[n / 2]);
}

// Normal and uniform sizes: sample mean within 4 standard errors of the (truncated) mean.
TEST(DemSetup, NormalAndUniformSizes) {
  Rng rng(5);
  const int n = 20000;
  NormalSize ns{2e-3, 1e-4, 1.5e-3, 2.5e-3};  // truncation at 5 sigma: mean unchanged
  UniformSize us{1e-3, 3e-3};
  double sn = 0, su = 0;
  for (int k = 0; k < n; ++k) {
    sn += ns.sample(rng);
    su += us.sample(rng);
  }
  EXPECT_NEAR(sn / n, 2e-3, 4 * 1e-4 / std::sqrt(n));
  EXPECT_NEAR(su / n, 2e-3, 4 * (2e-3 / std::sqrt(12.0)) / std::sqrt(n));
}

// Same seed, same particles (positions and sizes, bit for bit); another seed differs. No two
// inserted spheres overlap. Parcels of N = 8 have twice the diameter (N^(1/3)).
TEST(DemSetup, InjectionIsReproducibleAndOverlapFree) {
  auto run = [](uint64_t seed, double parcel) {
    DemSettings s;
    s.box_hi = {0.05, 0.05, 0.05};
    DemSystem dem(MPI_COMM_SELF, s);
    InjectorSpec j;
    j.hi = s.box_hi;
    j.count = 300;
    j.size = UniformSize{1e-3, 2e-3};
    j.seed = seed;
    j.parcel = parcel;
    dem.add_injector(j);
    dem.initialize();
    std::vector<double> out;
    const ParticleStore& p = dem.particles();
    std::vector<size_t> order(p.n_local);
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p.id[a] < p.id[b]; });
    for (size_t i : order) out.insert(out.end(), {p.pos[i].x, p.pos[i].y, p.pos[i].z, p.radius[i]});
    for (size_t a = 0; a < p.n_local; ++a)
      for (size_t b = a + 1; b < p.n_local; ++b)
        EXPECT_GE(norm(p.pos[a] - p.pos[b]), p.radius[a] + p.radius[b]);
    return out;
  };
  const auto a = run(1, 1), b = run(1, 1), c = run(2, 1), d = run(1, 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  ASSERT_EQ(a.size(), d.size());
  EXPECT_NEAR(d[3] / a[3], 2.0, 1e-12);
}

// The particle arrays: permute_local and copy move every property of a particle together, and
// bytes_per_particle gives the layout of particle_store.hpp (216 B).
TEST(DemSetup, ParticleStoreMovesWholeParticles) {
  ParticleStore p;
  auto fill = [&p](size_t i) {
    p.omega[i] = {0.1 * i, 1, 2};
    p.force[i] = {1.0 * i, 3, 4};
    p.torque[i] = {2.0 * i, 5, 6};
    p.vel[i] = {3.0 * i, 7, 8};
    p.sgs_velocity[i] = {4.0 * i, 9, 10};
  };
  for (int k = 0; k < 4; ++k) {
    const size_t i = p.add(100 + k, 1e-3 * (k + 1), 2500, {0.01 * k, 0, 0}, {}, 0.5 * k, k, 1.0f + k);
    fill(i);
  }
  auto same_as = [&p](size_t i, int k) {  // slot i holds the particle added k-th
    EXPECT_EQ(p.id[i], 100 + k);
    EXPECT_DOUBLE_EQ(p.radius[i], 1e-3 * (k + 1));
    EXPECT_DOUBLE_EQ(p.inv_mass[i], 1.0 / sphere_mass(1e-3 * (k + 1), 2500));
    EXPECT_DOUBLE_EQ(p.inv_inertia[i], 1.0 / sphere_inertia(1e-3 * (k + 1), 2500));
    EXPECT_DOUBLE_EQ(p.pos[i].x, 0.01 * k);
    EXPECT_DOUBLE_EQ(p.pos_at_build[i].x, 0.01 * k);
    EXPECT_DOUBLE_EQ(p.vel[i].x, 3.0 * k);
    EXPECT_DOUBLE_EQ(p.omega[i].x, 0.1 * k);
    EXPECT_DOUBLE_EQ(p.force[i].x, 1.0 * k);
    EXPECT_DOUBLE_EQ(p.torque[i].x, 2.0 * k);
    EXPECT_DOUBLE_EQ(p.t_inject[i], 0.5 * k);
    EXPECT_EQ(p.material[i], k);
    EXPECT_FLOAT_EQ(p.weight[i], 1.0f + k);
    EXPECT_DOUBLE_EQ(p.sgs_velocity[i].x, 4.0 * k);
  };
  p.permute_local({2, 0, 3, 1});
  same_as(0, 2), same_as(1, 0), same_as(2, 3), same_as(3, 1);
  p.resize(5);
  p.copy(4, 0);
  same_as(4, 2);
  EXPECT_EQ(p.n_total(), 5u);
  EXPECT_EQ(p.bytes_per_particle(), 216u);
}

// Mass-rate injection: 0.01 kg/s for 0.1 s of grains with density 2500 injects 1e-3 kg, within
// one particle's mass (the injector carries its debt between batches).
TEST(DemSetup, MassRateInjection) {
  InjectorSpec j;
  j.hi = {0.1, 0.1, 0.1};
  j.mass_rate = 0.01;
  j.size = FixedSize{1e-3};
  j.density = 2500;
  j.interval = 0.01;
  Injector inj(j);
  size_t n = 0;
  for (int k = 0; k <= 100; ++k) n += inj.due(0.001 * (k - 1), 0.001 * k).size();
  const double m1 = sphere_mass(0.5e-3, 2500);
  EXPECT_NEAR(n * m1, 0.01 * 0.1 + 0.01 * 0.01, m1);  // batches at t = 0, 0.01, ..., 0.1: 11 of them
}

// Equal parcels (parcel_diameter): every parcel has diameter D and weight (D / d)^3, and the real
// particles they stand for follow the size distribution by number: the weighted empirical CDF of
// the real diameters of 20000 parcels matches the truncated Rosin-Rammler CDF within the 99.9 %
// Kolmogorov-Smirnov band of the effective sample size (sum w)^2 / sum w^2 (the weights vary).
// Without the mass weighting of the draws (parcels with d drawn by number) the weighted CDF is
// 0.66 off. A mass rate delivers its mass within one parcel.
TEST(DemSetup, EqualParcelsKeepTheNumberDistribution) {
  InjectorSpec j;
  j.hi = {0.1, 0.1, 0.1};
  const RosinRammlerSize rr = make_rosin_rammler(80e-6, 2.0, 12e-6, 200e-6, false);
  j.size = rr;
  j.parcel_diameter = 1.5e-3;
  j.density = 2650;
  j.count = 20000;
  Injector inj(j);
  const std::vector<Candidate> c = inj.due(0, 0);
  ASSERT_EQ(c.size(), 20000u);
  std::vector<std::pair<double, double>> dw;  // real diameter, weight
  double sw = 0, sw2 = 0;
  for (const Candidate& k : c) {
    EXPECT_DOUBLE_EQ(k.radius, 0.75e-3);
    const double d = 1.5e-3 / std::cbrt(double(k.weight));
    EXPECT_GE(d, 12e-6 * (1 - 1e-6));
    EXPECT_LE(d, 200e-6 * (1 + 1e-6));
    dw.push_back({d, k.weight});
    sw += k.weight;
    sw2 += double(k.weight) * k.weight;
  }
  std::sort(dw.begin(), dw.end());
  const double f0 = rr.cdf(12e-6), f1 = rr.cdf(200e-6);
  double ks = 0, cum = 0;
  for (const auto& [d, w] : dw) {
    const double f = (rr.cdf(d) - f0) / (f1 - f0);
    ks = std::max({ks, std::fabs(f - cum / sw), std::fabs(f - (cum + w) / sw)});
    cum += w;
  }
  const double n_eff = sw * sw / sw2;
  EXPECT_LT(ks, 1.95 / std::sqrt(n_eff)) << "effective sample size " << n_eff;

  InjectorSpec m = j;
  m.count = 0;
  m.mass_rate = 0.01;
  m.interval = 0.01;
  Injector rate(m);
  size_t n = 0;
  for (int k = 0; k <= 100; ++k) n += rate.due(0.001 * (k - 1), 0.001 * k).size();
  const double parcel = sphere_mass(0.75e-3, 2650);
  EXPECT_NEAR(n * parcel, 0.01 * 0.11, parcel);
}

// An inflow injector (a patch on a face, inset) puts each centre one radius inside the face, along
// the velocity, so that no particle starts overlapping the face; a plain patch keeps the centres on
// the patch.
TEST(DemSetup, InflowParticlesStartClearOfTheFace) {
  for (bool inset : {true, false})
    for (double dir : {1.0, -1.0}) {
      InjectorSpec j;
      const double x0 = dir > 0 ? 1e-9 : 0.1 - 1e-9;
      j.lo = {x0, 0.0, 0.0};
      j.hi = {x0, 0.03, 0.05};
      j.velocity = {0.11 * dir, 0, 0};
      j.inset = inset;
      j.size = UniformSize{1e-3, 2e-3};
      Injector inj(j);
      for (int k = 0; k < 20; ++k) {
        const double r = 0.5e-3 + 0.5e-3 * k / 20.0;
        const Vec3 x = inj.random_position(r);
        EXPECT_DOUBLE_EQ(x.x, inset ? x0 + dir * r : x0);
        EXPECT_GE(x.y, r);
        EXPECT_LE(x.z, 0.05 - r);
      }
    }
}

// The particle budget per size bin: a stream of equal parcels (two bins) through a box with an
// open floor: the mass injected per bin is what stays plus what left, to round-off, and what
// left is counted in the bin of the real diameter; particles resting on a wall are in contact,
// falling ones are not.
TEST(DemSetup, SizeBinLedgerAndContacts) {
  DemSettings s;
  s.box_hi = {0.02, 0.04, 0.02};
  s.face_is_wall = {true, true, false, true, true, true};  // open floor
  s.gravity = {0, -9.81, 0};
  s.dt = 2e-5;
  DemSystem dem(MPI_COMM_SELF, s);
  dem.set_size_bins({10e-6, 100e-6, 200e-6});
  InjectorSpec j;
  j.lo = {0.002, 0.03, 0.002};
  j.hi = {0.018, 0.038, 0.018};
  j.size = UniformSize{20e-6, 200e-6};
  j.parcel_diameter = 1e-3;
  j.density = 2650;
  j.number_rate = 2000;
  j.interval = 0.005;
  j.stop = 0.05;
  dem.add_injector(j);
  dem.initialize();
  for (int k = 0; k < 5000; ++k) dem.step(s.dt);
  const auto& in = dem.injected_mass_by_bin();
  const auto& out = dem.removed_mass_by_bin();
  ASSERT_EQ(in.size(), 2u);
  std::vector<double> kept(2, 0.0);
  const ParticleStore& p = dem.particles();
  for (size_t i = 0; i < p.n_local; ++i) kept[size_t(dem.size_bin(i))] += p.mass(i);
  for (size_t b = 0; b < 2; ++b) {
    EXPECT_GT(in[b], 0.0);
    EXPECT_GT(out[b], 0.0) << "bin " << b << ": nothing fell through the open floor";
    EXPECT_NEAR(in[b], kept[b] + out[b], 1e-14 * in[b]);
  }
  EXPECT_NEAR(in[0] + in[1] + 0.0, dem.totals().mass + dem.totals().removed_mass, 1e-13 * (in[0] + in[1]));
  // Contacts: a sphere on a closed floor touches it; one in mid-air does not.
  DemSettings c;
  c.box_hi = {0.02, 0.04, 0.02};
  DemSystem two(MPI_COMM_SELF, c);
  two.add_particle(0.5e-3, 0, {0.01, 0.5e-3 * (1 - 1e-3), 0.01}, {0, 0, 0});
  two.add_particle(0.5e-3, 0, {0.01, 0.02, 0.01}, {0, 0, 0});
  two.initialize();
  const std::vector<uint8_t> touching = two.in_contact();
  ASSERT_EQ(touching.size(), 2u);
  const size_t low = two.particles().pos[0].y < two.particles().pos[1].y ? 0 : 1;
  EXPECT_EQ(touching[low], 1);
  EXPECT_EQ(touching[1 - low], 0);
}

// The Verlet list holds exactly the pairs closer than R_a + R_b + skin (brute force).
TEST(DemSetup, PairListMatchesBruteForce) {
  ParticleStore p;
  Rng rng(9);
  for (int i = 0; i < 500; ++i)
    p.add(i, rng.uniform(0.5e-3, 1e-3), 2500, {rng.uniform(0, 0.02), rng.uniform(0, 0.02), rng.uniform(0, 0.02)}, {}, 0);
  const double skin = 3e-4;
  const CellGrid g = make_cell_grid({0, 0, 0}, {0.02, 0.02, 0.02}, 2e-3 + skin);
  CellBins bins;
  bins.build(g, p, p.n_total());
  PairList list;
  build_pair_list(g, bins, p, skin, list);
  size_t brute = 0;
  for (size_t a = 0; a < p.n_local; ++a)
    for (size_t b = a + 1; b < p.n_local; ++b) brute += norm(p.pos[a] - p.pos[b]) < p.radius[a] + p.radius[b] + skin;
  EXPECT_EQ(list.size(), brute);
  EXPECT_GT(brute, 100u);
  for (size_t a = 0; a < p.n_local; ++a)
    for (uint32_t e = list.offset[a]; e < list.offset[a + 1]; ++e) EXPECT_GT(list.partner[e], a);
}

// A particle-only case: a 2 cm box, no water solved.
toml::table base_case() {
  return toml::parse(R"(
[domain]
length = [0.02, 0.02, 0.02]
[grid]
cells = [4, 2, 4]
[fluid]
solve = false
[time]
end = 0.01
[[particles.injection]]
count = 10
diameter = 2e-3
)");
}

FlowParticles read_case(toml::table& doc) { return read_flow_particles(doc, parse_config(doc)); }

std::string error_of(toml::table doc) {
  try {
    read_case(doc);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Bad input is an error that names the key and the numbers: unknown key, a step above the
// stable limit (with the Rayleigh time in the message), an insertion that cannot fit.
TEST(DemSetup, BadInputIsReported) {
  {
    auto doc = base_case();
    EXPECT_NO_THROW(read_case(doc));
    EXPECT_TRUE(doc["particles"]["contact"]["restitution"].is_number());  // defaults written back
  }
  {
    auto doc = base_case();
    doc["particles"].as_table()->insert("bogus", 1.0);
    EXPECT_NE(error_of(doc).find("bogus"), std::string::npos) << error_of(doc);
  }
  {
    auto doc = base_case();
    doc["particles"].as_table()->insert_or_assign("dt", 1e-3);
    const std::string e = error_of(doc);
    EXPECT_NE(e.find("particles.dt"), std::string::npos) << e;
    EXPECT_NE(e.find("Rayleigh time"), std::string::npos) << e;
  }
  {
    auto doc = base_case();
    (*doc["particles"]["injection"].as_array())[0].as_table()->insert_or_assign("count", 5000);
    FlowParticles c = read_case(doc);
    DemSystem dem(MPI_COMM_SELF, c.dem.settings);
    dem.add_injector(c.dem.injectors[0]);
    try {
      dem.initialize();
      FAIL();
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("of 5000 particles fit"), std::string::npos) << e.what();
    }
  }
}

// A particle-only case (fluid.solve = false) has no water: coupling to it, scalars carried by it,
// a fluid step and a case without particles are refused, naming the key.
TEST(DemSetup, ParticleOnlyCaseRefusesWhatNeedsWater) {
  {
    auto doc = base_case();
    doc["particles"].as_table()->insert("coupling", "one_way");
    EXPECT_NE(error_of(doc).find("key 'particles.coupling'"), std::string::npos) << error_of(doc);
  }
  {
    auto doc = base_case();
    doc["time"].as_table()->insert("dt", 1e-6);
    EXPECT_NE(error_of(doc).find("key 'time.dt'"), std::string::npos) << error_of(doc);
  }
  {
    auto doc = base_case();
    toml::array scalars;
    scalars.push_back(toml::table{{"name", "salt"}, {"excess_density_ratio", 0.01}});
    doc.insert("scalars", scalars);
    EXPECT_NE(error_of(doc).find("key 'fluid.solve'"), std::string::npos) << error_of(doc);
  }
  {
    auto doc = base_case();
    doc.erase("particles");
    EXPECT_NE(error_of(doc).find("key 'fluid.solve'"), std::string::npos) << error_of(doc);
  }
}

// The automatic process grid with particles: a channel whose particles enter through an inflow
// patch on x_lo (the particle channel's set-up) splits the span, so that both ranks share them,
// where the flow's own choice splits x (the cheaper halo) and left every particle on rank 0; with
// particles injected over the whole box the flow's choice stays.
TEST(DemSetup, ProcessGridSharesTheInjection) {
  auto channel = [](const std::string& injection) {
    toml::table doc = toml::parse(R"(
[domain]
length = [1.0, 0.1, 0.1]
[grid]
cells = [64, 8, 8]
[time]
end = 1.0
[les]
model = "none"
[boundary]
x_lo = { type = "wall", patch = [{ type = "inflow", y = [0.0, 0.03], velocity = 0.1 }] }
x_hi = { type = "outflow" }
y_lo = { type = "wall" }
y_hi = { type = "wall" }
z_lo = { type = "wall" }
z_hi = { type = "wall" }
[particles]
coupling = "one_way"
[[particles.injection]]
)" + injection + R"(
number_rate = 100.0
diameter = 1e-3
)");
    const Config c = parse_config(doc);
    const FlowParticles fp = read_flow_particles(doc, c);
    int px = -1, pz = -1, ax = 0, az = 0;
    particle_process_grid(fp, make_grid(c), c, 2, px, pz);
    auto_process_grid(make_grid(c), 2, ax, az);
    return std::array<int, 4>{px, pz, ax, az};
  };
  const auto inflow = channel("mode = \"inflow\"\nface = \"x_lo\"");
  EXPECT_EQ(inflow[2], 2);  // the flow alone splits x
  EXPECT_EQ(inflow[0], 1);
  EXPECT_EQ(inflow[1], 2);
  const auto everywhere = channel("min = [0.0, 0.0, 0.0]\nmax = [1.0, 0.1, 0.1]");
  EXPECT_EQ(everywhere[0], everywhere[2]);
  EXPECT_EQ(everywhere[1], everywhere[3]);
}

}  // namespace
}  // namespace turbid
