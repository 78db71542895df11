#include "pdamp/study/damper_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "pdamp/core/error.hpp"
#include "pdamp/core/parallel.hpp"
#include "pdamp/core/progress.hpp"
#include "pdamp/study/point_codec.hpp"
#include "pdamp/study/study_cases.hpp"

namespace pdamp::study {

namespace {
// Status lines of long fills on stderr (none with --quiet).
std::function<void(const std::string&)> fill_report(bool quiet) {
  if (quiet) return {};
  return [](const std::string& line) { std::fprintf(stderr, "pdamp: filling %s\n", line.c_str()); };
}
}  // namespace

namespace {

std::vector<DrivePoint> drive_points(const config::CaseConfig& c) {
  std::vector<DrivePoint> pts;
  for (const auto& p : c.structure.prescribed.points()) pts.push_back({p.amplitude, p.frequency});
  return pts;
}

IsolatedDamperOptions point_options(const config::CaseConfig& c) {
  IsolatedDamperOptions o;
  o.rule = steady_state_rule(c.sweep);
  o.time_history = c.output.time_history;
  o.history_every = c.output.history_every;
  o.vtk_every = c.output.vtk_every;
  return o;
}

}  // namespace

std::vector<DamperPointSummary> summarise_over_seeds(const std::vector<DamperPointResult>& points,
                                                     std::size_t points_per_seed) {
  std::vector<DamperPointSummary> out;
  if (points_per_seed == 0) return out;
  const std::size_t seeds = points.size() / points_per_seed;
  for (std::size_t i = 0; i < points_per_seed; ++i) {
    DamperPointSummary s;
    s.drive = points[i].drive;
    s.acceleration_ratio = points[i].acceleration_ratio;
    s.seeds = seeds;
    auto over_seeds = [&](auto field) {
      std::vector<double> v;
      for (std::size_t k = 0; k < seeds; ++k) v.push_back(field(points[k * points_per_seed + i]));
      return v;
    };
    using P = const DamperPointResult&;
    s.dissipated_power = sample_statistic(over_seeds([](P p) { return p.dissipated_power; }));
    s.drive_power = sample_statistic(over_seeds([](P p) { return p.drive_power; }));
    s.force_amplitude = sample_statistic(over_seeds([](P p) { return p.force_amplitude; }));
    s.force_phase = angle_statistic(over_seeds([](P p) { return p.force_phase; }));
    s.effective_mass = sample_statistic(over_seeds([](P p) { return p.effective_mass; }));
    s.effective_mass_ratio = sample_statistic(over_seeds([](P p) { return p.effective_mass_ratio; }));
    s.effective_damping = sample_statistic(over_seeds([](P p) { return p.effective_damping; }));
    s.loss_factor = sample_statistic(over_seeds([](P p) { return p.loss_factor; }));
    for (std::size_t k = 0; k < seeds; ++k) s.all_settled = s.all_settled && points[k * points_per_seed + i].settled;
    out.push_back(s);
  }
  return out;
}

std::string describe_prepared(const config::CaseConfig& c, const std::vector<PreparedDampers>& seeds) {
  std::string s;
  for (const PreparedDampers& p : seeds) {
    const std::string prefix = seeds.size() > 1 ? fmt::format("fill seed {}: ", p.fill_seed) : "";
    for (std::size_t k = 0; k < p.setups.size(); ++k) {
      const auto& f = p.fills[k];
      s += fmt::format("{}{}: {}, {} spheres ({} requested), particle mass {:.4g} kg\n", prefix, p.setups[k].name,
                       p.setups[k].geometry.describe(), f.count, p.setups[k].requested_count, f.particle_mass);
      s += dem::describe_fill(f) + "\n";
    }
  }
  if (seeds.empty()) return s;
  const auto& ts = seeds.front().time_step;
  s += fmt::format("time step: Rayleigh {:.4g} s, contact duration {:.4g} s at {:.3g} m/s, dt {:.4g} s "
                   "(limit {:.4g} s: {}){}\n",
                   ts.rayleigh, ts.contact_duration, ts.max_impact_speed, ts.dt, ts.limit, ts.limiting_rule,
                   ts.safe ? "" : "  WARNING: unsafe step forced");
  std::uint64_t steps = 0, steps_max = 0;
  const auto opts = point_options(c);
  for (const auto& pt : drive_points(c)) {
    steps += drive_point_steps(ts.dt, pt, opts);
    steps_max += drive_point_max_steps(ts.dt, pt, opts);
  }
  double fmin = 1e300, fmax = 0;
  for (double f : c.structure.prescribed.frequencies) { fmin = std::min(fmin, f); fmax = std::max(fmax, f); }
  const std::size_t k = seeds.size();
  s += fmt::format("steps per cycle: {:.0f} at {:.4g} Hz to {:.0f} at {:.4g} Hz; {} drive points x {} fill seed(s) = "
                   "{} runs, {} steps if every point is steady after two blocks, at most {}\n",
                   std::ceil(1.0 / (fmax * ts.dt)), fmax, std::ceil(1.0 / (fmin * ts.dt)), fmin,
                   drive_points(c).size(), k, drive_points(c).size() * k, steps * k, steps_max * k);
  return s;
}

DamperStudy::DamperStudy(const config::CaseConfig& c, const DamperStudyOptions& options) : c_(c), options_(options) {
  const std::vector<std::uint64_t> seeds = fill_seeds(c.run);
  jobs_ = resolve_jobs(options.jobs, c.run.jobs);
  // Fill and settle the beds of every seed (in parallel: each seed is its own configuration).
  r_.prepared.resize(seeds.size());
  parallel_for(seeds.size(), std::min<int>(jobs_, static_cast<int>(seeds.size())), [&](std::size_t s) {
    config::CaseConfig cs = c;
    cs.run.seed = seeds[s];
    r_.prepared[s] = prepare_dampers(cs, fill_report(options.quiet));
  });
  drive_ = drive_points(c);
  point_options_ = point_options(c);
  point_options_.observer = options.observer;
  const std::size_t np = drive_.size();
  std::vector<StudyTask> tasks;
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    std::size_t particles = 0;
    for (const auto& f : r_.prepared[s].fills) particles += f.count;
    for (std::size_t i = 0; i < np; ++i)
      tasks.push_back({{s * np + i},
                       static_cast<double>(drive_point_steps(r_.prepared[s].time_step.dt, drive_[i], point_options_)) *
                           static_cast<double>(particles)});
  }
  r_.points.assign(seeds.size() * np, {});
  set_tasks(std::move(tasks), seeds.size() * np);
}

std::string DamperStudy::point_label(std::size_t point) const {
  const DrivePoint& d = drive_.at(point % drive_.size());
  return fmt::format("fill seed {} at {:g} m, {:g} Hz", r_.prepared.at(point / drive_.size()).fill_seed, d.amplitude,
                     d.frequency);
}

std::string DamperStudy::point_identity(std::size_t point) const {
  const DrivePoint& d = drive_.at(point % drive_.size());
  const PreparedDampers& p = r_.prepared.at(point / drive_.size());
  return fmt::format("seed {} amplitude {:016x} frequency {:016x} dt {:016x}", p.fill_seed,
                     std::bit_cast<std::uint64_t>(d.amplitude), std::bit_cast<std::uint64_t>(d.frequency),
                     std::bit_cast<std::uint64_t>(p.time_step.dt));
}

std::uint64_t DamperStudy::task_steps(std::size_t task) const {
  const std::size_t p = tasks().at(task).points.front();
  return drive_point_steps(r_.prepared[p / drive_.size()].time_step.dt, drive_[p % drive_.size()], point_options_);
}

void DamperStudy::run_task(std::size_t task, const TaskContext& context) {
  const std::size_t k = tasks().at(task).points.front();
  const PreparedDampers& prep = r_.prepared[k / drive_.size()];
  const DrivePoint& pt = drive_[k % drive_.size()];
  // A point that needs more blocks than expected extends the total as it goes (honest ETA).
  const std::uint64_t budget = drive_point_steps(prep.time_step.dt, pt, point_options_);
  std::uint64_t used = 0;
  DamperPointResult res = run_drive_point(prep, c_, pt, point_options_, k, [&](std::uint64_t n) {
    if (used + n > budget) context.add_total(used + n - std::max(used, budget));
    used += n;
    context.on_steps(n);
  });
  context.done(k, encode_point(res));
}

void DamperStudy::store(std::size_t point, std::string_view payload) {
  r_.points.at(point) = decode_drive_point(payload);
}

DamperStudyResult DamperStudy::finish(double wall_seconds) const {
  if (!complete()) throw Error("isolated-damper study: not every point is finished");
  DamperStudyResult r = r_;
  r.summary = summarise_over_seeds(r.points, drive_.size());
  r.wall_seconds = wall_seconds;
  return r;
}

DamperStudyResult run_damper_study(const config::CaseConfig& c, const DamperStudyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  DamperStudy study(c, options);
  if (!options.quiet) std::fputs(describe_prepared(c, study.prepared()).c_str(), stderr);
  run_all_tasks(study, study.jobs(), options.quiet);
  return study.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace pdamp::study
