// [[scalars]] sediment-class keys: derived settling velocity and excess density, and the input
// errors of inconsistent settings (each names the key).
#include <gtest/gtest.h>

#include <string>

#include "core/config.hpp"
#include "core/config_reader.hpp"
#include "sediment/settling.hpp"

using namespace turbid;

namespace {
Config parse(const std::string& scalar_block) {
  toml::table doc = toml::parse("[time]\nend = 1.0\n[[scalars]]\nname = \"sed\"\n" + scalar_block);
  return parse_config(doc);
}
std::string error_of(const std::string& scalar_block) {
  try {
    parse(scalar_block);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
const FluidProperties water{998.2, 1e-6 * 998.2, 9.81};  // the defaults of [fluid] and [domain]
}  // namespace

TEST(SedimentConfig, DiameterGivesStokesVelocityAndGrainExcessDensity) {
  const Config c = parse("diameter = 12.0e-6\n");
  const ScalarConfig& s = c.scalars[0];
  EXPECT_EQ(s.settling_law, "stokes");
  // Same formula, same inputs: equal to round-off.
  EXPECT_NEAR(s.settling_velocity / settling_velocity(Stokes{}, {12e-6, 2650.0}, water), 1.0, 1e-14);
  EXPECT_NEAR(s.excess_density_ratio, 2650.0 / 998.2 - 1.0, 1e-14);
  EXPECT_TRUE(s.solid);
  EXPECT_EQ(s.hindered_exponent, 0.0);
}

TEST(SedimentConfig, LawsAndHinderingAreSelectable) {
  const Config sn = parse("diameter = 100.0e-6\nsettling_law = \"schiller_naumann\"\nhindered = true\n");
  EXPECT_NEAR(sn.scalars[0].settling_velocity / settling_velocity(SchillerNaumann{}, {100e-6, 2650.0}, water), 1.0,
              1e-14);
  // Re_p = w d / nu ~ 0.6 for 100 um quartz: the 0.2 < Re_p <= 1 branch, n = 4.35 Re_p^-0.03.
  const double re = sn.scalars[0].settling_velocity * 100e-6 / 1e-6;
  EXPECT_NEAR(sn.scalars[0].hindered_exponent, RichardsonZaki::exponent(re), 1e-14);
  const Config fc = parse("diameter = 0.2e-3\nsettling_law = \"ferguson_church\"\nferguson_church_c2 = 0.4\n");
  EXPECT_NEAR(fc.scalars[0].settling_velocity /
                  settling_velocity(FergusonChurch::smooth_spheres(), {0.2e-3, 2650.0}, water),
              1.0, 1e-14);
  // The old keys keep working: a plain scalar with a constant settling velocity.
  const Config old = parse("settling_velocity = 1e-4\nexcess_density_ratio = 0.02\n");
  EXPECT_EQ(old.scalars[0].settling_velocity, 1e-4);
  EXPECT_EQ(old.scalars[0].excess_density_ratio, 0.02);
  EXPECT_TRUE(old.scalars[0].solid);
  const Config salt = parse("excess_density_ratio = 0.02\n");
  EXPECT_FALSE(salt.scalars[0].solid);
}

TEST(SedimentConfig, InconsistentSettingsNameTheKey) {
  EXPECT_NE(error_of("settling_law = \"stokes\"\n").find("scalars[0].settling_law"), std::string::npos);
  EXPECT_NE(error_of("diameter = 1e-5\nsettling_velocity = 1e-4\n").find("scalars[0].settling_velocity"),
            std::string::npos);
  EXPECT_NE(error_of("settling_velocity = 1e-4\nerosion = true\n").find("scalars[0].erosion"), std::string::npos);
  EXPECT_NE(error_of("hindered = true\n").find("scalars[0].hindered"), std::string::npos);
  EXPECT_NE(error_of("diameter = 1e-5\nsettling_law = \"newton\"\n").find("scalars[0].settling_law"), std::string::npos);
}

// The settling laws see the case's fluid (issue 29, item 16): mu = fluid.viscosity x fluid.density,
// not a fixed water viscosity. Stokes's speed is g d^2 (rho_p - rho) / (18 mu): at twice the
// kinematic viscosity and a denser fluid, the hand value to round-off.
TEST(SedimentConfig, SettlingUsesTheCaseFluid) {
  toml::table doc = toml::parse(
      "[time]\nend = 1.0\n[fluid]\nviscosity = 2.0e-6\ndensity = 1020.0\n[[scalars]]\nname = \"sed\"\n"
      "diameter = 12.0e-6\n");
  const Config c = parse_config(doc);
  const double hand = 9.81 * 12e-6 * 12e-6 * (2650.0 - 1020.0) / (18.0 * 2.0e-6 * 1020.0);
  EXPECT_NEAR(c.scalars[0].settling_velocity / hand, 1.0, 1e-14);
  // The law's range: Stokes beyond Re_p = 1 is accepted with a warning naming the key.
  EXPECT_TRUE(c.warnings.empty());
  toml::table big = toml::parse("[time]\nend = 1.0\n[[scalars]]\nname = \"sed\"\ndiameter = 1.0e-3\n");
  const Config b = parse_config(big);
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_NE(b.warnings[0].find("key 'scalars[0].diameter'"), std::string::npos) << b.warnings[0];
}
