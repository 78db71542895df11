// Parameter studies: the cartesian product of the study lists, the values put into every damper,
// and the exact columns and rows of the tidy tables.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "pdamp/config/case_config.hpp"
#include "pdamp/study/frf_metrics.hpp"
#include "pdamp/io/frf_tables.hpp"
#include "pdamp/study/frf_study.hpp"
#include "pdamp/study/study_cases.hpp"

namespace pdamp::study {
namespace {

const char* kCase = R"(
[structure]
kind = "beam"
beam = { length = 0.3, elements = 10, section = "rectangle", width = 0.02, height = 0.005 }
[[damper]]
cavity = { shape = "box", size = [0.01, 0.01, 0.01], center = [0.28, 0, 0.0075] }
particles = { diameter = 0.002, fill_ratio = 0.5 }
[[damper]]
cavity = { shape = "cylinder", diameter = 0.008, length = 0.01, center = [0.2, 0, 0.0075] }
particles = { diameter = 0.002, count = 10 }
[excitation]
kind = "force"
point = [0.15, 0, 0]
amplitude = [0.2, 0.4]
[sweep]
frequencies = [40.0, 50.0, 60.0]
[[response]]
name = "tip"
point = [0.3, 0, 0]
[[response]]
name = "mid"
point = [0.15, 0, 0]
[study]
fill_ratio = [0.0, 0.3, 0.6]
density = [7800.0, 18000.0]
friction = [0.1, 0.5]
)";

TEST(StudyCases, CartesianProductLastAxisFastest) {
  const auto c = config::read_case_text(kCase, "study.toml");
  EXPECT_EQ(study_parameter_names(c), (std::vector<std::string>{"fill_ratio", "density", "friction", "amplitude"}));
  const auto cases = expand_study(c);
  ASSERT_EQ(cases.size(), 3u * 2u * 2u * 2u);
  std::set<std::vector<double>> seen;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& sc = cases[k];
    EXPECT_EQ(sc.index, k);
    ASSERT_EQ(sc.values.size(), 4u);
    std::vector<double> v;
    for (const auto& [name, value] : sc.values) v.push_back(value);
    seen.insert(v);
    // Values are applied to every damper; a fill ratio replaces a count.
    for (const auto& d : sc.config.dampers) {
      EXPECT_EQ(*d.particles.fill_ratio, v[0]);
      EXPECT_FALSE(d.particles.count.has_value());
      EXPECT_EQ(d.particles.density, v[1]);
      EXPECT_EQ(d.contact.friction, v[2]);
      EXPECT_EQ(d.wall_contact.friction, v[2]);
    }
    EXPECT_EQ(sc.amplitude, v[3]);
    EXPECT_EQ(sc.config.excitation.amplitudes, std::vector<double>{v[3]});
  }
  EXPECT_EQ(seen.size(), cases.size());  // every combination exactly once
  // Mixed radix: the last axis (amplitude) varies fastest, the first (fill ratio) slowest.
  EXPECT_EQ(cases[0].values[3].second, 0.2);
  EXPECT_EQ(cases[1].values[3].second, 0.4);
  EXPECT_EQ(cases[1].values[0].second, 0.0);
  EXPECT_EQ(cases[8].values[0].second, 0.3);
}

TEST(StudyCases, CavityScaleAndCountApplyToEveryDamper) {
  auto c = config::read_case_text(kCase, "study.toml");
  apply_parameter(c, "cavity_scale", 2.0);
  apply_parameter(c, "count", 7);
  EXPECT_EQ(c.dampers[0].cavity.size.x, 0.02);
  EXPECT_EQ(c.dampers[1].cavity.diameter, 0.016);
  EXPECT_EQ(c.dampers[1].cavity.length, 0.02);
  EXPECT_EQ(*c.dampers[0].particles.count, 7);
  EXPECT_FALSE(c.dampers[0].particles.fill_ratio.has_value());
  EXPECT_THROW(apply_parameter(c, "colour", 1.0), std::invalid_argument);
}

TEST(StudyCases, TidyFrfTableHasExactColumnsAndRows) {
  const auto c = config::read_case_text(kCase, "study.toml");
  FrfStudyResult r;
  r.parameters = study_parameter_names(c);
  const auto cases = expand_study(c);
  for (std::size_t k = 0; k < 2; ++k) {
    CaseResult cr;
    cr.info = cases[k];
    cr.fill_seed = 5;
    for (double f : {40.0, 50.0, 60.0}) {
      FrequencyPointResult p;
      p.frequency = f;
      p.amplitude = cr.info.amplitude;
      p.responses.assign(2, {});
      p.responses[0].displacement.amplitude = 1e-3 * f;
      cr.points.push_back(p);
    }
    r.cases.push_back(cr);
  }
  const std::string csv = io::frf_csv(r, c);
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "case,fill_ratio,density_kg_per_m3,friction,amplitude_N,fill_seed,excitation_amplitude_N,frequency_Hz,"
            "response,"
            "displacement_amplitude_m,displacement_phase_rad,velocity_amplitude_m_per_s,velocity_phase_rad,"
            "acceleration_amplitude_m_per_s2,acceleration_phase_rad,peak_displacement_m,rms_displacement_m,"
            "frf_displacement_m_per_N,frf_acceleration_m_per_s2_per_N,settled,linear,cycles,dt_s,blocks,"
            "displacement_spread_m,settle_change");
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u * 3u * 2u);  // cases x frequencies x response points
  EXPECT_EQ(rows[0].substr(0, rows[0].find(",40,")),
            "0,0,7800,0.1,0.2,5,0.2");
  EXPECT_NE(rows[0].find(",tip,"), std::string::npos);
  EXPECT_NE(rows[1].find(",mid,"), std::string::npos);
  // The FRF column (18th) is the amplitude over the load: 0.04 m / 0.2 N.
  std::vector<std::string> cells;
  std::istringstream row(rows[0]);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  ASSERT_EQ(cells.size(), 26u);
  EXPECT_DOUBLE_EQ(std::stod(cells[9]), 0.04);
  EXPECT_DOUBLE_EQ(std::stod(cells[17]), 0.04 / 0.2);
}

TEST(FrfMetrics, HalfPowerDampingOfALinearSdof) {
  // |X| = 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2) sampled finely: the half-power bandwidth gives
  // zeta to O(zeta^2) (here 2.5e-3 relative at zeta = 0.02) plus the interpolation error.
  const double zeta = 0.02;
  std::vector<double> f, a;
  for (int i = 0; i <= 2000; ++i) {
    const double r = 0.8 + 0.4 * i / 2000.0;
    f.push_back(100.0 * r);
    a.push_back(1.0 / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2)));
  }
  const auto m = peak_metrics(f, a);
  ASSERT_TRUE(m.resolved);
  EXPECT_NEAR(m.damping_ratio / zeta, 1.0, 0.005);
  EXPECT_NEAR(m.frequency, 100.0 * std::sqrt(1 - 2 * zeta * zeta), 0.01);
  EXPECT_NEAR(m.amplitude, 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta)), 1e-3);
  EXPECT_NEAR(reduction_db(0.5, 1.0), -6.0206, 1e-4);
  // A sweep that misses one half-power point does not invent a damping ratio.
  std::vector<double> f2(f.begin(), f.begin() + 1001), a2(a.begin(), a.begin() + 1001);
  EXPECT_FALSE(peak_metrics(f2, a2).resolved);
}

}  // namespace
}  // namespace pdamp::study
