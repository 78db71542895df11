// Bed-to-bed statistics: the mean, sample standard deviation and count of a small sample, and the
// per-point (isolated damper) and per-case (frequency response) summaries over fill seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pdamp/io/damper_tables.hpp"
#include "pdamp/study/damper_study.hpp"
#include "pdamp/study/frf_study.hpp"
#include "pdamp/study/sample_statistics.hpp"

namespace pdamp::study {
namespace {

TEST(SampleStatistic, MeanSampleDeviationAndCount) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squared deviations 32, sample variance 32 / 7.
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  const auto s = sample_statistic(x);
  EXPECT_EQ(s.count, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(s.standard_error(), std::sqrt(32.0 / 7.0) / std::sqrt(8.0));
  // Nearly equal values: the two-pass sum keeps the small spread (a one-pass sum of squares
  // would lose it to cancellation at 1e8 relative).
  const std::vector<double> y = {1e8 + 1, 1e8 + 2, 1e8 + 3};
  EXPECT_DOUBLE_EQ(sample_statistic(y).sd, 1.0);
}

TEST(SampleStatistic, OneValueHasNoSpread) {
  const std::vector<double> one = {3.5};
  const auto s = sample_statistic(one);
  EXPECT_EQ(s.count, 1u);
  EXPECT_EQ(s.mean, 3.5);
  EXPECT_TRUE(std::isnan(s.sd));  // undefined, reported as such (null in JSON), not 0
  EXPECT_TRUE(std::isnan(sample_statistic(std::vector<double>{}).mean));
  // A NaN member (an unresolved damping ratio) is not averaged away.
  EXPECT_TRUE(std::isnan(sample_statistic(std::vector<double>{1.0, NAN}).mean));
}

TEST(SampleStatistic, AnglesAcrossPlusMinusPi) {
  // 3.1 and -3.1 rad are 0.083 rad apart across +-pi: the mean is pi (not 0) and the spread small.
  const std::vector<double> a = {3.1, -3.1};
  const auto s = angle_statistic(a);
  EXPECT_NEAR(std::abs(s.mean), M_PI, 1e-12);
  EXPECT_NEAR(s.sd, (2 * M_PI - 6.2) / std::sqrt(2.0), 1e-12);
}

TEST(SeedSummary, IsolatedDamperPointsOverSeeds) {
  // Two seeds x two drive points, seed-major: each point's summary is over its own two runs.
  std::vector<DamperPointResult> pts(4);
  const double power[4] = {1.0, 10.0, 3.0, 14.0};
  for (std::size_t k = 0; k < 4; ++k) {
    pts[k].drive = {1e-4, k % 2 == 0 ? 50.0 : 100.0};
    pts[k].fill_seed = 7 + k / 2;
    pts[k].dissipated_power = power[k];
    pts[k].force_amplitude = 0.5 * power[k];
    pts[k].settled = k != 3;
  }
  const auto s = summarise_over_seeds(pts, 2);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].drive.frequency, 50.0);
  EXPECT_EQ(s[0].seeds, 2u);
  EXPECT_DOUBLE_EQ(s[0].dissipated_power.mean, 2.0);
  EXPECT_DOUBLE_EQ(s[0].dissipated_power.sd, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s[1].dissipated_power.mean, 12.0);
  EXPECT_DOUBLE_EQ(s[1].force_amplitude.mean, 6.0);
  EXPECT_TRUE(s[0].all_settled);
  EXPECT_FALSE(s[1].all_settled);  // one seed's run not settled flags the point
  const std::string csv = io::damper_summary_csv(s);
  EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(0, csv.find("_sd_W") + 5),
            "amplitude_m,frequency_Hz,peak_acceleration_m_per_s2,acceleration_ratio,seeds,dissipated_power_W,"
            "dissipated_power_sd_W");
}

TEST(SeedSummary, FrequencyResponseCasesOverSeeds) {
  // Two cases x three seeds, case-major.
  std::vector<CaseResult> runs(6);
  for (std::size_t k = 0; k < 6; ++k) {
    runs[k].info.index = k / 3;
    runs[k].fill_seed = 1 + k % 3;
    runs[k].particles = 100;
    runs[k].reduction_db = -10.0 - static_cast<double>(k % 3) - 5.0 * static_cast<double>(k / 3);
    runs[k].peak.frequency = 20.0 + 0.1 * static_cast<double>(k);
    FrequencyPointResult p;
    p.energy.block_time = 0.5;
    p.energy.particle_wall.normal_damping = 0.01 * static_cast<double>(k + 1);  // J over the block
    runs[k].points.push_back(p);
    runs[k].all_settled = true;
  }
  const auto s = summarise_cases(runs, 3);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].info.index, 1u);
  EXPECT_EQ(s[0].seeds, 3u);
  EXPECT_DOUBLE_EQ(s[0].reduction_db.mean, -11.0);
  EXPECT_DOUBLE_EQ(s[0].reduction_db.sd, 1.0);
  EXPECT_DOUBLE_EQ(s[1].reduction_db.mean, -16.0);
  EXPECT_DOUBLE_EQ(s[0].particles.mean, 100.0);
  EXPECT_DOUBLE_EQ(s[0].particles.sd, 0.0);
  EXPECT_NEAR(s[1].resonance_frequency.mean, 20.4, 1e-12);
  // Power at resonance: dissipation over the block time, 0.02, 0.04, 0.06 W for case 0.
  EXPECT_NEAR(s[0].power_at_resonance.mean, 0.04, 1e-15);
  EXPECT_NEAR(s[0].power_at_resonance.sd, 0.02, 1e-15);
}

}  // namespace
}  // namespace pdamp::study
