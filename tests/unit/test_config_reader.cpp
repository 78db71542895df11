// The case reader: defaults from the schema, and one clear error line for every kind of bad input.
#include <gtest/gtest.h>

#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"

namespace {

const char* kGood = R"(
[structure]
kind = "prescribed"
motion = { direction = [0, 0, 1], amplitude = 1.0e-4, frequency = [50.0, 100.0] }
[[damper]]
cavity = { shape = "box", size = [0.02, 0.02, 0.02], center = [0, 0, 0] }
particles = { diameter = 0.002, density = 7800.0, youngs_modulus = 2.0e8, poisson_ratio = 0.3, count = 730 }
contact = { restitution = 0.6, friction = 0.3, rolling_friction = 0.0 }
wall_contact = { restitution = 0.6, friction = 0.3 }
[run]
seed = 7
)";

std::string error_of(const std::string& text) {
  try {
    (void)pdamp::config::read_case_text(text, "case.toml");
  } catch (const pdamp::InputError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

TEST(ConfigReader, ReadsValuesAndDefaults) {
  const auto c = pdamp::config::read_case_text(kGood, "case.toml");
  ASSERT_EQ(c.dampers.size(), 1u);
  EXPECT_EQ(c.structure.prescribed.frequencies, (std::vector<double>{50.0, 100.0}));
  EXPECT_EQ(c.structure.prescribed.amplitudes, (std::vector<double>{1.0e-4}));
  EXPECT_EQ(*c.dampers[0].particles.count, 730);
  EXPECT_DOUBLE_EQ(c.dampers[0].particles.youngs_modulus, 2.0e8);
  EXPECT_DOUBLE_EQ(c.dampers[0].wall_contact.rolling_friction, 0.0);  // default
  EXPECT_DOUBLE_EQ(c.run.dt_fraction, 0.2);                           // default
  EXPECT_EQ(c.run.seed, 7u);
  EXPECT_DOUBLE_EQ(c.run.gravity.z, -9.81);
  // The resolved config carries defaults too.
  EXPECT_NE(c.resolved_toml.find("dt_fraction = 0.2"), std::string::npos) << c.resolved_toml;
  EXPECT_NE(c.resolved_toml.find("packing_fraction"), std::string::npos);
}

TEST(ConfigReader, MalformedTomlNamesFileAndLine) {
  const auto e = error_of(replace(kGood, "seed = 7", "seed = = 7"));
  EXPECT_NE(e.find("case.toml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed TOML"), std::string::npos) << e;
}

TEST(ConfigReader, UnknownKeySuggestsTheNearestOne) {
  const auto e = error_of(replace(kGood, "seed = 7", "sede = 7"));
  EXPECT_NE(e.find("unknown key 'run.sede'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'seed'"), std::string::npos) << e;
}

TEST(ConfigReader, NegativeDiameterIsOutOfRange) {
  const auto e = error_of(replace(kGood, "diameter = 0.002", "diameter = -0.002"));
  EXPECT_NE(e.find("damper[0].particles.diameter"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  EXPECT_NE(e.find("(0, 1] m"), std::string::npos) << e;
}

TEST(ConfigReader, ZeroDensityIsOutOfRange) {
  const auto e = error_of(replace(kGood, "density = 7800.0", "density = 0.0"));
  EXPECT_NE(e.find("particles.density"), std::string::npos) << e;
  EXPECT_NE(e.find("[1, 100000] kg/m^3"), std::string::npos) << e;
}

TEST(ConfigReader, WrongTypeIsReported) {
  const auto e = error_of(replace(kGood, "seed = 7", "seed = \"seven\""));
  EXPECT_NE(e.find("run.seed: expected an integer"), std::string::npos) << e;
}

TEST(ConfigReader, CountAndFillRatioAreExclusive) {
  const auto e = error_of(replace(kGood, "count = 730", "count = 730, fill_ratio = 0.5"));
  EXPECT_NE(e.find("exactly one of"), std::string::npos) << e;
}

TEST(ConfigReader, MissingRequiredKey) {
  const auto e = error_of(replace(kGood, "diameter = 0.002, ", ""));
  EXPECT_NE(e.find("particles.diameter: required key is missing"), std::string::npos) << e;
}

TEST(ConfigReader, BadChoice) {
  const auto e = error_of(replace(kGood, "shape = \"box\"", "shape = \"sphere\""));
  EXPECT_NE(e.find("'sphere' is not allowed; allowed: box | cylinder"), std::string::npos) << e;
}

}  // namespace
