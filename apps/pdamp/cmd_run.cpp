// `pdamp run case.toml`: run a case and write its results to the output folder.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "commands.hpp"
#include "pdamp/config/case_config.hpp"
#include "pdamp/study/damper_study.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp::cli {

namespace {
struct RunArgs {
  std::string file;
  std::string output;
  int jobs = 0;
  bool quiet = false;
  bool no_plot = false;
  std::vector<std::string> overrides;
};
}  // namespace

int run_frequency_response(const config::CaseConfig& c, const RunArgs& a) {
  study::FrfStudyOptions o;
  o.jobs = a.jobs;
  o.quiet = a.quiet;
  o.plot = !a.no_plot;
  const auto r = study::run_frf_study(c, o);
  if (a.quiet) return 0;
  for (const auto& n : r.notes) fmt::print("{}\n", n);
  if (!r.recording_note.empty()) fmt::print("{}\n", r.recording_note);
  // The settled beds, one line each (order and packing: a poured bed is random, a lattice one not).
  for (const auto& cr : r.cases)
    for (std::size_t k = 0; k < cr.fills.size(); ++k) {
      const dem::FillReport& f = cr.fills[k];
      fmt::print("case {} damper[{}]: {} fill of {} spheres, bed height {:.4g} m, packing fraction {:.3f} below its "
                 "top, {:.3f} inside; Q6 local {:.3f} global {:.3f}{}\n",
                 cr.info.index, k, dem::fill_method_name(f.method), f.count, f.bed_height, f.packing_fraction,
                 f.order.interior_packing_fraction, f.order.local_q6, f.order.global_q6,
                 f.settled ? "" : " (NOT settled within run.settle_time_limit)");
    }
  fmt::print("empty structure: resonance {:.5g} Hz, peak {:.4g} m per unit load, zeta_eq {:.4g}\n",
             r.baseline_peak.frequency, r.baseline_peak.amplitude, r.baseline_peak.damping_ratio);
  // Per case; over several fills each figure is the mean +- the sample standard deviation (K fills).
  const bool seeds = r.fill_seeds > 1;
  auto pm = [&](const study::SampleStatistic& x, const char* f) {
    return seeds ? fmt::format("{} +- {}", fmt::format(fmt::runtime(f), x.mean), fmt::format(fmt::runtime(f), x.sd))
                 : fmt::format(fmt::runtime(f), x.mean);
  };
  if (seeds) fmt::print("each figure over {} fill seeds: mean +- sample standard deviation\n", r.fill_seeds);
  const int wide = seeds ? 22 : 11;
  fmt::print("{:>5} {:<36} {:>9} {:>{}} {:>{}} {:>{}} {:>{}} {:>8}\n", "case", "parameters", "particles", "f_res_Hz", wide,
             "peak_m", wide, "red_dB", wide, "zeta_eq", wide, "settled");
  for (const auto& cs : r.summaries) {
    std::string params;
    for (const auto& [name, v] : cs.info.values) params += fmt::format("{}={:.4g} ", name, v);
    fmt::print("{:>5} {:<36} {:>9.0f} {:>{}} {:>{}} {:>{}} {:>{}} {:>8}\n", cs.info.index, params, cs.particles.mean,
               pm(cs.resonance_frequency, "{:.5g}"), wide, pm(cs.peak_displacement, "{:.4g}"), wide,
               pm(cs.reduction_db, "{:.2f}"), wide, pm(cs.damping_ratio, "{:.4f}"), wide, cs.all_settled ? "yes" : "NO");
  }
  fmt::print("results in {}/ (frf.csv, cases.csv, runs.csv, energy.csv, summary.json, baseline.csv, resolved.toml, "
             "manifest.json) in {:.1f} s\n", c.run.output, r.wall_seconds);
  return 0;
}

// Per drive point; over several fills each figure is the mean +- the sample standard deviation,
// over one fill P and |F1| carry their block-to-block standard error.
static void print_damper_table(const study::DamperStudyResult& r, const config::CaseConfig& c) {
  const std::size_t seeds = r.prepared.size();
  if (seeds > 1) fmt::print("each figure over {} fill seeds: mean +- sample standard deviation\n", seeds);
  fmt::print("{:>12} {:>10} {:>8} {:>24} {:>22} {:>12} {:>12} {:>10} {:>8} {:>7}\n", "amplitude_m", "freq_Hz", "Gamma",
             "P_diss_W", "|F1|_N", "M_eff/M_p", "C_eff_Ns/m", "residual", "settled", "cycles");
  for (std::size_t i = 0; i < r.summary.size(); ++i) {
    const auto& s = r.summary[i];
    const auto& p = r.points[i];  // the first seed's point, for one seed
    const std::string power = seeds > 1 ? fmt::format("{:.5g} +- {:.2g}", s.dissipated_power.mean, s.dissipated_power.sd)
                                        : fmt::format("{:.5g} +- {:.2g}", p.dissipated_power, p.power_standard_error);
    const std::string force = seeds > 1 ? fmt::format("{:.4g} +- {:.2g}", s.force_amplitude.mean, s.force_amplitude.sd)
                                        : fmt::format("{:.4g} +- {:.2g}", p.force_amplitude, p.force_amplitude_standard_error);
    double residual = 0.0, cycles = 0.0;  // the largest over the seeds
    for (std::size_t k = 0; k < seeds; ++k) {
      residual = std::max(residual, std::abs(r.points[k * r.summary.size() + i].balance_residual));
      cycles = std::max(cycles, r.points[k * r.summary.size() + i].cycles);
    }
    fmt::print("{:>12.4g} {:>10.4g} {:>8.3g} {:>24} {:>22} {:>12.4g} {:>12.4g} {:>10.2e} {:>8} {:>7.0f}\n",
               s.drive.amplitude, s.drive.frequency, s.acceleration_ratio, power, force, s.effective_mass_ratio.mean,
               s.effective_damping.mean, residual, s.all_settled ? "yes" : "NO", cycles);
  }
  std::size_t unsettled = 0;
  for (const auto& p : r.points) unsettled += p.settled ? 0 : 1;
  if (unsettled > 0)
    fmt::print("{} of {} runs NOT settled within sweep.max_cycles = {:g} (settled = 0 and relative_change in "
               "damper.csv)\n", unsettled, r.points.size(), c.sweep.max_cycles);
  fmt::print("results in {}/ (damper.csv, damper_summary.csv, summary.json, resolved.toml, manifest.json)\n",
             c.run.output);
}

Action add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a case and write its results to the output folder");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("case", a->file, "Case file (TOML)")->required();
  cmd->add_option("-o,--output", a->output, "Output folder (overrides run.output)");
  cmd->add_option("-j,--jobs", a->jobs, "Worker threads (0 = run.jobs, or all cores)")->check(CLI::Range(0, 4096));
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line");
  cmd->add_flag("--no-plot", a->no_plot, "Do not draw plots");
  cmd->add_option("--set", a->overrides, "Override a key: --set run.seed=2 --set damper[0].particles.count=100");
  return [a] {
    // --output is an override like --set, so that resolved.toml records it.
    std::vector<std::string> overrides = a->overrides;
    if (!a->output.empty()) {
      std::string quoted;
      for (char ch : a->output) quoted += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
      overrides.push_back(fmt::format("run.output=\"{}\"", quoted));
    }
    const config::CaseConfig c = config::read_case_file(a->file, overrides);
    if (c.coupled()) return run_frequency_response(c, *a);
    study::DamperStudyOptions o;
    o.jobs = a->jobs;
    o.quiet = a->quiet;
    o.plot = !a->no_plot;
    const auto r = study::run_damper_study(c, o);
    if (!a->quiet) print_damper_table(r, c);
    return 0;
  };
}

}  // namespace pdamp::cli
