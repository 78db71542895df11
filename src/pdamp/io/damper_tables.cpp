// The tables of an isolated-damper study: damper.csv (one row per fill seed and drive point),
// damper_summary.csv (one row per drive point: mean, sample standard deviation <name>_sd_<unit>
// and the count `seeds` over the fill seeds) and summary.json. The names carry their units in the
// one spelling of io/units.hpp.
#include <fmt/format.h>

#include "pdamp/io/fill_json.hpp"
#include "pdamp/io/json.hpp"
#include "pdamp/io/table.hpp"
#include "pdamp/io/damper_tables.hpp"
#include "pdamp/io/units.hpp"

namespace pdamp::io {

using namespace study;

namespace {

constexpr double kTwoPi = 6.283185307179586;

// The figures averaged over seeds, with their column names.
struct SummaryFigure {
  const char* column;
  SampleStatistic DamperPointSummary::*field;
};
constexpr SummaryFigure kSummaryFigures[] = {
    {"dissipated_power_W", &DamperPointSummary::dissipated_power},
    {"drive_power_W", &DamperPointSummary::drive_power},
    {"force_amplitude_N", &DamperPointSummary::force_amplitude},
    {"force_phase_rad", &DamperPointSummary::force_phase},
    {"effective_mass_kg", &DamperPointSummary::effective_mass},
    {"effective_mass_ratio", &DamperPointSummary::effective_mass_ratio},
    {"effective_damping_N_s_per_m", &DamperPointSummary::effective_damping},
    {"loss_factor", &DamperPointSummary::loss_factor},
};
}  // namespace

std::string damper_csv(const std::vector<DamperPointResult>& points) {
  Table t({"fill_seed", "amplitude_m", "frequency_Hz", "peak_acceleration_m_per_s2", "acceleration_ratio",
           "dissipated_power_W", "dissipated_power_standard_error_W", "drive_power_W", "force_amplitude_N",
           "force_amplitude_standard_error_N", "force_phase_rad", "effective_mass_kg", "effective_mass_ratio",
           "effective_damping_N_s_per_m", "loss_factor", "mean_force_x_N", "mean_force_y_N", "mean_force_z_N",
           "dissipated_normal_damping_J", "dissipated_tangential_damping_J", "dissipated_friction_slip_J",
           "dissipated_rolling_J", "dissipated_particle_particle_J", "dissipated_particle_wall_J",
           "energy_balance_residual", "settled", "cycles", "blocks", "block_cycles", "relative_change",
           "dt_s", "steps_per_cycle"});
  for (const auto& p : points) {
    const dem::Dissipation m = p.dissipation_pp + p.dissipation_pw;
    const double w = kTwoPi * p.drive.frequency;
    t.add_row({fmt::format("{}", p.fill_seed), Table::number(p.drive.amplitude), Table::number(p.drive.frequency),
               Table::number(p.drive.amplitude * w * w), Table::number(p.acceleration_ratio),
               Table::number(p.dissipated_power), Table::number(p.power_standard_error), Table::number(p.drive_power),
               Table::number(p.force_amplitude), Table::number(p.force_amplitude_standard_error),
               Table::number(p.force_phase), Table::number(p.effective_mass), Table::number(p.effective_mass_ratio),
               Table::number(p.effective_damping), Table::number(p.loss_factor), Table::number(p.mean_force.x),
               Table::number(p.mean_force.y), Table::number(p.mean_force.z), Table::number(m.normal_damping),
               Table::number(m.tangential_damping), Table::number(m.friction_slip), Table::number(m.rolling),
               Table::number(p.dissipation_pp.total()), Table::number(p.dissipation_pw.total()),
               Table::number(p.balance_residual), p.settled ? "1" : "0", Table::number(p.cycles),
               fmt::format("{}", p.blocks), Table::number(p.block_cycles), Table::number(p.relative_change),
               Table::number(p.dt), fmt::format("{}", p.steps_per_cycle)});
  }
  return t.csv();
}

std::string damper_summary_csv(const std::vector<DamperPointSummary>& summary) {
  std::vector<std::string> cols = {"amplitude_m", "frequency_Hz", "peak_acceleration_m_per_s2", "acceleration_ratio",
                                   "seeds"};
  for (const auto& f : kSummaryFigures) {
    cols.emplace_back(f.column);
    cols.push_back(marked(f.column, "sd"));
  }
  cols.emplace_back("all_settled");
  Table t(cols);
  for (const auto& s : summary) {
    const double w = kTwoPi * s.drive.frequency;
    std::vector<std::string> row = {Table::number(s.drive.amplitude), Table::number(s.drive.frequency),
                                    Table::number(s.drive.amplitude * w * w), Table::number(s.acceleration_ratio),
                                    fmt::format("{}", s.seeds)};
    for (const auto& f : kSummaryFigures) {
      row.push_back(Table::number((s.*f.field).mean));
      row.push_back(Table::number((s.*f.field).sd));
    }
    row.emplace_back(s.all_settled ? "1" : "0");
    t.add_row(std::move(row));
  }
  return t.csv();
}

std::string damper_summary_json(const config::CaseConfig& c, const DamperStudyResult& r) {
  JsonWriter j;
  j.begin_object();
  j.value("case", c.source_file);
  j.value("kind", "isolated_damper");
  j.begin_object("steady_state");
  j.value("min_cycles", c.sweep.min_cycles);
  j.value("block_cycles", c.sweep.block_cycles);
  j.value("max_cycles", c.sweep.max_cycles);
  j.value("tolerance", c.sweep.tolerance);
  j.end_object();
  j.begin_array("seeds");
  for (const auto& p : r.prepared) j.value("", static_cast<long long>(p.fill_seed));
  j.end_array();
  if (!r.prepared.empty()) {
    const auto& ts = r.prepared.front().time_step;
    j.begin_object("time_step");
    j.value("dt_s", ts.dt);
    j.value("rayleigh_s", ts.rayleigh);
    j.value("contact_duration_s", ts.contact_duration);
    j.value("max_impact_speed_m_per_s", ts.max_impact_speed);
    j.value("limit_s", ts.limit);
    j.value("safe", ts.safe);
    j.end_object();
  }
  j.begin_array("dampers");
  for (const auto& prep : r.prepared)
    for (std::size_t k = 0; k < prep.fills.size(); ++k) {
      const auto& f = prep.fills[k];
      j.begin_object();
      j.value("fill_seed", static_cast<long long>(prep.fill_seed));
      j.value("name", prep.setups[k].name);
      j.value("cavity", prep.setups[k].geometry.describe());
      fill_json(j, f);
      j.end_object();
    }
  j.end_array();
  j.begin_array("points");
  for (const auto& p : r.points) {
    j.begin_object();
    j.value("fill_seed", static_cast<long long>(p.fill_seed));
    j.value("amplitude_m", p.drive.amplitude);
    j.value("frequency_Hz", p.drive.frequency);
    j.value("acceleration_ratio", p.acceleration_ratio);
    j.value("dissipated_power_W", p.dissipated_power);
    j.value("dissipated_power_standard_error_W", p.power_standard_error);
    j.value("drive_power_W", p.drive_power);
    j.value("force_amplitude_N", p.force_amplitude);
    j.value("force_amplitude_standard_error_N", p.force_amplitude_standard_error);
    j.value("force_phase_rad", p.force_phase);
    j.value("effective_mass_kg", p.effective_mass);
    j.value("effective_damping_N_s_per_m", p.effective_damping);
    j.value("loss_factor", p.loss_factor);
    j.value("settled", p.settled);
    j.value("cycles", p.cycles);
    j.value("blocks", p.blocks);
    j.value("block_cycles", p.block_cycles);
    j.value("relative_change", p.relative_change);
    j.begin_object("dissipation_J");
    const dem::Dissipation m = p.dissipation_pp + p.dissipation_pw;
    j.value("normal_damping", m.normal_damping);
    j.value("tangential_damping", m.tangential_damping);
    j.value("friction_slip", m.friction_slip);
    j.value("rolling", m.rolling);
    j.value("particle_particle", p.dissipation_pp.total());
    j.value("particle_wall", p.dissipation_pw.total());
    j.end_object();
    j.value("energy_balance_residual", p.balance_residual);
    j.end_object();
  }
  j.end_array();
  j.begin_array("summary");
  for (const auto& s : r.summary) {
    j.begin_object();
    j.value("amplitude_m", s.drive.amplitude);
    j.value("frequency_Hz", s.drive.frequency);
    j.value("acceleration_ratio", s.acceleration_ratio);
    j.value("seeds", s.seeds);
    for (const auto& f : kSummaryFigures) {
      j.value(f.column, (s.*f.field).mean);
      j.value(marked(f.column, "sd"), (s.*f.field).sd);
    }
    j.value("all_settled", s.all_settled);
    j.end_object();
  }
  j.end_array();
  j.value("wall_time_s", r.wall_seconds);
  j.end_object();
  return j.str();
}

}  // namespace pdamp::io
