#include "pdamp/study/frf_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "pdamp/core/error.hpp"
#include "pdamp/core/parallel.hpp"
#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/dem/cavity_overlap.hpp"
#include "pdamp/study/point_codec.hpp"

namespace pdamp::study {

// A run's fill, poured and settled when a task of the run first needs it.
struct FrfStudy::Run {
  const PreparedRun* prepared = nullptr;
  std::once_flag filled;
  std::vector<dem::ParticleBed> beds;  // settled
  std::vector<dem::FillReport> fills;
};

namespace {

void finish_case(CaseResult& cr, const FrfStudyResult& r) {
  std::vector<double> f, a;
  std::vector<std::size_t> order(cr.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return cr.points[x].frequency < cr.points[y].frequency; });
  for (std::size_t i : order) {
    f.push_back(cr.points[i].frequency);
    a.push_back(cr.points[i].responses.at(0).displacement.amplitude);
    cr.all_settled = cr.all_settled && cr.points[i].settled;
  }
  cr.peak = peak_metrics(f, a);
  // The empty structure sampled at the same frequencies and refined the same way, so that a
  // linear case compares at exactly 0 dB and sweep resolution does not pass for damping.
  std::vector<double> ref;
  for (double fi : f) ref.push_back(std::abs(coupling::linear_response(*r.reference_structure, fi).at(0)));
  cr.reference_peak = peak_metrics(f, ref).amplitude * cr.info.amplitude;
  cr.reduction_db = reduction_db(cr.peak.amplitude, cr.reference_peak);
  cr.reduction_percent = reduction_percent(cr.peak.amplitude, cr.reference_peak);
  cr.exact_reference_peak = r.baseline_peak.amplitude * cr.info.amplitude;
  cr.reduction_exact_db = reduction_db(cr.peak.amplitude, cr.exact_reference_peak);
  double best = 1e300;
  for (std::size_t i = 0; i < cr.points.size(); ++i) {
    const double d = std::abs(cr.points[i].frequency - cr.peak.frequency);
    if (d < best) {
      best = d;
      cr.resonance_point = i;
    }
  }
}

}  // namespace

FrfStudy::FrfStudy(const config::CaseConfig& c, const FrfStudyOptions& options)
    : FrfStudy(c, options, prepare_frf_study(c)) {}

FrfStudy::FrfStudy(const config::CaseConfig& c, const FrfStudyOptions& options, FrfPreparation preparation)
    : c_(c), options_(options), prep_(std::move(preparation)) {
  r_.fill_seeds = prep_.seeds.size();
  r_.parameters = prep_.parameters;
  jobs_ = resolve_jobs(options.jobs, c.run.jobs);
  nf_ = prep_.points_per_run();
  continuation_ = prep_.continuation;
  rule_ = prep_.rule;
  for (const auto& pr : prep_.runs) {
    runs_.push_back(std::make_unique<Run>());
    runs_.back()->prepared = &pr;
  }
  const coupling::CoupledStructure& base = prep_.base_structure();
  r_.reference_structure = &base;
  r_.notes = base.notes;
  for (int k = 0; k < base.num_modes(); ++k) r_.frequencies_hz.push_back(base.modes.omega[k] / (2 * M_PI));

  // The empty structure's linear response over the sweep range (per unit excitation).
  const auto [fmin_it, fmax_it] = std::minmax_element(c.sweep.frequencies.begin(), c.sweep.frequencies.end());
  const double fmin = *fmin_it, fmax = *fmax_it;
  const int grid = fmax > fmin ? 4001 : 1;
  for (int i = 0; i < grid; ++i) {
    const double f = grid == 1 ? fmin : fmin + (fmax - fmin) * i / (grid - 1);
    r_.baseline_frequencies.push_back(f);
    r_.baseline_amplitude.push_back(std::abs(coupling::linear_response(base, f).at(0)));
  }
  r_.baseline_peak = exact_peak_metrics([&](double f) { return std::abs(coupling::linear_response(base, f).at(0)); },
                                        fmin, fmax, r_.frequencies_hz);

  // The recorded point (output.time_history, output.vtk_every): one run, one frequency.
  recording_ = RecordingRequest{c.output.time_history, static_cast<std::uint64_t>(c.output.history_every),
                                static_cast<std::uint64_t>(c.output.vtk_every), c.output.record_cycles};
  record_run_ = static_cast<std::size_t>(c.output.record_run);
  if (recording_.any()) {
    if (record_run_ >= runs_.size())
      throw InputError(fmt::format("{}: output.record_run = {}: the study has {} run(s), allowed 0 .. {}", c.source_file,
                                   record_run_, runs_.size(), runs_.size() - 1));
    const double target = c.output.record_frequency > 0 ? c.output.record_frequency : r_.baseline_peak.frequency;
    for (std::size_t i = 1; i < nf_; ++i)
      if (std::abs(c.sweep.frequencies[i] - target) < std::abs(c.sweep.frequencies[record_point_] - target))
        record_point_ = i;
    r_.recording_note = prep_.runs[record_run_].empty
                            ? fmt::format("output: run {} holds no particles (a linear point): nothing to record; "
                                          "choose another with output.record_run", record_run_)
                            : fmt::format("output: recording run {} at {:.6g} Hz", record_run_,
                                          c.sweep.frequencies[record_point_]);
  }

  r_.cases.resize(runs_.size());
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const PreparedRun& pr = prep_.runs[k];
    CaseResult& cr = r_.cases[k];
    cr.info = pr.info;
    cr.fill_seed = pr.seed;
    cr.seed_index = pr.seed_index;
    cr.time_step = pr.time_step;
    cr.points.assign(nf_, {});
  }
  set_tasks(prep_.study_tasks(), runs_.size() * nf_);
}

FrfStudy::~FrfStudy() = default;

std::string FrfStudy::point_label(std::size_t point) const {
  const PreparedRun& run = prep_.runs.at(point / nf_);
  return fmt::format("case {} fill seed {} at {:g} Hz", run.info.index, run.seed, c_.sweep.frequencies[point % nf_]);
}

std::string FrfStudy::point_identity(std::size_t point) const {
  const PreparedRun& run = prep_.runs.at(point / nf_);
  std::string s = fmt::format("case {} seed {} amplitude {:016x} frequency {:016x} dt {:016x} particles {}",
                              run.info.index, run.seed, std::bit_cast<std::uint64_t>(run.info.amplitude),
                              std::bit_cast<std::uint64_t>(c_.sweep.frequencies[point % nf_]),
                              std::bit_cast<std::uint64_t>(run.time_step.dt), run.particles);
  for (const auto& [name, v] : run.info.values) s += fmt::format(" {} {:016x}", name, std::bit_cast<std::uint64_t>(v));
  return s;
}

std::uint64_t FrfStudy::task_steps(std::size_t task) const { return prep_.tasks.at(task).steps; }

void FrfStudy::prepare(std::size_t k) {
  Run& state = *runs_[k];
  const PreparedRun& run = *state.prepared;
  std::call_once(state.filled, [&] {
    if (run.empty) return;
    const config::RunConfig& rc = run.info.config.run;
    Rng rng(run.seed + 1);
    for (const auto& s : run.setups) {
      dem::ParticleBed bed = dem::make_bed(s, rc.gravity);
      dem::SettleSettings settle{run.settle.dt, run.settle.time_limit, run.settle.kinetic_tolerance, {}};
      if (!options_.quiet)  // status lines of long fills
        settle.report = [](const std::string& line) { std::fprintf(stderr, "pdamp: filling %s\n", line.c_str()); };
      state.fills.push_back(dem::fill_cavity(bed, s.radii, s.density, s.fill, settle, rng,
                                             fmt::format("{}: {}.particles (case {})", c_.source_file, s.name, k)));
      state.beds.push_back(std::move(bed));
    }
  });
}

void FrfStudy::run_task(std::size_t task, const TaskContext& context) {
  const std::vector<std::size_t>& points = tasks().at(task).points;
  const std::size_t k = points.front() / nf_;
  Run& state = *runs_[k];
  const PreparedRun& run = *state.prepared;
  prepare(k);
  if (run.empty) {
    for (std::size_t p : points)
      context.done(p, encode_point(linear_frequency_point(*run.structure, c_.sweep.frequencies[p % nf_], run.info.amplitude)));
    return;
  }
  coupling::CoupledSystem system(*run.structure, state.beds, run.setups);
  const bool checkpoints = context.checkpoint && c_.run.checkpoints();
  // Where the task resumes: a continuation branch at its first unfinished point, from that point's
  // newest checkpoint (one under way, or the state the last finished point left); without one it
  // runs again from its first point (the finished ones give the same bytes again).
  std::size_t first = 0;
  std::string resume;
  if (checkpoints && context.resume) {
    while (first < points.size() && has(points[first])) ++first;
    if (first < points.size()) resume = context.resume(points[first]);
    if (resume.empty()) first = 0;
  }
  for (std::size_t j = first; j < points.size(); ++j) {
    const double f = c_.sweep.frequencies[points[j] % nf_];
    // A point that needs more blocks than expected extends the total as it goes (honest ETA).
    const std::uint64_t budget = expected_point_steps(f, run.time_step.dt, prep_.substeps, rule_);
    std::uint64_t used = 0;
    auto on_steps = [&](std::uint64_t n) {
      if (used + n > budget) context.add_total(used + n - std::max(used, budget));
      used += n;
      context.on_steps(n);
    };
    std::optional<PointRecorder> recorder;
    if (recording_.any() && k == record_run_ && points[j] % nf_ == record_point_) {
      const auto spc =
          static_cast<std::uint64_t>(std::ceil(1.0 / (f * run.time_step.dt * c_.run.dem_substeps) - 1e-9));
      recorder.emplace(recording_, f, spc);
    }
    // Checkpoints of this point (not of the recorded one, whose recording lives in memory only).
    CheckpointSchedule schedule(c_.run.checkpoint_cycles, c_.run.checkpoint_minutes, context.stopping);
    PointCheckpointing cp;
    if (checkpoints && !recorder) {
      cp.due = [&](std::uint64_t cycles) { return schedule.due(cycles); };
      cp.save = [&](std::uint64_t cycles, std::string bytes) {
        context.checkpoint(points[j], cycles, bytes);
        schedule.taken();
      };
    }
    if (j == first) cp.resume = resume;
    const FrequencyPointResult result =
        run_frequency_point(system, f, run.info.amplitude, run.time_step.dt, rule_, !continuation_ || j == 0,
                            on_steps, c_.run.dem_substeps, recorder ? &*recorder : nullptr, &cp);
    if (j == first) resume = {};
    if (recorder) {
      PointRecording rec = recorder->take();
      rec.run = k;
      for (const auto& q : c_.responses) rec.response_names.push_back(q.name);
      if (options_.on_recording) options_.on_recording(rec);
      std::lock_guard lock(recording_mutex_);
      r_.recording = std::move(rec);
    }
    // A continuation branch's next point starts from the state this one leaves: stored before
    // this point is recorded as finished, so that a kill between the two loses nothing.
    if (checkpoints && j + 1 < points.size())
      context.checkpoint(points[j + 1], 0, point_start_state(system, c_.sweep.frequencies[points[j + 1] % nf_]));
    context.done(points[j], encode_point(result));
  }
}

void FrfStudy::store(std::size_t point, std::string_view payload) {
  FrequencyPointResult p = decode_frequency_point(payload);
  if (p.responses.size() != c_.responses.size())
    throw Error(fmt::format("point record: {} response points, the case has {}", p.responses.size(),
                            c_.responses.size()));
  r_.cases.at(point / nf_).points.at(point % nf_) = std::move(p);
}

FrfStudyResult FrfStudy::finish(double wall_seconds) {
  if (!complete()) throw Error("frequency-response study: not every point is finished");
  parallel_for(runs_.size(), jobs_, [&](std::size_t k) { prepare(k); });  // the runs not filled yet
  FrfStudyResult r = r_;
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    CaseResult& cr = r.cases[k];
    cr.fills = runs_[k]->fills;
    cr.particles = 0;
    cr.particle_mass = 0.0;
    for (const auto& f : cr.fills) {
      cr.particles += f.count;
      cr.particle_mass += f.particle_mass;
    }
    finish_case(cr, r);
  }
  r.summaries = summarise_cases(r.cases, r.fill_seeds);
  r.reference_structure = nullptr;  // the structures live only as long as the study
  r.wall_seconds = wall_seconds;
  return r;
}

FrfStudyResult run_frf_study(const config::CaseConfig& c, const FrfStudyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FrfStudy study(c, options);
  run_all_tasks(study, study.jobs(), options.quiet);
  return study.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace pdamp::study
