// The study runner end to end: independent points and a continuation sweep on an SDOF with a
// small damper; the empty case is the linear response; the writer puts the results in the output
// folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "pdamp/config/case_config.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/study_output.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp {
namespace {

config::CaseConfig sdof_study(const std::string& mode, const std::string& folder) {
  const std::string text = R"(
[structure]
kind = "sdof"
sdof = { mass = 0.5, stiffness = 7895.6835, damping_ratio = 0.02, axis = "z" }
[[damper]]
cavity = { shape = "box", size = [0.012, 0.012, 0.012] }
attachment = { mass = 0.05 }
particles = { diameter = 0.002, youngs_modulus = 2.0e8, count = 60 }
[excitation]
kind = "force"
point = [0, 0, 0]
amplitude = 2.0
[sweep]
frequencies = [17.0, 19.0, 21.0]
mode = ")" + mode + R"("
min_cycles = 4
block_cycles = 2
max_cycles = 10
refine = false  # the requested points alone (refinement: test_sweep_refinement_study.cpp)
[[response]]
point = [0, 0, 0]
[study]
count = [0, 60]
[run]
output = ")" + folder + R"("
)";
  return config::read_case_text(text, "study.toml");
}

TEST(FrfStudy, IndependentAndContinuationSweeps) {
  for (const std::string mode : {"independent", "down"}) {
    const std::string folder = std::string(testing::TempDir()) + "/pdamp_frf_" + mode;
    std::filesystem::remove_all(folder);
    const auto c = sdof_study(mode, folder);
    study::FrfStudyOptions o;
    o.quiet = true;
    o.plot = false;
    const auto r = study::run_frf_study(c, o);
    io::write_frf_results(c, r, {}, false, true);  // the study computes; the writer writes
    ASSERT_EQ(r.cases.size(), 2u);
    // The empty case is the linear response, exactly the modal FRF at each frequency.
    for (const auto& p : r.cases[0].points) {
      EXPECT_TRUE(p.linear);
      const double w = 2 * M_PI * p.frequency, k = 7895.6835, m = 0.55, cd = 2 * 0.02 * std::sqrt(k * m);
      EXPECT_NEAR(p.responses[0].displacement.amplitude * std::hypot(k - m * w * w, cd * w) / 2.0, 1.0, 1e-9);
    }
    EXPECT_NEAR(r.cases[0].reduction_db, 0.0, 1e-9);
    // The empty structure's peak is maximised on its modal FRF, not read off the 2 Hz grid: the
    // SDOF's peak is at w_n sqrt(1 - 2 zeta^2) with |X|/F = 1 / (2 zeta k sqrt(1 - zeta^2)).
    // The search narrows its bracket to 1e-12 f, so 1e-6 leaves six orders of margin; the grid
    // peak (19 Hz, 0.07 Hz off) would miss the amplitude by about 1 %.
    {
      const double k = 7895.6835, m = 0.55, z = 0.02, wn = std::sqrt(k / m);
      const double fr = wn * std::sqrt(1 - 2 * z * z) / (2 * M_PI), xr = 1.0 / (2 * z * k * std::sqrt(1 - z * z));
      const auto& bp = r.baseline_peak;
      EXPECT_TRUE(bp.interior);
      EXPECT_NEAR(bp.frequency / fr, 1.0, 1e-6);
      EXPECT_NEAR(bp.amplitude / xr, 1.0, 1e-6);
      EXPECT_NEAR(r.cases[0].exact_reference_peak / (2.0 * xr), 1.0, 1e-6);
      // Half-power points lie on |X| = X_r / sqrt 2 (to the bisection width); their bandwidth
      // gives zeta to O(zeta^2) = 4e-4 relative, so 1 % separates it from a wrong bracket.
      const auto amp = [&](double f) { const double w = 2 * M_PI * f; return 1.0 / std::hypot(k - m * w * w, 2 * z * std::sqrt(k * m) * w); };
      ASSERT_TRUE(bp.resolved);
      EXPECT_NEAR(amp(bp.half_power_low) * std::sqrt(2.0) / xr, 1.0, 1e-8);
      EXPECT_NEAR(amp(bp.half_power_high) * std::sqrt(2.0) / xr, 1.0, 1e-8);
      EXPECT_NEAR(bp.damping_ratio / z, 1.0, 0.01);
    }
    // The particle case ran in the time domain at every frequency, in sweep order.
    ASSERT_EQ(r.cases[1].points.size(), 3u);
    EXPECT_EQ(r.cases[1].particles, 60u);
    const double first = mode == "down" ? 21.0 : 17.0;
    EXPECT_EQ(r.cases[1].points[0].frequency, first);
    for (const auto& p : r.cases[1].points) {
      EXPECT_FALSE(p.linear);
      EXPECT_GE(p.cycles, 8.0);  // min_cycles + at least two blocks
      EXPECT_GT(p.responses[0].displacement.amplitude, 0.0);
    }
    for (const char* f : {"frf.csv", "cases.csv", "energy.csv", "summary.json", "baseline.csv", "manifest.json",
                          "resolved.toml"})
      EXPECT_TRUE(std::filesystem::exists(folder + "/" + f)) << f;
    // Tidy: a header and one row per case x frequency x response point.
    const std::string frf = io::read_text_file(folder + "/frf.csv");
    EXPECT_EQ(std::count(frf.begin(), frf.end(), '\n'), 1 + 2 * 3 * 1);
    // The empty case's branch is its linear response: every step is what the linear curve
    // explains (excess 0 to rounding), so it never jumps; an independent sweep has no branch.
    EXPECT_FALSE(r.cases[0].jump);
    if (mode == "independent") EXPECT_FALSE(r.cases[1].jump);
    const std::string runs = io::read_text_file(folder + "/runs.csv");
    EXPECT_NE(runs.find("jump_low_Hz,jump_high_Hz,jump_amplitude_before_m,jump_amplitude_after_m"), std::string::npos);
  }
}

TEST(FrfStudy, FillSeedsGiveRunsAndTheirMeanAndSpread) {
  // run.fill_seeds = 2 on the one particle case at one frequency: two runs (seeds 1 and 2) of
  // different beds, the per-run rows tagged with their seed, and the case summary their mean and
  // sample standard deviation (K = 2: mean (a + b) / 2, sd |a - b| / sqrt 2, to round-off).
  const std::string folder = std::string(testing::TempDir()) + "/pdamp_frf_seeds";
  std::filesystem::remove_all(folder);
  auto c = sdof_study("independent", folder);
  c.sweep.frequencies = {19.0};
  c.study.parameters = {{"count", {60.0}}};
  c.run.fill_seeds = 2;
  study::FrfStudyOptions o;
  o.quiet = true;
  o.plot = false;
  const auto r = study::run_frf_study(c, o);
  io::write_frf_results(c, r, {}, false, true);
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_EQ(r.fill_seeds, 2u);
  EXPECT_EQ(r.cases[0].fill_seed, 1u);
  EXPECT_EQ(r.cases[1].fill_seed, 2u);
  EXPECT_EQ(r.cases[0].info.index, r.cases[1].info.index);
  // Two beds: the same sphere count, a different response.
  const double a = r.cases[0].points.at(0).responses.at(0).displacement.amplitude;
  const double b = r.cases[1].points.at(0).responses.at(0).displacement.amplitude;
  EXPECT_NE(a, b);
  ASSERT_EQ(r.summaries.size(), 1u);
  const auto& s = r.summaries[0];
  EXPECT_EQ(s.seeds, 2u);
  EXPECT_NEAR(s.peak_displacement.mean, 0.5 * (r.cases[0].peak.amplitude + r.cases[1].peak.amplitude), 1e-12 * a);
  EXPECT_NEAR(s.peak_displacement.sd, std::abs(r.cases[0].peak.amplitude - r.cases[1].peak.amplitude) / std::sqrt(2.0),
              1e-12 * a);
  // The tables: frf.csv and runs.csv one row per run with its fill_seed, cases.csv one row per case.
  const std::string frf = io::read_text_file(folder + "/frf.csv");
  EXPECT_EQ(std::count(frf.begin(), frf.end(), '\n'), 1 + 2);
  EXPECT_NE(frf.find("count,fill_seed,"), std::string::npos);
  const std::string runs = io::read_text_file(folder + "/runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 2);
  const std::string cases = io::read_text_file(folder + "/cases.csv");
  EXPECT_EQ(std::count(cases.begin(), cases.end(), '\n'), 1 + 1);
  EXPECT_NE(cases.find(",seeds,"), std::string::npos);
  EXPECT_NE(cases.find("peak_displacement_sd_m"), std::string::npos);
}

TEST(FrfStudy, StudySeedRunsEveryCaseOnTheListedSeeds) {
  // study.seed = [5, 2]: each case is run on the fills of seed 5 and seed 2, in that order, and a
  // run is the run a one-seed study with run.seed = 5 (or 2) makes, bit for bit (serial runs
  // are bitwise repeatable and a run depends on its seed alone). Two seeds give two different
  // beds (the test above), so a list that were not honoured would fail one of the comparisons.
  const std::string folder = std::string(testing::TempDir()) + "/pdamp_study_seed";
  std::filesystem::remove_all(folder);
  auto c = sdof_study("independent", folder);
  c.sweep.frequencies = {19.0};
  c.study.parameters = {{"count", {60.0}}};
  c.run.seeds = {5, 2};
  c.run.seed = 5;
  study::FrfStudyOptions o;
  o.quiet = true;
  o.plot = false;
  o.jobs = 1;
  const auto r = study::run_frf_study(c, o);
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_EQ(r.cases[0].fill_seed, 5u);
  EXPECT_EQ(r.cases[1].fill_seed, 2u);
  EXPECT_EQ(r.summaries.at(0).seeds, 2u);
  auto one = c;
  one.run.seeds.clear();
  for (const std::uint64_t seed : {5u, 2u}) {
    one.run.seed = seed;
    const auto single = study::run_frf_study(one, o);
    ASSERT_EQ(single.cases.size(), 1u);
    const auto& ens = r.cases[seed == 5u ? 0 : 1];
    EXPECT_EQ(single.cases[0].fill_seed, seed);
    EXPECT_EQ(single.cases[0].points.at(0).responses.at(0).displacement.amplitude,
              ens.points.at(0).responses.at(0).displacement.amplitude)
        << "seed " << seed;
  }
}

}  // namespace
}  // namespace pdamp
