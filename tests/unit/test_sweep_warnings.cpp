// `check`'s warnings about a sweep, from the empty structure's linear response: no mode in the
// band, the peak at a band end, an amplitude far beyond small deflection.
#include <gtest/gtest.h>

#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/coupling/coupled_structure.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/study/sweep_warnings.hpp"

namespace pdamp {
namespace {

// A 300 mm steel strip, 20 x 2 mm, clamped at x = 0: first bending mode ~18.6 Hz
// (1.875^2 / (2 pi L^2) sqrt(E I / (rho A))), the second ~117 Hz.
std::vector<std::string> warnings(const std::string& frequencies, double force) {
  const std::string text = R"(
[structure]
kind = "beam"
material = { youngs_modulus = 2.1e11, poisson_ratio = 0.3, density = 7850.0 }
beam = { length = 0.3, elements = 12, section = "rectangle", width = 0.02, height = 0.002 }
modes = { count = 3 }
damping = { ratio = 0.01 }
[[damper]]
cavity = { shape = "box", size = [0.01, 0.01, 0.01], center = [0.28, 0, 0.006] }
particles = { diameter = 0.002, fill_ratio = 0.0 }
[excitation]
kind = "force"
point = [0.15, 0, 0]
amplitude = )" + std::to_string(force) + R"(
[sweep]
frequencies = )" + frequencies + R"(
[[response]]
name = "tip"
point = [0.3, 0, 0]
)";
  const auto c = config::read_case_text(text, "strip.toml");
  Rng rng(c.run.seed);
  std::vector<dem::DamperSetup> setups{dem::make_damper_setup(c.dampers[0], 0, rng)};
  const auto s = coupling::build_coupled_structure(c, setups);
  return study::sweep_warnings(c, s, force);
}

bool has(const std::vector<std::string>& w, const std::string& text) {
  for (const auto& line : w)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

TEST(SweepWarnings, ABandAroundTheFirstModeAtSmallForceIsQuiet) {
  // 1 mN at the middle: the tip's resonant amplitude is 53 um, 0.02 % of the 0.3 m strip.
  EXPECT_TRUE(warnings("[15.0, 17.0, 19.0, 21.0]", 1e-3).empty());
}

TEST(SweepWarnings, NoModeInTheBand) {
  const auto w = warnings("[40.0, 50.0, 60.0]", 1e-3);
  EXPECT_TRUE(has(w, "hold no natural frequency")) << (w.empty() ? "" : w[0]);
  // Between modes 1 and 2 the response falls from 40 Hz on: the peak is at the lower end.
  EXPECT_TRUE(has(w, "peaks at the end of the sweep"));
}

TEST(SweepWarnings, AmplitudeFarBeyondSmallDeflection) {
  // 1 N at the middle: the resonant tip amplitude is 53 mm (check prints it), 18 % of the strip.
  const auto w = warnings("[15.0, 17.0, 19.0, 21.0]", 1.0);
  EXPECT_TRUE(has(w, "far beyond small deflection")) << (w.empty() ? "" : w[0]);
  EXPECT_FALSE(has(w, "hold no natural frequency"));
}

}  // namespace
}  // namespace pdamp
