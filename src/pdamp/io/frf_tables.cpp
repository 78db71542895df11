// The tables of a frequency-response study: frf.csv (tidy: one row per run x frequency x
// response point), runs.csv (one row per run: a case on one seed), cases.csv (one row per case:
// over its seeds, run.fill_seeds or study.seed, the ensemble mean of every figure, its sample
// standard deviation <name>_sd_<unit> and the count `seeds`), energy.csv (one row per run x
// frequency), baseline.csv and summary.json (the same names as the tables). Every varied
// parameter is a column; the names carry their units in the one spelling of io/units.hpp.
#include <fmt/format.h>

#include <array>
#include <cmath>

#include "pdamp/io/fill_json.hpp"
#include "pdamp/io/json.hpp"
#include "pdamp/io/table.hpp"
#include "pdamp/io/frf_tables.hpp"
#include "pdamp/io/units.hpp"

namespace pdamp::io {

using namespace study;

namespace {


std::vector<std::string> parameter_columns(const FrfStudyResult& r, bool base) {
  std::vector<std::string> cols = {"case"};
  for (const auto& p : r.parameters) cols.push_back(with_unit(p, parameter_unit(p, base)));
  return cols;
}

std::vector<std::string> parameter_cells(const StudyCase& info) {
  std::vector<std::string> cells = {fmt::format("{}", info.index)};
  for (const auto& [name, v] : info.values) cells.push_back(Table::number(v));
  return cells;
}

// The columns of a run: the case's, then its fill seed.
std::vector<std::string> run_columns(const FrfStudyResult& r, bool base) {
  std::vector<std::string> cols = parameter_columns(r, base);
  cols.emplace_back("fill_seed");
  return cols;
}

std::vector<std::string> run_cells(const CaseResult& cr) {
  std::vector<std::string> cells = parameter_cells(cr.info);
  cells.push_back(fmt::format("{}", cr.fill_seed));
  return cells;
}

// The per-case figures, in column order (runs.csv: the value; cases.csv: mean and sd).
struct CaseFigure {
  const char* column;
  SampleStatistic CaseSummary::*summary;
  double (*run)(const CaseResult&);
  // Its 95 % interval, when it has one: for `name_UNIT` the columns `name_low_UNIT` and
  // `name_high_UNIT` (dimensionless `name`: `name_low`, `name_high`), right after it.
  const char* low = nullptr;
  const char* high = nullptr;
  Interval CaseResult::*run_interval = nullptr;
  Interval CaseSummary::*case_interval = nullptr;
};
constexpr CaseFigure kCaseFigures[] = {
    {"particles", &CaseSummary::particles, [](const CaseResult& r) { return static_cast<double>(r.particles); }},
    {"particle_mass_kg", &CaseSummary::particle_mass, [](const CaseResult& r) { return r.particle_mass; }},
    {"dt_s", &CaseSummary::dt, [](const CaseResult& r) { return r.time_step.dt; }},
    {"resonance_frequency_Hz", &CaseSummary::resonance_frequency, [](const CaseResult& r) { return r.peak.frequency; },
     "resonance_frequency_low_Hz", "resonance_frequency_high_Hz", &CaseResult::frequency_interval,
     &CaseSummary::frequency_interval},
    {"peak_displacement_m", &CaseSummary::peak_displacement, [](const CaseResult& r) { return r.peak.amplitude; },
     "peak_displacement_low_m", "peak_displacement_high_m", &CaseResult::peak_interval, &CaseSummary::peak_interval},
    {"empty_peak_displacement_m", &CaseSummary::reference_peak, [](const CaseResult& r) { return r.reference_peak; }},
    {"exact_empty_peak_displacement_m", &CaseSummary::exact_reference_peak,
     [](const CaseResult& r) { return r.exact_reference_peak; }},
    {"peak_reduction_dB", &CaseSummary::reduction_db, [](const CaseResult& r) { return r.reduction_db; },
     "peak_reduction_low_dB", "peak_reduction_high_dB", &CaseResult::reduction_db_interval,
     &CaseSummary::reduction_db_interval},
    {"peak_reduction_vs_exact_empty_dB", &CaseSummary::reduction_exact_db,
     [](const CaseResult& r) { return r.reduction_exact_db; }, "peak_reduction_vs_exact_empty_low_dB",
     "peak_reduction_vs_exact_empty_high_dB", &CaseResult::reduction_exact_db_interval,
     &CaseSummary::reduction_exact_db_interval},
    {"peak_reduction_percent", &CaseSummary::reduction_percent, [](const CaseResult& r) { return r.reduction_percent; }},
    {"equivalent_damping_ratio", &CaseSummary::damping_ratio, [](const CaseResult& r) { return r.peak.damping_ratio; },
     "equivalent_damping_ratio_low", "equivalent_damping_ratio_high", &CaseResult::damping_ratio_interval,
     &CaseSummary::damping_ratio_interval},
    {"dissipated_power_at_resonance_W", &CaseSummary::power_at_resonance, power_at_resonance},
};

// The units of the FRF columns: displacement and acceleration per unit load, a force (N) or a base
// acceleration (m/s^2, which makes the displacement FRF s^2 and the acceleration FRF a ratio).
std::string frf_displacement_column(bool base) { return base ? "frf_displacement_s2" : "frf_displacement_m_per_N"; }
std::string frf_acceleration_column(bool base) { return base ? "frf_acceleration" : "frf_acceleration_m_per_s2_per_N"; }

}  // namespace

std::string frf_csv(const FrfStudyResult& r, const config::CaseConfig& c) {
  const bool base = c.excitation.kind == config::ExcitationConfig::Kind::Base;
  std::vector<std::string> cols = run_columns(r, base);
  cols.push_back(fmt::format("excitation_amplitude_{}", base ? "m_per_s2" : "N"));
  cols.push_back("frequency_Hz");
  cols.push_back("response");
  for (const char* s : {"displacement_amplitude_m", "displacement_phase_rad", "velocity_amplitude_m_per_s",
                        "velocity_phase_rad", "acceleration_amplitude_m_per_s2", "acceleration_phase_rad",
                        "peak_displacement_m", "rms_displacement_m"})
    cols.push_back(s);
  cols.push_back(frf_displacement_column(base));
  cols.push_back(frf_acceleration_column(base));
  for (const char* s : {"settled", "linear", "cycles", "dt_s", "blocks", "displacement_spread_m", "settle_change",
                        "displacement_standard_error_m", "displacement_amplitude_low_m", "displacement_amplitude_high_m",
                        "refined"})
    cols.push_back(s);
  Table t(cols);
  for (const auto& cr : r.cases)
    for (std::size_t i = 0; i < cr.points.size(); ++i) {
      const FrequencyPointResult& p = cr.points[i];
      for (std::size_t q = 0; q < p.responses.size(); ++q) {
        const auto& m = p.responses[q];
        std::vector<std::string> row = run_cells(cr);
        row.push_back(Table::number(p.amplitude));
        row.push_back(Table::number(p.frequency));
        row.push_back(c.responses.at(q).name);
        for (double v : {m.displacement.amplitude, m.displacement.phase, m.velocity.amplitude, m.velocity.phase,
                         m.acceleration.amplitude, m.acceleration.phase, m.peak_displacement, m.rms_displacement,
                         m.displacement.amplitude / p.amplitude, m.acceleration.amplitude / p.amplitude})
          row.push_back(Table::number(v));
        row.push_back(p.settled ? "1" : "0");
        row.push_back(p.linear ? "1" : "0");
        row.push_back(Table::number(p.cycles));
        row.push_back(Table::number(p.dt));
        row.push_back(fmt::format("{}", p.blocks));
        row.push_back(Table::number(q < p.displacement_spread.size() ? p.displacement_spread[q] : 0.0));
        row.push_back(Table::number(p.settle_change));
        // The standard error of the block means (study/frf_intervals.hpp), and the amplitude's 95 %
        // interval from it: |X| -+ t_{0.975, blocks - 1} u (a linear point: |X| itself).
        const double u = point_standard_error(q < p.displacement_spread.size() ? p.displacement_spread[q] : 0.0,
                                              p.blocks, p.linear);
        const double half = u > 0 ? student_t_975(p.blocks - 1) * u : u;
        row.push_back(Table::number(u));
        row.push_back(Table::number(m.displacement.amplitude - half));
        row.push_back(Table::number(m.displacement.amplitude + half));
        row.push_back(i < cr.refined.size() && cr.refined[i] ? "1" : "0");
        t.add_row(std::move(row));
      }
    }
  return t.csv();
}

namespace {

// A continuation branch's jump (branch_jumps.hpp): the interval that holds it and the amplitudes
// either side in sweep order; NaN (null in summary.json) when the branch does not jump.
constexpr std::array<const char*, 4> kJumpColumns{"jump_low_Hz", "jump_high_Hz", "jump_amplitude_before_m",
                                                  "jump_amplitude_after_m"};

std::array<double, 4> jump_values(const CaseResult& cr) {
  if (!cr.jump) return {NAN, NAN, NAN, NAN};
  return {cr.jump->low(), cr.jump->high(), cr.jump->amplitude_before, cr.jump->amplitude_after};
}

}  // namespace

std::string runs_csv(const FrfStudyResult& r, const config::CaseConfig& c) {
  std::vector<std::string> cols = run_columns(r, c.excitation.kind == config::ExcitationConfig::Kind::Base);
  for (const auto& f : kCaseFigures) {
    cols.emplace_back(f.column);
    if (f.low != nullptr) {
      cols.emplace_back(f.low);
      cols.emplace_back(f.high);
    }
  }
  cols.emplace_back("all_settled");
  cols.emplace_back("refined_points");
  cols.emplace_back("peak_resolved");
  for (const char* name : kJumpColumns) cols.emplace_back(name);
  Table t(cols);
  for (const auto& cr : r.cases) {
    std::vector<std::string> row = run_cells(cr);
    for (const auto& f : kCaseFigures) {
      row.push_back(Table::number(f.run(cr)));
      if (f.low != nullptr) {
        row.push_back(Table::number((cr.*f.run_interval).low));
        row.push_back(Table::number((cr.*f.run_interval).high));
      }
    }
    row.emplace_back(cr.all_settled ? "1" : "0");
    row.push_back(fmt::format("{}", cr.refined_points));
    row.emplace_back(cr.peak_resolved ? "1" : "0");
    for (double v : jump_values(cr)) row.push_back(Table::number(v));
    t.add_row(std::move(row));
  }
  return t.csv();
}

std::string cases_csv(const FrfStudyResult& r, const config::CaseConfig& c) {
  std::vector<std::string> cols = parameter_columns(r, c.excitation.kind == config::ExcitationConfig::Kind::Base);
  cols.emplace_back("seeds");
  for (const auto& f : kCaseFigures) {
    cols.emplace_back(f.column);
    cols.push_back(marked(f.column, "sd"));
    if (f.low != nullptr) {
      cols.emplace_back(f.low);
      cols.emplace_back(f.high);
    }
  }
  cols.emplace_back("all_settled");
  cols.emplace_back("peak_resolved");
  Table t(cols);
  for (const auto& cs : r.summaries) {
    std::vector<std::string> row = parameter_cells(cs.info);
    row.push_back(fmt::format("{}", cs.seeds));
    for (const auto& f : kCaseFigures) {
      row.push_back(Table::number((cs.*f.summary).mean));
      row.push_back(Table::number((cs.*f.summary).sd));
      if (f.low != nullptr) {
        row.push_back(Table::number((cs.*f.case_interval).low));
        row.push_back(Table::number((cs.*f.case_interval).high));
      }
    }
    row.emplace_back(cs.all_settled ? "1" : "0");
    row.emplace_back(cs.peak_resolved ? "1" : "0");
    t.add_row(std::move(row));
  }
  return t.csv();
}

std::string energy_csv(const FrfStudyResult& r, const config::CaseConfig& c) {
  std::vector<std::string> cols = run_columns(r, c.excitation.kind == config::ExcitationConfig::Kind::Base);
  for (const char* s : {"frequency_Hz", "block_time_s", "input_power_W", "structural_damping_power_W",
                        "particle_power_W", "normal_damping_W", "tangential_damping_W", "friction_slip_W",
                        "rolling_W", "particle_particle_W", "particle_wall_W", "exchange_power_W",
                        "balance_residual", "dashpot_power_W", "loss_factor", "damper_loss_factor",
                        "equivalent_viscous_damping_ratio", "damping_mode", "effective_mass_kg",
                        "effective_damping_N_s_per_m"})
    cols.push_back(s);
  Table t(cols);
  for (const auto& cr : r.cases)
    for (const auto& p : cr.points) {
      const PointEnergy& e = p.energy;
      const double inv = e.block_time > 0 ? 1.0 / e.block_time : 0.0;
      const dem::Dissipation m = e.particle_particle + e.particle_wall;
      std::vector<std::string> row = run_cells(cr);
      row.push_back(Table::number(p.frequency));
      for (double v : {e.block_time, e.input_work * inv, e.structural_damping * inv, e.particle_dissipation() * inv,
                       m.normal_damping * inv, m.tangential_damping * inv, m.friction_slip * inv, m.rolling * inv,
                       e.particle_particle.total() * inv, e.particle_wall.total() * inv, e.exchange_work * inv,
                       e.balance_residual, e.dashpot * inv, p.damping.loss_factor, p.damping.damper_loss_factor,
                       p.damping.equivalent_viscous_ratio, static_cast<double>(p.damping.mode + 1),
                       p.damping.effective_mass, p.damping.effective_damping})
        row.push_back(Table::number(v));
      t.add_row(std::move(row));
    }
  return t.csv();
}

std::string baseline_csv(const FrfStudyResult& r, const config::CaseConfig& c) {
  Table b({"frequency_Hz", frf_displacement_column(c.excitation.kind == config::ExcitationConfig::Kind::Base)});
  for (std::size_t i = 0; i < r.baseline_frequencies.size(); ++i)
    b.add_row({Table::number(r.baseline_frequencies[i]), Table::number(r.baseline_amplitude[i])});
  return b.csv();
}

std::string frf_summary_json(const FrfStudyResult& r, const config::CaseConfig& c) {
  JsonWriter j;
  j.begin_object();
  j.value("case_file", c.source_file);
  j.value("kind", "frequency_response");
  j.value("structure", std::string(config::structure_kind_name(c.structure.kind)));
  j.value("excitation", c.excitation.kind == config::ExcitationConfig::Kind::Base ? "base" : "force");
  j.value("sweep_mode", c.sweep.mode == config::SweepConfig::Mode::Independent ? "independent"
                        : c.sweep.mode == config::SweepConfig::Mode::Up       ? "up"
                                                                               : "down");
  j.begin_array("natural_frequencies_Hz");
  for (double f : r.frequencies_hz) j.value("", f);
  j.end_array();
  j.begin_object("empty_structure");
  j.value("resonance_frequency_Hz", r.baseline_peak.frequency);
  j.value(c.excitation.kind == config::ExcitationConfig::Kind::Base ? "peak_frf_displacement_s2"
                                                                     : "peak_frf_displacement_m_per_N",
          r.baseline_peak.amplitude);
  j.value("equivalent_damping_ratio", r.baseline_peak.damping_ratio);
  j.end_object();
  j.begin_array("notes");
  for (const auto& n : r.notes) j.value("", n);
  j.end_array();
  // One run's figures (a case on one fill).
  auto write_run = [&](const CaseResult& cr) {
    j.begin_object();
    j.value("fill_seed", static_cast<long long>(cr.fill_seed));
    j.value("particles", cr.particles);
    j.value("particle_mass_kg", cr.particle_mass);
    j.begin_array("fills");
    for (const auto& f : cr.fills) {
      j.begin_object();
      fill_json(j, f);
      j.end_object();
    }
    j.end_array();
    j.value("resonance_frequency_Hz", cr.peak.frequency);
    j.value("resonance_at_sweep_end", !cr.peak.interior);
    j.value("peak_displacement_m", cr.peak.amplitude);
    j.value("empty_peak_displacement_m", cr.reference_peak);
    j.value("exact_empty_peak_displacement_m", cr.exact_reference_peak);
    j.value("peak_reduction_dB", cr.reduction_db);
    j.value("peak_reduction_vs_exact_empty_dB", cr.reduction_exact_db);
    j.value("peak_reduction_percent", cr.reduction_percent);
    j.value("equivalent_damping_ratio", cr.peak.damping_ratio);
    j.value("half_power_resolved", cr.peak.resolved);
    j.value("all_points_settled", cr.all_settled);
    j.value("refined_points", cr.refined_points);
    j.value("peak_resolved", cr.peak_resolved);
    {
      const auto v = jump_values(cr);
      for (std::size_t i = 0; i < v.size(); ++i) j.value(kJumpColumns[i], v[i]);
    }
    // 95 % intervals (null: none), named as the tables' columns.
    for (const auto& f : kCaseFigures)
      if (f.low != nullptr) {
        j.value(f.low, (cr.*f.run_interval).low);
        j.value(f.high, (cr.*f.run_interval).high);
      }
    if (!cr.points.empty()) {
      const PointEnergy& e = cr.points[cr.resonance_point].energy;
      const double inv = e.block_time > 0 ? 1.0 / e.block_time : 0.0;
      const dem::Dissipation m = e.particle_particle + e.particle_wall;
      j.begin_object("at_resonance");
      j.value("frequency_Hz", cr.points[cr.resonance_point].frequency);
      j.value("input_power_W", e.input_work * inv);
      j.value("structural_damping_power_W", e.structural_damping * inv);
      j.value("particle_dissipated_power_W", e.particle_dissipation() * inv);
      j.begin_object("particle_power_split_W");
      j.value("normal_damping", m.normal_damping * inv);
      j.value("tangential_damping", m.tangential_damping * inv);
      j.value("friction_slip", m.friction_slip * inv);
      j.value("rolling", m.rolling * inv);
      j.value("particle_particle", e.particle_particle.total() * inv);
      j.value("particle_wall", e.particle_wall.total() * inv);
      j.end_object();
      j.value("energy_balance_residual", e.balance_residual);
      j.end_object();
    }
    j.end_object();
  };
  j.begin_array("seeds");
  for (std::size_t k = 0; k < r.fill_seeds && k < r.cases.size(); ++k)
    j.value("", static_cast<long long>(r.cases[k].fill_seed));
  j.end_array();
  // Per case: every figure as the mean over the fills, with its sample standard deviation
  // (<name>_sd, null for one fill) and K; then the runs themselves.
  j.begin_array("cases");
  for (std::size_t q = 0; q < r.summaries.size(); ++q) {
    const CaseSummary& cs = r.summaries[q];
    j.begin_object();
    j.value("case", cs.info.index);
    j.begin_object("parameters");
    for (const auto& [name, v] : cs.info.values) j.value(name, v);
    j.end_object();
    j.value("excitation_amplitude", cs.info.amplitude);
    j.value("seeds", cs.seeds);
    for (const auto& f : kCaseFigures) {
      j.value(f.column, (cs.*f.summary).mean);
      j.value(marked(f.column, "sd"), (cs.*f.summary).sd);
    }
    j.value("all_points_settled", cs.all_settled);
    j.value("peak_resolved", cs.peak_resolved);
    // 95 % intervals of the means over the seeds (null: none), named as the tables' columns.
    for (const auto& f : kCaseFigures)
      if (f.low != nullptr) {
        j.value(f.low, (cs.*f.case_interval).low);
        j.value(f.high, (cs.*f.case_interval).high);
      }
    j.begin_array("runs");
    for (std::size_t k = q * cs.seeds; k < (q + 1) * cs.seeds && k < r.cases.size(); ++k) write_run(r.cases[k]);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.value("wall_time_s", r.wall_seconds);
  j.end_object();
  return j.str();
}

}  // namespace pdamp::io
