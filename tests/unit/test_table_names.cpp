// Every table and JSON file pdamp writes names its columns and keys in the one spelling of units
// (io/units.hpp: name_UNIT, no suffix when dimensionless, statistics and bounds before the unit),
// and every number it writes reads back to the same double, bit for bit.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <sstream>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/modal_solver.hpp"
#include "pdamp/io/coupled_recording.hpp"
#include "pdamp/io/damper_tables.hpp"
#include "pdamp/io/drive_point_files.hpp"
#include "pdamp/io/frf_tables.hpp"
#include "pdamp/io/json.hpp"
#include "pdamp/io/mode_files.hpp"
#include "pdamp/io/run_manifest.hpp"
#include "pdamp/io/table.hpp"
#include "pdamp/io/units.hpp"
#include "pdamp/study/damper_study.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp {
namespace {

using namespace study;

std::string case_text(const char* excitation) {
  return fmt::format(R"(
[structure]
kind = "beam"
beam = {{ length = 0.3, elements = 10, section = "rectangle", width = 0.02, height = 0.005 }}
[[damper]]
cavity = {{ shape = "box", size = [0.01, 0.01, 0.01], center = [0.28, 0, 0.0075] }}
particles = {{ diameter = 0.002, fill_ratio = 0.5 }}
[excitation]
{}
amplitude = [0.2, 0.4]
[sweep]
frequencies = [40.0, 50.0]
[[response]]
name = "tip"
point = [0.3, 0, 0]
[study]
fill_ratio = [0.0, 0.6]
density = [7800.0, 18000.0]
seed = [3, 17]
)",
                     excitation);
}

// A result of the case's shape (2 x 2 x 2 cases on the two seeds, two frequencies each).
FrfStudyResult synthetic_result(const config::CaseConfig& c) {
  FrfStudyResult r;
  r.parameters = study_parameter_names(c);
  const auto seeds = fill_seeds(c.run);
  r.fill_seeds = seeds.size();
  for (const auto& info : expand_study(c))
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      CaseResult cr;
      cr.info = info;
      cr.fill_seed = seeds[k];
      cr.seed_index = k;
      for (double f : {40.0, 50.0}) {
        FrequencyPointResult p;
        p.frequency = f;
        p.amplitude = info.amplitude;
        p.responses.assign(1, {});
        p.responses[0].displacement.amplitude = 1e-3 / 3.0 * f;
        cr.points.push_back(p);
      }
      r.cases.push_back(cr);
    }
  r.summaries = summarise_cases(r.cases, r.fill_seeds);
  r.baseline_frequencies = {40.0, 45.0, 50.0};
  r.baseline_amplitude = {1e-3, 2e-3, 1.5e-3};
  return r;
}

std::vector<std::string> csv_header(const std::string& csv) {
  std::vector<std::string> cols;
  std::istringstream line(csv.substr(0, csv.find('\n')));
  for (std::string c; std::getline(line, c, ',');) cols.push_back(c);
  return cols;
}

std::vector<std::string> json_keys(const std::string& json) {
  std::vector<std::string> keys;
  const std::regex key("\"([^\"]+)\": ");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), key); it != std::sregex_iterator(); ++it)
    keys.push_back((*it)[1]);
  return keys;
}

// Every name of one file in the one spelling; returns how many were checked.
std::size_t expect_names(const std::string& file, const std::vector<std::string>& names) {
  for (const auto& n : names) EXPECT_EQ(io::name_problem(n), "") << file << ": " << n;
  return names.size();
}

TEST(UnitSpelling, TheRuleCatchesEveryOtherSpelling) {
  for (const char* good : {"fill_ratio", "density_kg_per_m3", "frequency_Hz", "peak_reduction_dB",
                           "peak_reduction_sd_dB", "resonance_frequency_low_Hz", "loss_factor_high",
                           "effective_damping_N_s_per_m", "frf_acceleration_m_per_s2_per_N", "time_s",
                           "damper0_force_x_N", "effective_inertia_rx_kg_m2", "particle_steps_per_s", "seeds"})
    EXPECT_EQ(io::name_problem(good), "") << good;
  for (const char* bad : {"fill_ratio_1", "frequency_hz", "peak_reduction_db", "peak_reduction_dB_sd",
                          "power_w", "inertia_kgm2", "wall_seconds", "frf_displacement_per_unit_load",
                          "density_kg_m3", "cycles_1", "dt_S"})
    EXPECT_NE(io::name_problem(bad), "") << bad;
  EXPECT_EQ(io::marked("peak_reduction_dB", "sd"), "peak_reduction_sd_dB");
  EXPECT_EQ(io::marked("velocity_amplitude_m_per_s", "low"), "velocity_amplitude_low_m_per_s");
  EXPECT_EQ(io::marked("loss_factor", "high"), "loss_factor_high");
}

TEST(UnitSpelling, EveryHeaderAndKeyOfEveryFile) {
  std::size_t checked = 0;
  for (const char* excitation : {"kind = \"force\"\npoint = [0.15, 0, 0]", "kind = \"base\""}) {
    const auto c = config::read_case_text(case_text(excitation), "names.toml");
    const FrfStudyResult r = synthetic_result(c);
    checked += expect_names("frf.csv", csv_header(io::frf_csv(r, c)));
    checked += expect_names("runs.csv", csv_header(io::runs_csv(r, c)));
    checked += expect_names("cases.csv", csv_header(io::cases_csv(r, c)));
    checked += expect_names("energy.csv", csv_header(io::energy_csv(r, c)));
    checked += expect_names("baseline.csv", csv_header(io::baseline_csv(r, c)));
    checked += expect_names("summary.json", json_keys(io::frf_summary_json(r, c)));
    checked += expect_names("manifest.json", json_keys(io::run_manifest(c, {})));
  }
  // The isolated damper's tables.
  DamperPointResult p;
  p.drive = {1e-3, 50.0};
  DamperStudyResult d;
  d.points = {p, p};
  d.points[1].fill_seed = 2;
  d.summary = summarise_over_seeds(d.points, 2);
  d.prepared.resize(1);
  d.prepared[0].fills.resize(1);
  d.prepared[0].setups.resize(1);
  config::CaseConfig dc;
  checked += expect_names("damper.csv", csv_header(io::damper_csv(d.points)));
  checked += expect_names("damper_summary.csv", csv_header(io::damper_summary_csv(d.summary)));
  checked += expect_names("damper summary.json", json_keys(io::damper_summary_json(dc, d)));
  // A coupled point's time history (two response points, one damper).
  PointRecording rec;
  rec.response_names = {"tip", "mid"};
  HistorySample h;
  h.response.assign(6, 0.0);
  h.wall_force.assign(1, Vec3{});
  rec.history = {h};
  checked += expect_names("history.csv", csv_header(io::history_csv(rec)));
  // A prescribed point's time history.
  const auto folder = std::filesystem::path(testing::TempDir()) / "pdamp_names";
  std::filesystem::remove_all(folder);
  auto files = io::drive_point_files(folder.string(), 0);
  files->history({});
  files->finished();
  std::ifstream in(folder / "history_0.csv");
  std::string header;
  std::getline(in, header);
  checked += expect_names("history_0.csv", csv_header(header));
  // The mode table.
  const fem::Model sdof = fem::build_sdof({});
  fem::ModalOptions o;
  o.count = 1;
  checked += expect_names("modes.csv", csv_header(io::modes_csv(fem::solve_modes(sdof, o), {"bending"})));
  // Not a rule that passes nothing: every file has been read.
  EXPECT_GT(checked, 250u);
}

TEST(NumberFormat, ShortestTextReadsBackBitwise) {
  std::vector<double> values = {0.1, 1.0 / 3.0, -0.0, 0.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                                7800.0, 0.2, 123456789.125, -2.5e-17};
  std::mt19937_64 bits(12345);
  while (values.size() < 20000) {
    const double v = std::bit_cast<double>(bits());
    if (std::isfinite(v)) values.push_back(v);
  }
  io::Table t({"value_m"});
  for (double v : values) t.add_row({io::Table::number(v)});
  const std::string csv = t.csv();
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  for (double v : values) {
    ASSERT_TRUE(std::getline(in, line));
    const double back = std::strtod(line.c_str(), nullptr);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v)) << line;
  }
  // Shortest: 0.1 is "0.1", not "0.10000000000000001"; a whole number has no exponent or point.
  EXPECT_EQ(io::Table::number(0.1), "0.1");
  EXPECT_EQ(io::Table::number(7800.0), "7800");
  // The JSON writer the same.
  io::JsonWriter j;
  j.begin_object();
  for (std::size_t k = 0; k < 1000; ++k) j.value("v", values[k]);
  j.end_object();
  std::size_t k = 0;
  const std::regex number("\"v\": ([^,\n]+)");
  const std::string& s = j.str();
  for (auto it = std::sregex_iterator(s.begin(), s.end(), number); it != std::sregex_iterator(); ++it, ++k)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(std::strtod((*it)[1].str().c_str(), nullptr)),
              std::bit_cast<std::uint64_t>(values[k]));
  EXPECT_EQ(k, 1000u);
}

TEST(StudySeed, AnExplicitListOfSeedsIsTheEnsemble) {
  const auto c = config::read_case_text(case_text("kind = \"force\"\npoint = [0.15, 0, 0]"), "seeds.toml");
  EXPECT_EQ(fill_seeds(c.run), (std::vector<std::uint64_t>{3, 17}));
  EXPECT_EQ(c.run.seed, 3u);
  // Seeds are not a parameter of the cases: 8 cases, each on both seeds.
  EXPECT_EQ(expand_study(c).size(), 8u);
  const FrfStudyResult r = synthetic_result(c);
  ASSERT_EQ(r.cases.size(), 16u);
  EXPECT_EQ(r.cases[1].fill_seed, 17u);
  const std::string runs = io::runs_csv(r, c);
  EXPECT_NE(runs.find("\n0,0,7800,0.2,17,"), std::string::npos);  // case 0 on seed 17
  const std::string cases = io::cases_csv(r, c);
  const auto cols = csv_header(cases);
  EXPECT_EQ(cols[4], "seeds");  // after case, fill_ratio, density, amplitude
  EXPECT_NE(std::find(cols.begin(), cols.end(), "resonance_frequency_sd_Hz"), cols.end());
  EXPECT_NE(cases.find("\n0,0,7800,0.2,2,"), std::string::npos);  // two seeds in case 0's ensemble
  const std::string json = io::frf_summary_json(r, c);
  EXPECT_NE(json.find("\"seeds\": [\n    3,\n    17\n  ]"), std::string::npos) << json.substr(0, 600);
}

TEST(StudySeed, RefusedWithFillSeedsWithRunSeedAndWithRepeats) {
  const std::string base = case_text("kind = \"force\"\npoint = [0.15, 0, 0]");
  auto refused = [&](const std::string& text, const char* what) {
    try {
      config::read_case_text(text, "seeds.toml");
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("study.seed"), std::string::npos) << e.what();
    }
  };
  refused(base + "[run]\nfill_seeds = 3\n", "not both");
  refused(base + "[run]\nseed = 5\n", "run.seed = 5 would not be read");
  std::string twice = base;
  twice.replace(twice.find("seed = [3, 17]"), 14, "seed = [3, 17, 3]");
  refused(twice, "seed 3 is listed twice");
  std::string half = base;
  half.replace(half.find("seed = [3, 17]"), 14, "seed = [3, 1.5]");
  refused(half, "whole numbers");
  // The resolved configuration reads back (run.fill_seeds = 1 and run.seed = 1 are written there).
  const auto c = config::read_case_text(base, "seeds.toml");
  const auto again = config::read_case_text(c.resolved_toml, "resolved.toml");
  EXPECT_EQ(fill_seeds(again.run), (std::vector<std::uint64_t>{3, 17}));
}

}  // namespace
}  // namespace pdamp
