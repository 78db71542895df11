#include "pdamp/study/frf_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "pdamp/core/error.hpp"
#include "pdamp/core/parallel.hpp"
#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/dem/cavity_overlap.hpp"
#include "pdamp/study/point_codec.hpp"
#include "pdamp/study/sweep_refinement.hpp"

namespace pdamp::study {

// A run's fill, poured and settled when a task of the run first needs it.
struct FrfStudy::Run {
  const PreparedRun* prepared = nullptr;
  std::once_flag filled;
  std::vector<dem::ParticleBed> beds;  // settled
  std::vector<dem::FillReport> fills;
  std::vector<char> skipped;  // per point of the run: a refinement slot recorded as not needed
};

namespace {

// The payload of a refinement slot that was not needed (no point result has this length).
const std::string kSkippedSlot = "refinement slot not needed";

void finish_case(CaseResult& cr, const FrfStudyResult& r, double tolerance) {
  std::vector<double> f, a, u;
  std::vector<int> blocks;
  std::vector<std::size_t> order(cr.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return cr.points[x].frequency < cr.points[y].frequency; });
  for (std::size_t i : order) {
    const FrequencyPointResult& p = cr.points[i];
    f.push_back(p.frequency);
    a.push_back(p.responses.at(0).displacement.amplitude);
    u.push_back(point_standard_error(p.displacement_spread.empty() ? 0.0 : p.displacement_spread[0], p.blocks,
                                     p.linear));
    blocks.push_back(p.blocks);
    cr.all_settled = cr.all_settled && p.settled;
  }
  cr.peak = peak_metrics(f, a);
  cr.peak_resolved = refinement_resolved(f, a, tolerance);
  const PeakIntervals pi = peak_intervals(f, a, u, blocks, cr.peak);
  cr.frequency_interval = pi.frequency;
  cr.peak_interval = pi.amplitude;
  cr.damping_ratio_interval = pi.damping_ratio;
  // The empty structure sampled at the same frequencies and refined the same way, so that a
  // linear case compares at exactly 0 dB and sweep resolution does not pass for damping.
  std::vector<double> ref;
  for (double fi : f) ref.push_back(std::abs(coupling::linear_response(*r.reference_structure, fi).at(0)));
  const PeakMetrics ref_peak = peak_metrics(f, ref);
  cr.reference_peak = ref_peak.amplitude * cr.info.amplitude;
  const double ref_resolution =
      std::abs(ref_peak.amplitude - inverse_square_peak_metrics(f, ref).amplitude) * cr.info.amplitude;
  cr.reduction_db = reduction_db(cr.peak.amplitude, cr.reference_peak);
  cr.reduction_percent = reduction_percent(cr.peak.amplitude, cr.reference_peak);
  cr.exact_reference_peak = r.baseline_peak.amplitude * cr.info.amplitude;
  cr.reduction_exact_db = reduction_db(cr.peak.amplitude, cr.exact_reference_peak);
  cr.reduction_db_interval = reduction_interval_sampled(cr.peak.amplitude, pi.amplitude, cr.reference_peak,
                                                        ref_resolution);
  cr.reduction_exact_db_interval = reduction_interval_exact(pi.amplitude, cr.exact_reference_peak);
  // A run without particles is the empty structure itself: its figures are the linear model's
  // exact ones (maximised on the modal FRF), not the grid's; its reductions are 0 dB exactly.
  const bool linear_run =
      !cr.points.empty() && std::all_of(cr.points.begin(), cr.points.end(), [](const auto& p) { return p.linear; });
  if (linear_run) {
    cr.peak = r.baseline_peak;
    cr.peak.amplitude *= cr.info.amplitude;
    cr.peak_resolved = true;
    cr.reference_peak = cr.exact_reference_peak = cr.peak.amplitude;
    cr.reduction_db = cr.reduction_percent = cr.reduction_exact_db = 0.0;
    cr.frequency_interval = {cr.peak.frequency, cr.peak.frequency};
    cr.peak_interval = {cr.peak.amplitude, cr.peak.amplitude};
    cr.damping_ratio_interval = {cr.peak.damping_ratio, cr.peak.damping_ratio};
    cr.reduction_db_interval = cr.reduction_exact_db_interval = {0.0, 0.0};
  }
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
  nf_ = prep_.frequencies.size();
  ppr_ = prep_.points_per_run();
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
    cr.points.assign(ppr_, {});
    runs_[k]->skipped.assign(ppr_, 0);
  }
  set_tasks(prep_.study_tasks(), runs_.size() * ppr_);
}

bool FrfStudy::branch_samples(std::size_t k, std::size_t slots, std::vector<double>& f, std::vector<double>& a) const {
  f.clear();
  a.clear();
  for (std::size_t i = 0; i < nf_ + slots; ++i) {
    if (!has(k * ppr_ + i)) return false;
    if (runs_[k]->skipped[i]) continue;
    const FrequencyPointResult& r = r_.cases[k].points[i];
    f.push_back(r.frequency);
    a.push_back(r.responses.at(0).displacement.amplitude);
  }
  return true;
}

std::optional<BranchBisection> FrfStudy::branch_plan(std::vector<double> f, std::vector<double> a) const {
  // Sweep order: ascending up, descending down (the requested frequencies are sorted so when the
  // file is read; an inserted point falls between its neighbours).
  const bool up = c_.sweep.mode == config::SweepConfig::Mode::Up;
  std::vector<std::size_t> order(f.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return up ? f[x] < f[y] : f[x] > f[y]; });
  std::vector<double> fs, as, ls;
  for (std::size_t i : order) {
    fs.push_back(f[i]);
    as.push_back(a[i]);
    ls.push_back(std::abs(coupling::linear_response(*r_.reference_structure, f[i]).at(0)));
  }
  return plan_branch_bisection(fs, as, ls, c_.sweep.refine_tolerance);
}

FrfStudy::SlotPlan FrfStudy::slot_plan(std::size_t k, std::size_t index) const {
  SlotPlan plan;
  if (continuation_) {  // one bisection per slot, planned from every point before it
    std::vector<double> f, a;
    if (!branch_samples(k, index - nf_, f, a)) return plan;
    plan.known = true;
    if (const auto b = branch_plan(std::move(f), std::move(a))) {
      plan.frequency = b->frequency;
      plan.before = b->before;
    }
    return plan;
  }
  const std::size_t round_start = nf_ + (index - nf_) / kRefineRoundPoints * kRefineRoundPoints;
  std::vector<double> f, a;
  for (std::size_t i = 0; i < round_start; ++i) {
    const std::size_t p = k * ppr_ + i;
    if (!has(p)) return plan;
    if (runs_[k]->skipped[i]) continue;
    const FrequencyPointResult& r = r_.cases[k].points[i];
    f.push_back(r.frequency);
    a.push_back(r.responses.at(0).displacement.amplitude);
  }
  plan.known = true;
  plan.frequency = plan_refinement_round(f, a, c_.sweep.refine_tolerance)[(index - nf_) % kRefineRoundPoints];
  return plan;
}

FrfStudy::~FrfStudy() = default;

std::string FrfStudy::point_label(std::size_t point) const {
  const PreparedRun& run = prep_.runs.at(point / ppr_);
  const std::size_t i = point % ppr_;
  if (i < nf_) return fmt::format("case {} fill seed {} at {:g} Hz", run.info.index, run.seed, c_.sweep.frequencies[i]);
  const SlotPlan plan = slot_plan(point / ppr_, i);
  return fmt::format("case {} fill seed {} refinement slot {}{}", run.info.index, run.seed, i - nf_,
                     !plan.known       ? ""
                     : plan.frequency ? fmt::format(" at {:g} Hz", *plan.frequency)
                                      : std::string(" (not needed)"));
}

std::string FrfStudy::point_identity(std::size_t point) const {
  const PreparedRun& run = prep_.runs.at(point / ppr_);
  const std::size_t i = point % ppr_;
  // A refinement slot is what its plan makes it: its frequency, or not needed; before its run's
  // earlier rounds are in, it matches no record.
  std::string frequency;
  if (i < nf_) {
    frequency = fmt::format("{:016x}", std::bit_cast<std::uint64_t>(c_.sweep.frequencies[i]));
  } else {
    const SlotPlan plan = slot_plan(point / ppr_, i);
    frequency = fmt::format("refine slot {} {}", i - nf_,
                            !plan.known      ? std::string("pending")
                            : plan.frequency ? fmt::format("{:016x}", std::bit_cast<std::uint64_t>(*plan.frequency))
                                             : std::string("not needed"));
  }
  std::string s = fmt::format("case {} seed {} amplitude {:016x} frequency {} dt {:016x} particles {}",
                              run.info.index, run.seed, std::bit_cast<std::uint64_t>(run.info.amplitude), frequency,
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
  const std::size_t k = points.front() / ppr_;
  Run& state = *runs_[k];
  const PreparedRun& run = *state.prepared;
  // The frequency of each point: requested, or planned from the run's earlier rounds (which the
  // schedulers finish first). A continuation branch's refinement slots follow its requested
  // points in the task and are planned as the branch goes (branch_jumps.hpp).
  std::vector<double> frequency;
  for (std::size_t p : points) {
    if (p % ppr_ < nf_) {
      frequency.push_back(c_.sweep.frequencies[p % ppr_]);
      continue;
    }
    if (continuation_) break;
    const SlotPlan plan = slot_plan(k, p % ppr_);
    if (!plan.known) throw Error(fmt::format("{}: started before the points it is planned from", point_label(p)));
    if (!plan.frequency) {
      context.done(p, kSkippedSlot);
      return;  // a slot is a task of its own
    }
    frequency.push_back(*plan.frequency);
  }
  const std::size_t requested = frequency.size();   // the points run at known frequencies
  const std::size_t slots = points.size() - requested;  // continuation: refinement slots, in order
  prepare(k);
  if (run.empty) {
    for (std::size_t j = 0; j < requested; ++j)
      context.done(points[j], encode_point(linear_frequency_point(*run.structure, frequency[j], run.info.amplitude)));
    for (std::size_t s = 0; s < slots; ++s) {  // a linear branch does not jump: planned all the same
      const SlotPlan plan = slot_plan(k, nf_ + s);
      context.done(points[requested + s],
                   plan.frequency ? encode_point(linear_frequency_point(*run.structure, *plan.frequency, run.info.amplitude))
                                  : kSkippedSlot);
    }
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
  // One point of the task (index j into points) at frequency f.
  auto run_point = [&](std::size_t j, double f, bool start_linear, bool mid_checkpoints) {
    // A point that needs more blocks than expected extends the total as it goes (honest ETA); a
    // refinement slot was not in the total (task_steps): all its steps extend it.
    const std::uint64_t budget =
        points[j] % ppr_ < nf_ ? expected_point_steps(f, run.time_step.dt, prep_.substeps, rule_) : 0;
    std::uint64_t used = 0;
    auto on_steps = [&](std::uint64_t n) {
      if (used + n > budget) context.add_total(used + n - std::max(used, budget));
      used += n;
      context.on_steps(n);
    };
    std::optional<PointRecorder> recorder;
    if (recording_.any() && k == record_run_ && points[j] % ppr_ == record_point_) {
      const auto spc =
          static_cast<std::uint64_t>(std::ceil(1.0 / (f * run.time_step.dt * c_.run.dem_substeps) - 1e-9));
      recorder.emplace(recording_, f, spc);
    }
    // Checkpoints of this point (not of the recorded one, whose recording lives in memory only).
    CheckpointSchedule schedule(c_.run.checkpoint_cycles, c_.run.checkpoint_minutes, context.stopping);
    PointCheckpointing cp;
    if (checkpoints && mid_checkpoints && !recorder) {
      cp.due = [&](std::uint64_t cycles) { return schedule.due(cycles); };
      cp.save = [&](std::uint64_t cycles, std::string bytes) {
        context.checkpoint(points[j], cycles, bytes);
        schedule.taken();
      };
    }
    if (j == first) cp.resume = resume;
    const FrequencyPointResult result =
        run_frequency_point(system, f, run.info.amplitude, run.time_step.dt, rule_, start_linear, on_steps,
                            c_.run.dem_substeps, recorder ? &*recorder : nullptr, &cp);
    if (j == first) resume = {};
    if (recorder) {
      PointRecording rec = recorder->take();
      rec.run = k;
      for (const auto& q : c_.responses) rec.response_names.push_back(q.name);
      if (options_.on_recording) options_.on_recording(rec);
      std::lock_guard lock(recording_mutex_);
      r_.recording = std::move(rec);
    }
    return result;
  };

  // Refinement along a continuation branch: the state the branch had after each of its points
  // (by frequency bits), kept while there are slots; a requested point finished before this
  // process resumed the branch is reached again by running the branch up to it (bitwise the same).
  std::map<std::uint64_t, std::string> after;
  auto keep_after = [&](double f) {
    if (slots > 0) after[std::bit_cast<std::uint64_t>(f)] = point_start_state(system, f);
  };
  auto state_after = [&](double fb) -> const std::string& {
    const std::uint64_t key = std::bit_cast<std::uint64_t>(fb);
    if (auto it = after.find(key); it != after.end()) return it->second;
    std::size_t j = 0;
    while (j < requested && std::bit_cast<std::uint64_t>(frequency[j]) != key) ++j;
    if (j == requested) throw Error(fmt::format("continuation branch: no state after {:.17g} Hz to refine from", fb));
    coupling::CoupledSystem replay(*run.structure, state.beds, run.setups);
    auto poll = [&](std::uint64_t) {
      if (context.stopping && context.stopping()) throw PointInterrupted{};
    };
    for (std::size_t i = 0; i <= j; ++i)
      (void)run_frequency_point(replay, frequency[i], run.info.amplitude, run.time_step.dt, rule_, i == 0, poll,
                                c_.run.dem_substeps, nullptr, nullptr);
    return after[key] = point_start_state(replay, fb);
  };
  // The start state of slot s, stored once the point before it is recorded as finished: a slot's
  // identity (its frequency) is known only then, and a checkpoint is matched by identity. A kill
  // between the two runs the branch again from its first point (the same bytes again).
  auto store_slot_start = [&](std::size_t s) {
    if (!checkpoints || s >= slots) return;
    const SlotPlan plan = slot_plan(k, nf_ + s);
    if (!plan.frequency) return;
    restore_start_state(system, state_after(plan.before));
    context.checkpoint(points[requested + s], 0, point_start_state(system, *plan.frequency));
  };

  for (std::size_t j = std::min(first, requested); j < requested; ++j) {
    const FrequencyPointResult result = run_point(j, frequency[j], !continuation_ || j == 0, true);
    keep_after(frequency[j]);
    // A continuation branch's next point starts from the state this one leaves: stored before
    // this point is recorded as finished, so that a kill between the two loses nothing.
    if (checkpoints && j + 1 < requested)
      context.checkpoint(points[j + 1], 0, point_start_state(system, frequency[j + 1]));
    context.done(points[j], encode_point(result));
    if (j + 1 == requested) store_slot_start(0);
  }
  // The slots: each the midpoint of the branch's jump, run from the state after the point before
  // it; not needed once the jump is resolved (or the branch does not jump). A slot takes no
  // checkpoint under way: resumed, it starts again from its start state, which is also the state
  // after its branch point before it.
  for (std::size_t s = first > requested ? first - requested : 0; s < slots; ++s) {
    const std::size_t j = requested + s;
    const SlotPlan plan = slot_plan(k, nf_ + s);
    if (!plan.known) throw Error(fmt::format("{}: started before the points it is planned from", point_label(points[j])));
    if (!plan.frequency) {
      context.done(points[j], kSkippedSlot);
      continue;
    }
    if (j == first) {
      after[std::bit_cast<std::uint64_t>(plan.before)] = resume;
    } else {
      restore_start_state(system, state_after(plan.before));
    }
    const FrequencyPointResult result = run_point(j, *plan.frequency, false, false);
    keep_after(*plan.frequency);
    context.done(points[j], encode_point(result));
    store_slot_start(s + 1);
  }
}

void FrfStudy::store(std::size_t point, std::string_view payload) {
  const std::size_t k = point / ppr_, i = point % ppr_;
  if (payload == kSkippedSlot) {
    if (i < nf_) throw Error(fmt::format("point record: {} is a requested point, not a refinement slot", point));
    runs_.at(k)->skipped.at(i) = 1;
    return;
  }
  FrequencyPointResult p = decode_frequency_point(payload);
  if (p.responses.size() != c_.responses.size())
    throw Error(fmt::format("point record: {} response points, the case has {}", p.responses.size(),
                            c_.responses.size()));
  r_.cases.at(k).points.at(i) = std::move(p);
}

FrfStudyResult FrfStudy::finish(double wall_seconds) {
  if (!complete()) throw Error("frequency-response study: not every point is finished");
  parallel_for(runs_.size(), jobs_, [&](std::size_t k) { prepare(k); });  // the runs not filled yet
  FrfStudyResult r = r_;
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    CaseResult& cr = r.cases[k];
    // The computed points: requested, then refined; with refinement, in frequency order.
    std::vector<FrequencyPointResult> points;
    cr.refined.clear();
    cr.refined_points = 0;
    for (std::size_t i = 0; i < ppr_; ++i) {
      if (runs_[k]->skipped[i]) continue;
      points.push_back(std::move(cr.points[i]));
      cr.refined.push_back(i >= nf_ ? 1 : 0);
      cr.refined_points += i >= nf_ ? 1 : 0;
    }
    if (ppr_ > nf_) {
      std::vector<std::size_t> order(points.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t x, std::size_t y) { return points[x].frequency < points[y].frequency; });
      cr.points.clear();
      std::vector<char> refined;
      for (std::size_t i : order) {
        cr.points.push_back(std::move(points[i]));
        refined.push_back(cr.refined[i]);
      }
      cr.refined = std::move(refined);
    } else {
      cr.points = std::move(points);
    }
    cr.jump.reset();
    if (continuation_) {  // the branch in sweep order: by frequency, ascending up, descending down
      const bool up = c_.sweep.mode == config::SweepConfig::Mode::Up;
      std::vector<const FrequencyPointResult*> branch;
      for (const auto& p : cr.points) branch.push_back(&p);
      std::stable_sort(branch.begin(), branch.end(), [&](const FrequencyPointResult* x, const FrequencyPointResult* y) {
        return up ? x->frequency < y->frequency : x->frequency > y->frequency;
      });
      std::vector<double> f, a, l;
      for (const FrequencyPointResult* p : branch) {
        f.push_back(p->frequency);
        a.push_back(p->responses.at(0).displacement.amplitude);
        l.push_back(std::abs(coupling::linear_response(*r.reference_structure, p->frequency).at(0)));
      }
      cr.jump = find_branch_jump(f, a, l);
    }
    cr.fills = runs_[k]->fills;
    cr.particles = 0;
    cr.particle_mass = 0.0;
    for (const auto& f : cr.fills) {
      cr.particles += f.count;
      cr.particle_mass += f.particle_mass;
    }
    finish_case(cr, r, c_.sweep.refine_tolerance);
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
