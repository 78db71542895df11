#include "pdamp/study/run_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/filling.hpp"
#include "pdamp/study/frequency_point.hpp"

namespace pdamp::study {

namespace {

struct Clock {
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0 = cpu_now();
  static double cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); }
  double cpu() const { return cpu_now() - cpu0; }
};

// The run with the most spheres (the first of equals); runs_.size() when all are linear.
std::size_t trial_run(const FrfPreparation& p) {
  std::size_t best = p.runs.size();
  for (std::size_t k = 0; k < p.runs.size(); ++k)
    if (!p.runs[k].empty && (best == p.runs.size() || p.runs[k].particles > p.runs[best].particles)) best = k;
  return best;
}

// The sweep frequency of the largest linear response at the first response point.
double busiest_frequency(const FrfPreparation& p, const coupling::CoupledStructure& s) {
  double best = p.frequencies.front(), amplitude = -1.0;
  for (double f : p.frequencies) {
    const double a = std::abs(coupling::linear_response(s, f).at(0));
    if (a > amplitude) {
      amplitude = a;
      best = f;
    }
  }
  return best;
}

SteppingTrial run_trial(const config::CaseConfig& c, const FrfPreparation& p) {
  SteppingTrial t;
  t.run = trial_run(p);
  if (t.run == p.runs.size()) return t;
  const PreparedRun& run = p.runs[t.run];
  const config::RunConfig& rc = run.info.config.run;
  std::vector<dem::DamperSetup> setups;
  std::vector<dem::ParticleBed> beds;
  const std::size_t per_damper = std::max<std::size_t>(1, kTrialSpheres / std::max<std::size_t>(1, run.setups.size()));
  Rng rng(run.seed + 1);  // the run's own fill stream (FrfStudy::prepare)
  const Clock fill_clock;
  for (const auto& d : run.setups) {
    setups.push_back(trial_setup(d, per_damper));
    const dem::DamperSetup& s = setups.back();
    t.scaled = t.scaled || s.radii.size() < d.radii.size();
    t.spheres += s.radii.size();
    dem::ParticleBed bed = dem::make_bed(s, rc.gravity);
    if (!s.radii.empty()) {
      const dem::SettleSettings settle{run.settle.dt, run.settle.time_limit, run.settle.kinetic_tolerance, {}};
      const dem::FillReport f = dem::fill_cavity(bed, s.radii, s.density, s.fill, settle, rng,
                                                 fmt::format("{}: {}.particles (trial)", c.source_file, s.name));
      t.fill_steps += f.settle_steps;
    }
    beds.push_back(std::move(bed));
  }
  t.fill_wall_seconds = fill_clock.wall();
  t.fill_cpu_seconds = fill_clock.cpu();

  // The lowest, the busiest and the highest sweep frequency.
  const auto [lo, hi] = std::minmax_element(p.frequencies.begin(), p.frequencies.end());
  std::vector<double> freqs = {*lo, busiest_frequency(p, *run.structure), *hi};
  std::sort(freqs.begin(), freqs.end());
  freqs.erase(std::unique(freqs.begin(), freqs.end()), freqs.end());
  const int m = p.substeps;
  for (double f : freqs) {
    coupling::CoupledSystem system(*run.structure, beds, setups);  // from the settled beds, as a point
    const std::uint64_t spc = point_steps_per_cycle(f, run.time_step.dt * m);
    system.set_drive(f, run.info.amplitude, 1.0 / (f * static_cast<double>(spc)), m);
    system.start_from_linear_steady_state();
    // The warm-up of a point (the bed, carried rigidly at first, takes cycles to be thrown about:
    // the first cycles step faster than the shaken bed), then one block.
    const Clock warm;
    const auto warm_steps = static_cast<std::uint64_t>(std::ceil(p.rule.min_cycles)) * spc;
    for (std::uint64_t i = 0; i < warm_steps && (i % 16 != 0 || warm.wall() < kTrialWarmSeconds); ++i) system.step();
    const Clock timed;
    const auto timed_steps = static_cast<std::uint64_t>(std::max(1.0, std::floor(p.rule.block_cycles))) * spc;
    std::uint64_t n = 0;
    for (; n < timed_steps && (n % 16 != 0 || timed.wall() < kTrialSeconds); ++n) system.step();
    t.points.push_back({f, n * static_cast<std::uint64_t>(m), timed.wall(), timed.cpu()});
  }
  t.done = t.spheres > 0 && !t.points.empty();
  for (const auto& q : t.points) t.done = t.done && q.steps > 0;
  return t;
}

}  // namespace

dem::DamperSetup trial_setup(const dem::DamperSetup& d, std::size_t max_spheres) {
  if (d.radii.size() <= max_spheres) return d;
  dem::DamperSetup t;  // every field but the radii (5e7 of them are 400 MB)
  t.name = d.name;
  t.rest_center = d.rest_center;
  t.rest_rotation = d.rest_rotation;
  t.density = d.density;
  t.particle_material = d.particle_material;
  t.wall_material = d.wall_material;
  t.contacts = d.contacts;
  t.fill = d.fill;
  const double d_max = 2.0 * *std::max_element(d.radii.begin(), d.radii.end());
  const double s = std::cbrt(static_cast<double>(max_spheres) / static_cast<double>(d.radii.size()));
  const Vec3 h = d.geometry.half_extent();
  auto scaled = [&](double x) { return std::max(x * s, std::min(x, 1.5 * d_max)); };
  const Vec3 h2{scaled(h.x), scaled(h.y), scaled(h.z)};
  t.geometry = d.geometry.shape() == dem::CavityShape::Box ? dem::CavityGeometry::box(2.0 * h2)
                                                            : dem::CavityGeometry::cylinder(2.0 * h2.x, 2.0 * h2.z);
  const double ratio = t.geometry.volume() / d.geometry.volume();
  const auto n = static_cast<std::size_t>(std::min(static_cast<double>(max_spheres),
                                                   std::floor(ratio * static_cast<double>(d.radii.size()))));
  t.radii.assign(d.radii.begin(), d.radii.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(n, 1)));
  t.requested_count = t.radii.size();
  return t;
}

namespace {
// Seconds per particle-step at f from the trial points' `seconds` (linear between them).
template <class Seconds>
double per_particle_step(const SteppingTrial& t, double f, Seconds seconds) {
  if (!t.done) return 0.0;
  auto tau = [&](const TrialPoint& q) {
    return seconds(q) / (static_cast<double>(q.steps) * static_cast<double>(t.spheres));
  };
  const auto& pts = t.points;
  if (f <= pts.front().frequency) return tau(pts.front());
  if (f >= pts.back().frequency) return tau(pts.back());
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (f <= pts[i].frequency) {
      const double w = (f - pts[i - 1].frequency) / (pts[i].frequency - pts[i - 1].frequency);
      return (1.0 - w) * tau(pts[i - 1]) + w * tau(pts[i]);
    }
  return tau(pts.back());
}
}  // namespace

double SteppingTrial::wall_per_particle_step(double frequency) const {
  return per_particle_step(*this, frequency, [](const TrialPoint& q) { return q.wall_seconds; });
}

double SteppingTrial::cpu_per_particle_step(double frequency) const {
  return per_particle_step(*this, frequency, [](const TrialPoint& q) { return q.cpu_seconds; });
}

double schedule_wall_time(const std::vector<std::size_t>& order, const std::vector<double>& task_seconds,
                          const std::vector<std::size_t>& task_run, const std::vector<double>& fill_seconds,
                          int workers) {
  std::vector<double> free_at(static_cast<std::size_t>(std::max(1, workers)), 0.0);
  std::vector<double> filled_at(fill_seconds.size(), -1.0);  // < 0: not filled yet
  double end = 0.0;
  for (std::size_t t : order) {
    auto w = std::min_element(free_at.begin(), free_at.end());
    const std::size_t r = task_run[t];
    double start = *w;
    if (filled_at[r] < 0.0) {
      filled_at[r] = start + fill_seconds[r];
      start = filled_at[r];
    } else {
      start = std::max(start, filled_at[r]);
    }
    *w = start + task_seconds[t];
    end = std::max(end, *w);
  }
  return end;
}

RunEstimate estimate_frf_run(const config::CaseConfig& c, const FrfPreparation& p, int workers) {
  RunEstimate e;
  e.workers = std::max(1, workers);
  e.expected_cycles = expected_point_cycles(p.rule);
  e.max_cycles = max_point_cycles(p.rule);
  e.trial = run_trial(c, p);
  const SteppingTrial& t = e.trial;
  const std::size_t ppr = p.points_per_run(), nf = p.frequencies.size();

  // Fills, per run: the trial's fill scaled by spheres and by the step.
  std::vector<double> fill_cpu(p.runs.size(), 0.0);
  e.run_fill_wall.assign(p.runs.size(), 0.0);
  if (t.done) {
    const PreparedRun& tr = p.runs[t.run];
    for (std::size_t k = 0; k < p.runs.size(); ++k) {
      const PreparedRun& r = p.runs[k];
      if (r.empty) continue;
      const double scale = static_cast<double>(r.particles) / static_cast<double>(t.spheres) * tr.time_step.dt /
                           r.time_step.dt;
      e.run_fill_wall[k] = t.fill_wall_seconds * scale;
      fill_cpu[k] = t.fill_cpu_seconds * scale;
      e.fill_cpu += fill_cpu[k];
    }
  }

  // Points, each at the trial's rate for its frequency.
  std::vector<double> task_max_wall;
  std::vector<std::size_t> task_run;
  for (const PreparedTask& task : p.tasks) {
    const std::size_t k = task.points.front() / std::max<std::size_t>(1, ppr);
    const PreparedRun& run = p.runs[k];
    const double n = static_cast<double>(run.particles);
    task_run.push_back(k);
    e.steps += task.steps;
    e.max_steps += task.max_steps;
    e.particle_steps += static_cast<double>(task.steps) * n;
    e.max_particle_steps += static_cast<double>(task.max_steps) * n;
    double wall = 0.0, max_wall = 0.0;
    for (std::size_t point : task.points) {
      if (run.empty) continue;
      if (point % ppr >= nf) {
        // A refinement slot: its frequency is planned when it runs, near the peak; the expected
        // figures leave it out (most runs resolve with few or none), the bound counts it in full
        // at the busiest trial frequency's rate.
        const double fb = t.points.size() > 1 ? t.points[1].frequency : p.frequencies[nf / 2];
        const std::uint64_t most_steps = max_point_steps(fb, run.time_step.dt, p.substeps, p.rule);
        const double most = static_cast<double>(most_steps) * n;
        e.max_steps += most_steps;
        e.max_particle_steps += most;
        max_wall += most * t.wall_per_particle_step(fb);
        e.max_points_cpu += most * t.cpu_per_particle_step(fb);
        continue;
      }
      const double f = p.frequencies[point % ppr];
      const double steps = static_cast<double>(expected_point_steps(f, run.time_step.dt, p.substeps, p.rule)) * n;
      const double most = static_cast<double>(max_point_steps(f, run.time_step.dt, p.substeps, p.rule)) * n;
      wall += steps * t.wall_per_particle_step(f);
      max_wall += most * t.wall_per_particle_step(f);
      e.points_cpu += steps * t.cpu_per_particle_step(f);
      e.max_points_cpu += most * t.cpu_per_particle_step(f);
    }
    e.task_wall.push_back(wall);
    task_max_wall.push_back(max_wall);
  }
  const std::vector<std::size_t> order = longest_first(p.study_tasks());
  e.wall = schedule_wall_time(order, e.task_wall, task_run, e.run_fill_wall, e.workers);
  e.max_wall = schedule_wall_time(order, task_max_wall, task_run, e.run_fill_wall, e.workers);
  for (double w : e.task_wall) e.longest_task_wall = std::max(e.longest_task_wall, w);
  return e;
}

}  // namespace pdamp::study
