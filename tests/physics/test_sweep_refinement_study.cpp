// Refined sweeps report the same peak whatever the requested spacing. An SDOF (f_n = 19.07 Hz
// with the cavity, zeta = 2 %) carries a box holding one 8 mm sphere (2.1 g, 4 % of the moving
// mass) that rattles at about 9 g near resonance: an impact damper, damping the peak by about
// 1.5 dB. The same case is swept at 2.5 Hz and at 0.25 Hz spacing over 15-25 Hz, refinement on
// (the defaults: tolerance 0.005, 24 points). The empty case is the reference known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp {
namespace {

config::CaseConfig impact_damper(int count, bool refine) {
  const std::string text = R"(
[structure]
kind = "sdof"
sdof = { mass = 0.05, stiffness = 789.56835, damping_ratio = 0.02, axis = "z" }
[[damper]]
cavity = { shape = "box", size = [0.012, 0.012, 0.012] }
attachment = { mass = 0.005 }
particles = { diameter = 0.008, youngs_modulus = 2.0e8, count = 1 }
[excitation]
kind = "force"
point = [0, 0, 0]
amplitude = 0.2
[sweep]
start = 15.0
stop = 25.0
count = )" + std::to_string(count) + R"(
refine = )" + (refine ? "true" : "false") + R"(
min_cycles = 10
block_cycles = 4
max_cycles = 60
[[response]]
point = [0, 0, 0]
[study]
count = [0, 1]
[run]
gravity = [0, 0, -9.81]
seed = 3
)";
  return config::read_case_text(text, "impact_damper.toml");
}

study::FrfStudyResult run(int count, bool refine) {
  study::FrfStudyOptions o;
  o.quiet = true;
  o.plot = false;
  const auto c = impact_damper(count, refine);
  return study::run_frf_study(c, o);
}

bool inside(double x, const study::Interval& i) { return x >= i.low && x <= i.high; }

TEST(RefinedSweep, CoarseAndFineSpacingAgreeWithinTheirIntervals) {
  const auto coarse = run(5, true), fine = run(41, true);
  // The empty structure's peak is maximised on its modal FRF: for the SDOF (m = 0.055 kg with the
  // cavity) |X| = F / (2 zeta k sqrt(1 - zeta^2)) at w_n sqrt(1 - 2 zeta^2), whatever the grid.
  // The search narrows to 1e-12 f: 1e-6 leaves six orders of margin.
  const double k = 789.56835, m = 0.055, z = 0.02, F = 0.2;
  const double xr = F / (2 * z * k * std::sqrt(1 - z * z)), fr = std::sqrt(k / m) * std::sqrt(1 - 2 * z * z) / (2 * M_PI);
  for (const auto* r : {&coarse, &fine}) {
    ASSERT_EQ(r->cases.size(), 2u);
    EXPECT_NEAR(r->baseline_peak.amplitude * F / xr, 1.0, 1e-6);
    EXPECT_NEAR(r->baseline_peak.frequency / fr, 1.0, 1e-6);
    EXPECT_NEAR(r->cases[1].exact_reference_peak / xr, 1.0, 1e-6);
    // The empty case (no particle) is the linear model itself: its figures are the exact ones,
    // not its grid's (a parabola through the coarse samples is off by per cent), and it reduces
    // nothing, exactly.
    EXPECT_NEAR(r->cases[0].peak.amplitude / xr, 1.0, 1e-6);
    EXPECT_NEAR(r->cases[0].peak.frequency / fr, 1.0, 1e-6);
    EXPECT_EQ(r->cases[0].reduction_exact_db, 0.0);
    EXPECT_EQ(r->cases[0].reduction_db, 0.0);
  }
  const auto& c = coarse.cases[1];
  const auto& f = fine.cases[1];
  for (const auto* cr : {&c, &f}) {
    // Resolved to the tolerance within the budget, with intervals that say something: the
    // resonance located better than the coarse grid could (half its 2.5 Hz spacing), and the
    // damper's effect resolved as an effect (the reduction's interval excludes 0 dB).
    EXPECT_TRUE(cr->peak_resolved);
    EXPECT_GT(cr->refined_points, 0u);
    EXPECT_LT(cr->frequency_interval.high - cr->frequency_interval.low, 2.5);
    EXPECT_LT(cr->reduction_exact_db_interval.high, 0.0);
    EXPECT_LT(cr->reduction_db_interval.high, 0.0);
  }
  // Each spacing's figure lies within the other's interval.
  EXPECT_TRUE(inside(c.peak.frequency, f.frequency_interval)) << c.peak.frequency;
  EXPECT_TRUE(inside(f.peak.frequency, c.frequency_interval)) << f.peak.frequency;
  EXPECT_TRUE(inside(c.reduction_exact_db, f.reduction_exact_db_interval)) << c.reduction_exact_db;
  EXPECT_TRUE(inside(f.reduction_exact_db, c.reduction_exact_db_interval)) << f.reduction_exact_db;
  EXPECT_TRUE(inside(c.reduction_db, f.reduction_db_interval)) << c.reduction_db;
  EXPECT_TRUE(inside(f.reduction_db, c.reduction_db_interval)) << f.reduction_db;
  // The points are listed in frequency order, the refined ones marked.
  for (std::size_t i = 1; i < c.points.size(); ++i) EXPECT_LT(c.points[i - 1].frequency, c.points[i].frequency);
  std::size_t marked = 0;
  for (char x : c.refined) marked += x ? 1 : 0;
  EXPECT_EQ(marked, c.refined_points);
  EXPECT_EQ(c.points.size(), 5 + c.refined_points);
}

TEST(RefinedSweep, TheCoarseGridAloneDoesNotResolveThePeak) {
  // Without refinement the 2.5 Hz grid misses the damped peak (the highest sample 0.6 Hz off a
  // peak 1 Hz wide at half power): the run says it is not resolved, and its reduction against
  // the exact empty peak falls outside the refined fine sweep's interval.
  const auto coarse = run(5, false), fine = run(41, true);
  const auto& c = coarse.cases[1];
  EXPECT_FALSE(c.peak_resolved);
  EXPECT_EQ(c.refined_points, 0u);
  EXPECT_FALSE(inside(c.reduction_exact_db, fine.cases[1].reduction_exact_db_interval)) << c.reduction_exact_db;
}

}  // namespace
}  // namespace pdamp
