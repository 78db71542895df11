#include "pdamp/io/study_output.hpp"

#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/damper_tables.hpp"
#include "pdamp/io/frf_plots.hpp"
#include "pdamp/io/frf_tables.hpp"
#include "pdamp/io/plot.hpp"

namespace pdamp::io {

void write_run_start(const config::CaseConfig& c, const ManifestInfo& m, const std::string& manifest_name) {
  write_file_atomic(c.run.output + "/resolved.toml", c.resolved_toml);
  write_file_atomic(c.run.output + "/" + manifest_name, run_manifest(c, m));
}

void write_frf_results(const config::CaseConfig& c, const study::FrfStudyResult& r, ManifestInfo m, bool plot,
                       bool quiet) {
  const std::string& out = c.run.output;
  write_file_atomic(out + "/resolved.toml", c.resolved_toml);
  write_file_atomic(out + "/frf.csv", frf_csv(r, c));
  write_file_atomic(out + "/energy.csv", energy_csv(r, c));
  write_file_atomic(out + "/cases.csv", cases_csv(r, c));
  write_file_atomic(out + "/runs.csv", runs_csv(r, c));
  write_file_atomic(out + "/summary.json", frf_summary_json(r, c));
  write_file_atomic(out + "/baseline.csv", baseline_csv(r, c));
  m.steps = 0;
  m.particle_steps = 0.0;
  for (const auto& cr : r.cases)
    for (const auto& p : cr.points) {
      m.steps += p.steps;
      m.particle_steps += static_cast<double>(p.steps) * static_cast<double>(cr.particles);
    }
  write_file_atomic(out + "/manifest.json", run_manifest(c, m));
  if (plot && c.output.plot) plot_frf(out, r.parameters, quiet);
}

void write_damper_results(const config::CaseConfig& c, const study::DamperStudyResult& r, ManifestInfo m,
                          bool plot, bool quiet) {
  const std::string& out = c.run.output;
  write_file_atomic(out + "/resolved.toml", c.resolved_toml);
  write_file_atomic(out + "/damper.csv", damper_csv(r.points));
  write_file_atomic(out + "/damper_summary.csv", damper_summary_csv(r.summary));
  write_file_atomic(out + "/summary.json", damper_summary_json(c, r));
  m.steps = 0;
  m.particle_steps = 0.0;
  const std::size_t per_seed = r.prepared.empty() ? 0 : r.points.size() / r.prepared.size();
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    const auto& p = r.points[k];
    const auto steps = static_cast<std::uint64_t>(p.cycles * static_cast<double>(p.steps_per_cycle) + 0.5);
    std::size_t particles = 0;
    if (per_seed > 0)
      for (const auto& f : r.prepared[k / per_seed].fills) particles += f.count;
    m.steps += steps;
    m.particle_steps += static_cast<double>(steps) * static_cast<double>(particles);
  }
  write_file_atomic(out + "/manifest.json", run_manifest(c, m));
  if (plot && c.output.plot) plot_damper(out, quiet);
}

}  // namespace pdamp::io
