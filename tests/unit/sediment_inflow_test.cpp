// [sediment_inflow]: the split of one grain-size distribution into Eulerian classes and a
// Lagrangian inflow injector keeps the inflow's mass flux of every size (issue 25).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/config_reader.hpp"
#include "core/sediment_inflow.hpp"

namespace turbid {
namespace {

// Lower incomplete gamma by its series (independent of the library's quadrature).
double lower_gamma(double s, double x) {
  if (x <= 0) return 0;
  double term = 1 / s, sum = term;
  for (int k = 1; k < 2000 && term > 1e-18 * sum; ++k) sum += term *= x / (s + k);
  return std::pow(x, s) * std::exp(-x) * sum;
}
// int_a^b d^k f(d) dd / d63^k for the Rosin-Rammler number density.
double moment(double d63, double n, int k, double a, double b) {
  return lower_gamma(1 + k / n, std::pow(b / d63, n)) - lower_gamma(1 + k / n, std::pow(a / d63, n));
}

const double kD63 = 80e-6, kN = 2.0, kMin = 2e-6, kMax = 200e-6, kExcess = 0.01, kRhoS = 2650, kRhoW = 998.2;
const double kArea = 0.03 * 0.2, kU = 0.11;

std::string case_text(const std::string& sediment) {
  return R"(
[domain]
length = [1.0, 0.3, 0.2]
[grid]
cells = [16, 8, 2]
[time]
end = 1.0
[boundary]
x_lo = { type = "wall", patch = [{ type = "inflow", y = [0.0, 0.03], velocity = 0.11 }] }
x_hi = { type = "outflow" }
[sediment_inflow]
)" + sediment;
}

TEST(SedimentInflow, RosinRammlerMassFluxPerSizeWhateverTheCut) {
  const double M = kRhoS * kExcess / (kRhoS / kRhoW - 1) * kArea * kU;  // kg/s of all sizes
  const double whole = moment(kD63, kN, 3, kMin, kMax);
  for (double d_cut : {4e-6, 12e-6, 40e-6}) {
    for (int nf : {1, 3}) {
      SCOPED_TRACE("d_cut " + std::to_string(d_cut) + ", fine_classes " + std::to_string(nf));
      char buf[400];
      std::snprintf(buf, sizeof buf,
                    "excess_density = %.17g\ndistribution = \"rosin_rammler\"\nd63 = %.17g\nspread = %.17g\n"
                    "d_min = %.17g\nd_max = %.17g\nd_cut = %.17g\nfine_classes = %d\nparcel_diameter = 2e-3\n",
                    kExcess, kD63, kN, kMin, kMax, d_cut, nf);
      toml::table doc = toml::parse(case_text(buf));
      const Config c = parse_config(doc);
      ASSERT_EQ(int(c.scalars.size()), nf);
      const Patch& p = c.faces[0].patches.at(0);
      // Each class carries the mass of its log-spaced bin of [d_min, d_cut].
      for (int i = 0; i < nf; ++i) {
        const double a = kMin * std::pow(d_cut / kMin, double(i) / nf), b = kMin * std::pow(d_cut / kMin, double(i + 1) / nf);
        const double want = M * moment(kD63, kN, 3, a, b) / whole;
        const double got = kRhoS * p.scalar_values[size_t(i)] * kArea * kU;
        EXPECT_NEAR(got / want, 1.0, 1e-10) << c.scalars[size_t(i)].name;
        // its diameter settles (Stokes) at the bin's mass-weighted mean Stokes velocity
        const double d_eq = kD63 * std::sqrt(moment(kD63, kN, 5, a, b) / moment(kD63, kN, 3, a, b));
        EXPECT_NEAR(c.scalars[size_t(i)].diameter / d_eq, 1.0, 1e-10);
      }
      // The injector's truncated distribution, d^3-weighted, times its mass rate: per coarse bin.
      const toml::table& inj = *doc["particles"]["injection"][0].as_table();
      EXPECT_EQ(inj["mode"].value_or(std::string()), "inflow");
      const double lo = inj["d_min"].value_or(0.0), hi = inj["d_max"].value_or(0.0), rate = inj["mass_rate"].value_or(0.0);
      EXPECT_EQ(lo, d_cut);
      EXPECT_EQ(hi, kMax);
      const double d63 = inj["d63"].value_or(0.0), n = inj["spread"].value_or(0.0);
      const double inj_whole = moment(d63, n, 3, lo, hi);
      double coarse_sum = 0;
      for (int k = 0; k < 7; ++k) {
        const double a = lo * std::pow(hi / lo, k / 7.0), b = lo * std::pow(hi / lo, (k + 1) / 7.0);
        const double got = rate * moment(d63, n, 3, a, b) / inj_whole, want = M * moment(kD63, kN, 3, a, b) / whole;
        EXPECT_NEAR(got / want, 1.0, 1e-10) << "coarse bin " << k;
        coarse_sum += got;
      }
      double fine_sum = 0;
      for (double v : p.scalar_values) fine_sum += kRhoS * v * kArea * kU;
      EXPECT_NEAR((fine_sum + coarse_sum) / M, 1.0, 1e-12);
      // a resolved configuration expands to itself; a changed key in it takes effect
      toml::table again = doc;
      EXPECT_EQ(parse_config(again).scalars.size(), c.scalars.size());
      EXPECT_EQ(to_toml_string(again), to_toml_string(doc));
      again.at_path("sediment_inflow.d_cut").ref<double>() = 30e-6;
      const Config moved = parse_config(again);
      EXPECT_EQ(int(moved.scalars.size()), nf);
      EXPECT_EQ(again["particles"]["injection"].as_array()->size(), 1u);
      EXPECT_EQ(again["particles"]["injection"][0]["d_min"].value_or(0.0), 30e-6);
    }
  }
}

// A Rosin-Rammler by mass (basis = "mass": F is the mass fraction passing): each class carries
// F(b) - F(a) of the whole, settles as the d of its bin's mean Stokes velocity, sqrt(int d^2 dF /
// int dF), and the injector keeps the basis.
TEST(SedimentInflow, RosinRammlerByMass) {
  const double M = kRhoS * kExcess / (kRhoS / kRhoW - 1) * kArea * kU;
  const double d63 = 12e-6, n = 0.7, lo = 1e-6, hi = 200e-6, d_cut = 12e-6;
  auto F = [&](double d) { return 1 - std::exp(-std::pow(d / d63, n)); };
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "excess_density = %.17g\ndistribution = \"rosin_rammler\"\nbasis = \"mass\"\nd63 = %.17g\n"
                "spread = %.17g\nd_min = %.17g\nd_max = %.17g\nfine_classes = 2\nparcel_diameter = 2e-3\n",
                kExcess, d63, n, lo, hi);
  toml::table doc = toml::parse(case_text(buf));
  const Config c = parse_config(doc);
  ASSERT_EQ(c.scalars.size(), 2u);
  const Patch& p = c.faces[0].patches.at(0);
  const double whole = F(hi) - F(lo);
  for (int i = 0; i < 2; ++i) {
    const double a = lo * std::pow(d_cut / lo, i / 2.0), b = lo * std::pow(d_cut / lo, (i + 1) / 2.0);
    EXPECT_NEAR(kRhoS * p.scalar_values[size_t(i)] * kArea * kU / (M * (F(b) - F(a)) / whole), 1.0, 1e-10);
    const double d_eq = d63 * std::sqrt(moment(d63, n, 2, a, b) / moment(d63, n, 0, a, b));
    EXPECT_NEAR(c.scalars[size_t(i)].diameter / d_eq, 1.0, 1e-10);
  }
  // explicit class edges: each class holds its bin's F difference
  toml::table doc2 = toml::parse(case_text(std::string(buf) + "fine_edges = [1e-6, 3e-6, 12e-6]\n"));
  const Config c2 = parse_config(doc2);
  ASSERT_EQ(c2.scalars.size(), 2u);
  const double e2[3] = {1e-6, 3e-6, 12e-6};
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(kRhoS * c2.faces[0].patches.at(0).scalar_values[size_t(i)] * kArea * kU /
                    (M * (F(e2[i + 1]) - F(e2[i])) / whole), 1.0, 1e-10);
  const toml::table& inj = *doc["particles"]["injection"][0].as_table();
  EXPECT_EQ(inj["basis"].value_or(std::string()), "mass");
  EXPECT_NEAR(inj["mass_rate"].value_or(0.0) / (M * (F(hi) - F(d_cut)) / whole), 1.0, 1e-10);
}

// d_cut = "auto": the Stokes diameter whose Rouse number w_s / (0.41 u*) is auto_rouse, u* from
// Blasius' friction factor at the inflow's Re = U h / nu (by hand: 13.44 um for the paper
// channel's inflow, U = 0.11 m/s, h = 0.03 m, auto_rouse = 0.05); the classes end there.
TEST(SedimentInflow, AutomaticCutFromTheRouseNumber) {
  for (double rouse : {0.05, 0.2}) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "excess_density = 0.01\nd63 = 8e-5\nspread = 2.0\nd_min = 2e-6\nd_max = 2e-4\nd_cut = \"auto\"\n"
                  "auto_rouse = %.17g\nfine_classes = 1\n", rouse);
    toml::table doc = toml::parse(case_text(buf));
    const Config c = parse_config(doc);
    const double re = kU * 0.03 / 1e-6, ustar = kU * std::sqrt(0.3164 / std::pow(re, 0.25) / 8);
    const double ws = rouse * 0.41 * ustar, d = std::sqrt(18 * 1e-6 * kRhoW * ws / (9.81 * (kRhoS - kRhoW)));
    const double got = doc["sediment_inflow"]["generated_d_cut"].value_or(0.0);
    EXPECT_NEAR(got / d, 1.0, 1e-9);
    EXPECT_EQ(doc["particles"]["injection"][0]["d_min"].value_or(0.0), got);
    if (rouse == 0.05) {
      EXPECT_NEAR(got, 13.44e-6, 0.01e-6);
    }
    toml::table again = doc;
    parse_config(again);
    EXPECT_EQ(to_toml_string(again), to_toml_string(doc));  // resolves to itself
  }
}

TEST(SedimentInflow, TableSplitsSizesAtTheCut) {
  const std::vector<double> d = {3e-6, 6e-6, 10e-6, 20e-6, 50e-6, 100e-6}, m = {0.1, 0.15, 0.2, 0.25, 0.2, 0.1};
  toml::table doc = toml::parse(case_text(
      "excess_density = 0.01\ndistribution = \"table\"\nsizes = [3e-6, 6e-6, 10e-6, 20e-6, 50e-6, 100e-6]\n"
      "mass_fractions = [0.1, 0.15, 0.2, 0.25, 0.2, 0.1]\nfine_classes = 3\nparcel_diameter = 2e-3\n"));
  const Config c = parse_config(doc);
  const double M = kRhoS * 0.01 / (kRhoS / kRhoW - 1) * kArea * kU;
  ASSERT_EQ(c.scalars.size(), 3u);  // 3, 6, 10 um: one bin each of [3, 12) um
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(kRhoS * c.faces[0].patches[0].scalar_values[i] * kArea * kU / (M * m[i]), 1.0, 1e-10);
    EXPECT_NEAR(c.scalars[i].diameter / d[i], 1.0, 1e-12);
  }
  const toml::array& inj = *doc["particles"]["injection"].as_array();
  ASSERT_EQ(inj.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ((*inj[k].as_table())["diameter"].value_or(0.0), d[3 + k]);
    EXPECT_NEAR((*inj[k].as_table())["mass_rate"].value_or(0.0) / (M * m[3 + k]), 1.0, 1e-10);
  }
}

TEST(SedimentInflow, BadInputNamesTheKey) {
  auto error_of = [](const std::string& s) {
    toml::table doc = toml::parse(case_text(s));
    try {
      parse_config(doc);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("excess_density = 0.01\ndistribution = \"table\"\nsizes = [5e-6, 50e-6]\nmass_fractions = [0.5, 0.4]\n")
                .find("sediment_inflow.mass_fractions"),
            std::string::npos);
  EXPECT_NE(error_of("excess_density = 0.01\nd63 = 8e-5\nspread = 2.0\nd_min = 2e-6\nd_max = 2e-4\nfine_classes = 0\n")
                .find("sediment_inflow.fine_classes"),
            std::string::npos);
  EXPECT_NE(error_of("excess_density = 0.01\nd63 = 8e-5\nspread = 2.0\nd_min = 2e-6\nd_max = 2e-4\nfine_edges = [3e-6, 12e-6]\n")
                .find("sediment_inflow.fine_edges"),
            std::string::npos);
  EXPECT_NE(error_of("excess_density = 0.01\nd63 = 8e-5\nspread = 2.0\nd_min = 2e-6\nd_max = 2e-4\nbasis = \"volume\"\n")
                .find("sediment_inflow.basis"),
            std::string::npos);
  toml::table doc = toml::parse(case_text("excess_density = 0.01\nd63 = 8e-5\nspread = 2.0\nd_min = 2e-6\nd_max = 2e-4\nd_cut = 1e-3\n"));
  const Config c = parse_config(doc);
  ASSERT_FALSE(c.warnings.empty());
  EXPECT_NE(c.warnings[0].find("all the sediment is Eulerian"), std::string::npos);
  EXPECT_FALSE(doc.contains("particles"));
  // a [particles] section without an injector of its own goes with the particles
  toml::table doc2 = toml::parse(case_text("excess_density = 0.01\nd63 = 8e-5\nspread = 2.0\nd_min = 2e-6\nd_max = 2e-4\n"
                                           "d_cut = 1e-3\n[particles]\ncoupling = \"four_way\"\n[[particles.materials]]\n"
                                           "name = \"quartz\"\ndensity = 2650.0\n[diagnostics]\nparticle_bins = [1e-5, 2e-4]\n"));
  const Config c2 = parse_config(doc2);
  EXPECT_FALSE(doc2.contains("particles"));
  EXPECT_TRUE(c2.particle_bins.empty());
  EXPECT_TRUE(std::any_of(c2.warnings.begin(), c2.warnings.end(),
                          [](const std::string& w) { return w.find("so no particles") != std::string::npos; }));
}

}  // namespace
}  // namespace turbid
