#include "pdamp/study/damper_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "pdamp/core/parallel.hpp"
#include "pdamp/core/progress.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/plot.hpp"
#include "pdamp/io/run_manifest.hpp"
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
  o.output_folder = c.run.output;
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

DamperStudyResult run_damper_study(const config::CaseConfig& c, const DamperStudyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  DamperStudyResult r;
  io::write_file_atomic(c.run.output + "/resolved.toml", c.resolved_toml);
  const std::vector<std::uint64_t> seeds = fill_seeds(c.run);
  const int jobs_max = resolve_jobs(options.jobs, c.run.jobs);
  // Fill and settle the beds of every seed (in parallel: each seed is its own configuration).
  r.prepared.resize(seeds.size());
  parallel_for(seeds.size(), std::min<int>(jobs_max, static_cast<int>(seeds.size())), [&](std::size_t s) {
    config::CaseConfig cs = c;
    cs.run.seed = seeds[s];
    r.prepared[s] = prepare_dampers(cs, fill_report(options.quiet));
  });
  if (!options.quiet) std::fputs(describe_prepared(c, r.prepared).c_str(), stderr);
  const auto points = drive_points(c);
  const auto opts = point_options(c);
  const std::size_t np = points.size(), runs = np * seeds.size();
  std::uint64_t total_steps = 0;
  std::vector<std::size_t> particles;
  for (const auto& prep : r.prepared) {
    for (const auto& p : points) total_steps += drive_point_steps(prep.time_step.dt, p, opts);
    particles.push_back(0);
    for (const auto& f : prep.fills) particles.back() += f.count;
  }

  Progress progress("pdamp run", total_steps, "steps");
  progress.set_enabled(!options.quiet);
  r.points.assign(runs, {});
  std::vector<char> done(runs, 0);
  std::mutex mutex;
  std::uint64_t steps_run = 0;
  double particle_steps = 0.0;
  const int jobs = std::min<int>(jobs_max, static_cast<int>(runs));
  parallel_for(runs, jobs, [&](std::size_t k) {
    const PreparedDampers& prep = r.prepared[k / np];
    const DrivePoint& pt = points[k % np];
    // A point that needs more blocks than expected extends the total as it goes (honest ETA).
    const std::uint64_t budget = drive_point_steps(prep.time_step.dt, pt, opts);
    std::uint64_t used = 0;
    DamperPointResult res = run_drive_point(prep, c, pt, opts, k, [&](std::uint64_t n) {
      if (used + n > budget) progress.add_total(used + n - std::max(used, budget));
      used += n;
      progress.advance(n);
    });
    std::lock_guard lock(mutex);
    steps_run += used;
    particle_steps += static_cast<double>(used) * static_cast<double>(particles[k / np]);
    r.points[k] = res;
    done[k] = 1;
    // Results so far: a killed run keeps every finished point.
    std::vector<DamperPointResult> finished;
    for (std::size_t i = 0; i < runs; ++i)
      if (done[i]) finished.push_back(r.points[i]);
    io::write_file_atomic(c.run.output + "/damper.csv", damper_csv(finished));
  });
  progress.finish();
  r.summary = summarise_over_seeds(r.points, np);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::write_file_atomic(c.run.output + "/damper.csv", damper_csv(r.points));
  io::write_file_atomic(c.run.output + "/damper_summary.csv", damper_summary_csv(r.summary));
  io::write_file_atomic(c.run.output + "/summary.json", damper_summary_json(c, r));
  io::write_file_atomic(c.run.output + "/manifest.json",
                        io::run_manifest(c, r.wall_seconds, steps_run, particle_steps, jobs));
  if (options.plot && c.output.plot) io::plot_damper(c.run.output, options.quiet);
  return r;
}

}  // namespace pdamp::study
