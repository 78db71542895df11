// `pdamp run case.toml`: run a case into its output folder (resuming what a killed or stopped
// run of the same case finished), and `pdamp merge DIR...`: the tables of a study run in shards.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "commands.hpp"
#include "mpi_session.hpp"
#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/coupled_recording.hpp"
#include "pdamp/io/drive_point_files.hpp"
#include "pdamp/io/study_output.hpp"
#include "pdamp/study/damper_study.hpp"
#include "pdamp/study/frf_study.hpp"
#include "signals.hpp"
#include "study_runner.hpp"

namespace pdamp::cli {

namespace {
struct RunArgs {
  std::string file;
  std::string output;
  int jobs = 0;
  bool quiet = false;
  bool no_plot = false;
  bool verbose = false;
  bool fresh = false;
  bool restart = false;
  std::string shard;
  std::vector<std::string> overrides;
  std::vector<std::string> argv;  // as given, for the "how to resume" line
};

void print_frequency_response(const study::FrfStudyResult& r, const config::CaseConfig& c) {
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
  std::size_t unresolved = 0, refined = 0;
  for (const auto& cr : r.cases) {
    unresolved += cr.peak_resolved ? 0 : 1;
    refined += cr.refined_points;
  }
  if (c.sweep.refine && c.sweep.mode == config::SweepConfig::Mode::Independent)
    fmt::print("refinement added {} point(s); {} of {} runs resolve their peak to sweep.refine_tolerance = {:g}{}\n",
               refined, r.cases.size() - unresolved, r.cases.size(), c.sweep.refine_tolerance,
               unresolved > 0 ? " (peak_resolved = 0 in runs.csv: raise sweep.refine_points or refine the grid)" : "");
  if (c.sweep.refine && c.sweep.mode != config::SweepConfig::Mode::Independent)
    fmt::print("refinement along the branch added {} point(s) (bisecting each run's jump to sweep.refine_tolerance = "
               "{:g}, at most sweep.refine_points = {} per run)\n",
               refined, c.sweep.refine_tolerance, c.sweep.refine_points);
  if (c.sweep.mode != config::SweepConfig::Mode::Independent) {
    // A continuation branch's jump (branch_jumps.hpp): where the response changes by more than
    // the linear resonance explains.
    for (const auto& cr : r.cases)
      if (cr.jump)
        fmt::print("case {} fill seed {}: the branch jumps between {:.6g} and {:.6g} Hz, amplitude {:.4g} -> {:.4g} m\n",
                   cr.info.index, cr.fill_seed, cr.jump->low(), cr.jump->high(), cr.jump->amplitude_before,
                   cr.jump->amplitude_after);
      else
        fmt::print("case {} fill seed {}: the branch does not jump (no step beyond {:g} x the linear change)\n",
                   cr.info.index, cr.fill_seed, study::kJumpRatio);
  }
  fmt::print("95 % intervals of each figure: <name>_low_<unit>, <name>_high_<unit> in runs.csv and cases.csv\n");
  fmt::print("results in {}/ (frf.csv, cases.csv, runs.csv, energy.csv, summary.json, baseline.csv, resolved.toml, "
             "manifest.json) in {:.1f} s\n", c.run.output, r.wall_seconds);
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

class FrfDriver : public StudyDriver {
 public:
  FrfDriver(const config::CaseConfig& c, const RunOptions& o) : c_(c), o_(o), study_(c, options(c, o)) {}
  study::PointStudy& study() override { return study_; }
  int jobs() const override { return study_.jobs(); }
  void write_results(const io::ManifestInfo& m) override {
    const auto r = study_.finish(m.wall_seconds);
    io::write_frf_results(c_, r, m, o_.plot, o_.quiet);
    if (!o_.quiet) print_frequency_response(r, c_);
  }

 private:
  static study::FrfStudyOptions options(const config::CaseConfig& c, const RunOptions& o) {
    study::FrfStudyOptions f;
    f.jobs = o.jobs;
    f.quiet = o.quiet;
    f.plot = o.plot;
    // The recorded point's files, written by the worker that ran it (under MPI: on its rank).
    const std::string folder = c.run.output;
    f.on_recording = [folder](const study::PointRecording& r) {
      if (!r.empty()) io::write_recording(folder, r);
    };
    return f;
  }
  const config::CaseConfig& c_;
  RunOptions o_;
  study::FrfStudy study_;
};

class DamperDriver : public StudyDriver {
 public:
  DamperDriver(const config::CaseConfig& c, const RunOptions& o) : c_(c), o_(o), study_(c, options(c, o)) {
    if (!o.quiet) std::fputs(study::describe_prepared(c, study_.prepared()).c_str(), stderr);
  }
  study::PointStudy& study() override { return study_; }
  int jobs() const override { return study_.jobs(); }
  void write_results(const io::ManifestInfo& m) override {
    const auto r = study_.finish(m.wall_seconds);
    io::write_damper_results(c_, r, m, o_.plot, o_.quiet);
    if (!o_.quiet) print_damper_table(r, c_);
  }

 private:
  static study::DamperStudyOptions options(const config::CaseConfig& c, const RunOptions& o) {
    study::DamperStudyOptions d;
    d.jobs = o.jobs;
    d.quiet = o.quiet;
    d.plot = o.plot;
    if (c.output.time_history || c.output.vtk_every > 0) {
      const std::string folder = c.run.output;
      d.observer = [folder](std::size_t point) { return io::drive_point_files(folder, point); };
    }
    return d;
  }
  const config::CaseConfig& c_;
  RunOptions o_;
  study::DamperStudy study_;
};

// "i/n" with 1 <= i <= n.
void parse_shard(const std::string& s, RunOptions& o) {
  const auto slash = s.find('/');
  auto number = [&](std::string_view v, std::size_t& out) {
    const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    return ec == std::errc() && p == v.data() + v.size() && !v.empty();
  };
  std::size_t i = 0, n = 0;
  if (slash == std::string::npos || !number(std::string_view(s).substr(0, slash), i) ||
      !number(std::string_view(s).substr(slash + 1), n) || n < 1 || n > 100000 || i < 1 || i > n)
    throw InputError(fmt::format("--shard: '{}' is not a shard; allowed: i/n with 1 <= i <= n <= 100000 (e.g. 2/8)",
                                 s.substr(0, 40)));
  o.shard = i;
  o.shards = n;
}

std::string quote_toml(const std::string& s) {
  std::string quoted;
  for (char ch : s) quoted += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  return quoted;
}

}  // namespace

std::unique_ptr<StudyDriver> make_driver(const config::CaseConfig& c, const RunOptions& o) {
  if (c.coupled()) return std::make_unique<FrfDriver>(c, o);
  return std::make_unique<DamperDriver>(c, o);
}

Action add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a case and write its results to the output folder (a rerun resumes)");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("case", a->file, "Case file (TOML)")->required();
  cmd->add_option("-o,--output", a->output, "Output folder (overrides run.output)");
  cmd->add_option("-j,--jobs", a->jobs, "Worker threads (0 = run.jobs, or all cores)")->check(CLI::Range(0, 4096));
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line");
  cmd->add_flag("-v,--verbose", a->verbose, "One line per finished point (on standard output)");
  cmd->add_flag("--no-plot", a->no_plot, "Do not draw plots");
  auto* fresh = cmd->add_flag("--fresh", a->fresh,
                              "Start over: move the folder's earlier results to previous.<n> instead of resuming");
  cmd->add_flag("--restart", a->restart,
                "The case changed: move the earlier results aside but keep the finished points whose inputs "
                "(case parameters, fill seed, frequency, amplitude) are unchanged")
      ->excludes(fresh);
  cmd->add_option("--shard", a->shard, "Run shard i of n (i/n) of the study's points; then `pdamp merge`");
  cmd->add_option("--set", a->overrides, "Override a key: --set run.seed=2 --set damper[0].particles.count=100");
  return [a] {
    // --output is an override like --set, so that resolved.toml records it.
    std::vector<std::string> overrides = a->overrides;
    if (!a->output.empty()) overrides.push_back(fmt::format("run.output=\"{}\"", quote_toml(a->output)));
    RunOptions o;
    o.start = a->fresh ? RunOptions::Start::Fresh : a->restart ? RunOptions::Start::Restart : RunOptions::Start::Resume;
    if (!a->shard.empty()) parse_shard(a->shard, o);
    if (o.shards > 0 && o.start != RunOptions::Start::Resume)
      throw InputError("--shard: --fresh and --restart would move the other shards' results aside too; start the "
                       "shards in a new folder instead");
    o.jobs = a->jobs;
    o.quiet = a->quiet;
    o.verbose = a->verbose;
    o.plot = !a->no_plot;
    o.command_line = "pdamp run " + a->file;
    if (!a->output.empty()) o.command_line += " --output " + a->output;
    if (!a->shard.empty()) o.command_line += " --shard " + a->shard;
    if (!a->overrides.empty()) o.command_line += " --set ...(the same settings)";
    const MpiSession mpi;
    if (mpi.size() > 1 && o.shards > 0)
      throw InputError("--shard: a shard runs as one process; under mpirun the ranks share the points already");
    const config::CaseConfig c = config::read_case_file(a->file, overrides);
    o.case_path = a->file;
    o.case_text = io::read_text_file(a->file);
    o.overrides = a->overrides;
    const std::atomic<int>& stop = install_stop_handlers();
    if (mpi.rank() > 0) {
      RunOptions worker = o;
      worker.quiet = true;
      std::unique_ptr<StudyDriver> driver;
      try {
        driver = make_driver(c, worker);
      } catch (...) {
        mpi_work(nullptr, 0, stop);  // rank 0 meets the same error: just say goodbye
        throw;
      }
      mpi_work(&driver->study(), driver->jobs(), stop);
      return 0;
    }
    const auto driver = make_driver(c, o);
    return run_in_folder(c, *driver, o, stop, mpi.size());
  };
}

Action add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "Assemble the tables of a study run in shards (--shard i/n) from their folders");
  struct MergeArgs {
    std::vector<std::string> folders;
    std::string output;
    int jobs = 0;
    bool quiet = false, no_plot = false;
  };
  auto a = std::make_shared<MergeArgs>();
  cmd->add_option("folders", a->folders, "Result folders of the shards")->required();
  cmd->add_option("-o,--output", a->output, "Folder for the merged results (default: the first folder)");
  cmd->add_option("-j,--jobs", a->jobs, "Worker threads for the fills (0 = all cores)")->check(CLI::Range(0, 4096));
  cmd->add_flag("-q,--quiet", a->quiet, "No summary");
  cmd->add_flag("--no-plot", a->no_plot, "Do not draw plots");
  return [a] { return merge_folders(a->folders, a->output, a->jobs, a->quiet, !a->no_plot); };
}

}  // namespace pdamp::cli
