#include "pdamp/study/case_check.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <thread>

#include <unistd.h>

#include "pdamp/dem/cavity_overlap.hpp"
#include "pdamp/core/progress.hpp"
#include "pdamp/coupling/coupled_structure.hpp"
#include "pdamp/core/parallel.hpp"
#include "pdamp/study/frequency_point.hpp"
#include "pdamp/study/frf_preparation.hpp"
#include "pdamp/study/run_estimate.hpp"
#include "pdamp/study/isolated_damper.hpp"
#include "pdamp/study/study_cases.hpp"
#include "pdamp/study/sweep_warnings.hpp"

namespace pdamp::study {

namespace {

// "1, 2, 3" (or "1 .. 8" for many consecutive seeds, "3, 17, 40, 41, ..., 99" for a long list).
std::string seed_list(const config::RunConfig& run) {
  const auto seeds = fill_seeds(run);
  if (seeds.size() > 4 && seeds.back() - seeds.front() == seeds.size() - 1)
    return fmt::format("{} .. {}", seeds.front(), seeds.back());
  if (seeds.size() > 5)
    return fmt::format("{}, ..., {}", fmt::join(seeds.begin(), seeds.begin() + 4, ", "), seeds.back());
  return fmt::format("{}", fmt::join(seeds, ", "));
}

// The trial that measures the speed is bounded in size and time whatever the case asks for: at
// most kBedTrialSpheres spheres (trial_setup; the rate per particle-step hardly depends on the count,
// the cost of a step being linear in it), a fall into contact of at most
// 30 ms simulated, 20000 steps or 2 s of wall time, then 200 timed steps or 2 s. `pdamp check` on
// 5e7 spheres took minutes and gigabytes when the whole bed was built.
constexpr std::size_t kBedTrialSpheres = 4000;
constexpr double kTrialWallSeconds = 2.0;

// Memory of a run: a sphere costs about kBytesPerSphere while it is stepped (its arrays, the
// neighbour list with its contact histories, the cell grid), measured as the growth of the peak
// resident size from 5 000 to 20 000 spheres (1.55 kB a sphere, release build); every worker
// thread steps its own copy of the bed.
constexpr double kBytesPerSphere = 1600.0;
constexpr double kBaseBytes = 16.0e6;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// "about 1.2 GB of memory (...)", with a warning when above this machine's memory.
std::string memory_line(std::size_t largest_bed, std::size_t workers) {
  const double bytes = kBaseBytes + kBytesPerSphere * static_cast<double>(largest_bed) * static_cast<double>(workers);
  const double phys = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  std::string s = fmt::format("peak memory about {:.3g} GB ({} spheres in the largest case x {} worker(s) x {:.2g} kB a "
                              "sphere)",
                              bytes * 1e-9, largest_bed, workers, kBytesPerSphere * 1e-3);
  if (phys > 0 && bytes > phys)
    s += fmt::format(" -- WARNING: more than this machine's {:.3g} GB; lower run.jobs or the sphere count", phys * 1e-9);
  return s + "\n";
}

std::string seconds(double t) { return Progress::format_duration(t); }

std::string check_coupled(const config::CaseConfig& c) {
  std::string s = fmt::format("{}: valid\n", c.source_file);
  // The preparation `pdamp run` makes (FrfStudy): structures, time steps, settling, tasks.
  const FrfPreparation prep = prepare_frf_study(c);
  const coupling::CoupledStructure& st = prep.base_structure();
  s += fmt::format("structure: {}\n", st.source);
  for (const auto& w : st.warnings) s += fmt::format("  warning: {}\n", w);
  for (const auto& line : st.summary) s += fmt::format("  {}\n", line);
  s += st.quality;
  for (const auto& n : st.notes) s += n + "\n";
  s += fmt::format("structure: {} nodes, {} modes kept:", st.model.num_nodes(), st.num_modes());
  for (int k = 0; k < st.num_modes(); ++k) s += fmt::format(" {:.5g}", st.modes.omega[k] / (2 * 3.14159265358979323846));
  s += " Hz\n";
  double max_amplitude = 0.0;
  for (const auto& r : prep.runs) max_amplitude = std::max(max_amplitude, std::abs(r.info.amplitude));
  for (const auto& w : sweep_warnings(c, st, max_amplitude)) s += w + "\n";
  const std::size_t seeds = prep.seeds.size();
  s += fmt::format("{} case(s) x {} fill seed(s) ({}) = {} runs, x {} frequencies ({}), {} response point(s)\n",
                   prep.runs.size() / seeds, seeds, seed_list(c.run), prep.runs.size(), prep.frequencies.size(),
                   prep.continuation ? "continuation sweep" : "independent points", c.responses.size());
  if (prep.refine_slots > 0)
    s += fmt::format("refinement: up to {} more points per run {} (sweep.refine_points, to sweep.refine_tolerance = "
                     "{:g}); the estimate below counts the requested frequencies, its bound (at most) every slot too\n",
                     prep.refine_slots,
                     prep.continuation ? "bisecting where its branch jumps" : "around its peak and half-power points",
                     c.sweep.refine_tolerance);
  const auto [fmin, fmax] = std::minmax_element(prep.frequencies.begin(), prep.frequencies.end());
  std::size_t largest_case = 0;
  for (const PreparedRun& run : prep.runs) {
    if (run.seed_index != 0) continue;  // one line per case (its first fill seed)
    std::string params;
    for (const auto& [name, v] : run.info.values) params += fmt::format("{} = {:.4g}, ", name, v);
    if (run.empty) {
      s += fmt::format("  case {}: {}no particles: linear response\n", run.info.index, params);
      continue;
    }
    largest_case = std::max(largest_case, run.particles);
    const dem::TimeStepReport& ts = run.time_step;
    const double m = static_cast<double>(prep.substeps);
    s += fmt::format("  case {}: {}{} spheres, dt {:.4g} s (Rayleigh {:.4g} s, contact {:.4g} s at {:.3g} m/s), "
                     "{}-{} steps per cycle; settling at most {} steps ({:g} s)\n",
                     run.info.index, params, run.particles, ts.dt, ts.rayleigh, ts.contact_duration,
                     ts.max_impact_speed, point_steps_per_cycle(*fmax, ts.dt * m) * prep.substeps,
                     point_steps_per_cycle(*fmin, ts.dt * m) * prep.substeps, run.settle.max_steps,
                     run.settle.time_limit);
    for (const auto& d : run.setups)
      if (!d.radii.empty()) s += fmt::format("    {}: {}\n", d.name, dem::describe_planned_fill(d.geometry, d.radii, d.fill));
  }
  for (const PreparedRun& run : prep.runs) largest_case = std::max(largest_case, run.particles);

  // Run time: the preparation's tasks and steps, at the rate of a trial of the real stepper.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = resolve_jobs(0, c.run.jobs);
  const RunEstimate e = estimate_frf_run(c, prep, jobs);
  const SteadyStateRule& rule = prep.rule;
  s += fmt::format("run time: {} task(s), {} DEM steps expected ({:.4g} particle-steps); assumes {:g} cycles per point "
                   "(sweep.min_cycles {:g} + 2 blocks of {:g}: the fewest the steady-state rule allows), at most {:g} "
                   "(sweep.max_cycles)\n",
                   prep.tasks.size(), e.steps, e.particle_steps, e.expected_cycles, std::ceil(rule.min_cycles),
                   std::floor(rule.block_cycles), e.max_cycles);
  if (!e.trial.done) {
    s += "run time: every run is linear (no particles): seconds\n";
  } else {
    const SteppingTrial& t = e.trial;
    const PreparedRun& tr = prep.runs[t.run];
    std::string at;
    for (const TrialPoint& q : t.points)
      at += fmt::format("{}{:.5g} Hz: {} steps in {:.3g} s wall, {:.3g} s CPU ({:.3g} particle-steps per CPU-second)",
                        at.empty() ? "" : "; ", q.frequency, q.steps, q.wall_seconds, q.cpu_seconds,
                        static_cast<double>(q.steps) * static_cast<double>(t.spheres) / q.cpu_seconds);
    s += fmt::format("trial of case {} ({} spheres{}): poured and settled in {:.3g} s ({} steps), then coupled at {}\n",
                     tr.info.index, t.spheres, t.scaled ? ", in a cavity scaled down to that count" : "",
                     t.fill_wall_seconds, t.fill_steps, at);
    s += fmt::format("estimated run time on {} worker(s) ({} cores): about {} (fill and settle {} CPU, points {} CPU; "
                     "longest task {}), at most {} if every point runs to sweep.max_cycles{}; {} CPU in all\n",
                     e.workers, cores, seconds(e.wall), seconds(e.fill_cpu), seconds(e.points_cpu),
                     seconds(e.longest_task_wall), seconds(e.max_wall),
                     prep.refine_slots > 0 ? " and refinement takes every slot" : "", seconds(e.fill_cpu + e.points_cpu));
  }
  s += memory_line(largest_case, std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(jobs),
                                                                                 prep.runs.size())));
  return s;
}

}  // namespace

std::string check_case(const config::CaseConfig& c) {
  if (c.coupled()) return check_coupled(c);
  std::string s = fmt::format("{}: valid\n", c.source_file);
  Rng rng(c.run.seed);
  std::vector<dem::DamperSetup> setups;
  for (std::size_t k = 0; k < c.dampers.size(); ++k) setups.push_back(dem::make_damper_setup(c.dampers[k], k, rng));
  dem::require_separate_cavities(setups, c.dampers);
  const double v_drive = max_drive_velocity(c, setups);
  const double v_max = c.run.max_impact_speed.value_or(dem::default_impact_speed(setups, v_drive, c.run.gravity));
  const dem::TimeStepReport ts = dem::choose_time_step(c.run, setups, v_max, c.source_file);
  require_drive_resolved(c, ts.dt);
  std::size_t particles = 0, largest_bed = 0;
  double rate = 0.0;  // particle-steps per second
  for (const auto& d : setups) {
    double mass = 0.0;
    for (double r : d.radii) mass += d.density * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
    s += fmt::format("{}: {}, volume {:.4g} m^3; {} spheres, particle mass {:.4g} kg\n", d.name, d.geometry.describe(),
                     d.geometry.volume(), d.radii.size(), mass);
    dem::require_capacity(d.geometry, d.radii, d.fill, fmt::format("{}: {}.particles", c.source_file, d.name));
    if (!d.radii.empty()) s += fmt::format("  {}\n", dem::describe_planned_fill(d.geometry, d.radii, d.fill));
    const dem::DamperSetup t = trial_setup(d, kBedTrialSpheres);
    dem::ParticleBed bed = dem::make_bed(t, c.run.gravity);
    dem::insert_particles(bed, t.radii, t.density, c.run.gravity, rng, fmt::format("{}: {}.particles", c.source_file, d.name));
    particles += d.radii.size();
    largest_bed = std::max(largest_bed, d.radii.size());
    if (!d.radii.empty()) {
      bed.prepare(bed.pose(), ts.dt);
      const auto t0 = std::chrono::steady_clock::now();
      int n = 0;
      for (; n < 200 && (n % 16 != 0 || seconds_since(t0) < kTrialWallSeconds); ++n) bed.step(ts.dt, bed.pose());
      const double sec = seconds_since(t0);
      rate = sec > 0 ? static_cast<double>(n) * static_cast<double>(bed.particles().size()) / sec : 0.0;
    }
  }
  s += fmt::format("Rayleigh step {:.4g} s; Hertz contact duration {:.4g} s at {:.3g} m/s; dt {:.4g} s "
                   "(safe limit {:.4g} s: {}){}\n",
                   ts.rayleigh, ts.contact_duration, ts.max_impact_speed, ts.dt, ts.limit, ts.limiting_rule,
                   ts.safe ? "" : " -- UNSAFE, forced");
  if (c.structure.kind == config::StructureKind::Prescribed && ts.dt > 0) {
    IsolatedDamperOptions o;
    o.rule = steady_state_rule(c.sweep);
    const std::size_t seeds = fill_seeds(c.run).size(), points = c.structure.prescribed.points().size();
    // Sums in double: one point's count is below 1e16 (dem::kMaxStepsPerCycle), their sum over
    // points and seeds need not fit 64 bits.
    double steps = 0, steps_max = 0;
    for (const auto& pt : c.structure.prescribed.points()) {
      steps += static_cast<double>(drive_point_steps(ts.dt, {pt.amplitude, pt.frequency}, o));
      steps_max += static_cast<double>(drive_point_max_steps(ts.dt, {pt.amplitude, pt.frequency}, o));
    }
    steps *= static_cast<double>(seeds);
    steps_max *= static_cast<double>(seeds);
    for (double f : c.structure.prescribed.frequencies)
      s += fmt::format("  {:8.4g} Hz: {:.0f} steps per cycle\n", f, std::ceil(1.0 / (f * ts.dt)));
    s += fmt::format("steady state: {:g} cycles, then blocks of {:g} cycles until power and |F1| change by at most "
                     "{:g} between blocks, at most {:g} cycles\n",
                     o.rule.min_cycles, o.rule.block_cycles, o.rule.tolerance, o.rule.max_cycles);
    s += fmt::format("{} drive points x {} fill seed(s) ({}) = {} runs\n", points, seeds, seed_list(c.run),
                     points * seeds);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    auto time = [&](double n) {
      return rate > 0 ? n * static_cast<double>(particles) / rate : 0.0;
    };
    s += fmt::format("{:.0f} steps if every point is steady after two blocks, at most {:.0f}; estimated run time {} on one "
                     "core, about {} on {} cores, at most {} (settling not included)\n",
                     steps, steps_max, Progress::format_duration(time(steps)),
                     Progress::format_duration(time(steps) / cores), cores,
                     Progress::format_duration(time(steps_max) / cores));
    // Filling and settling: every fill seed pours and settles its bed once, for at most
    // run.settle_time_limit of simulated time (pouring batches included).
    const double settle_steps = std::ceil(c.run.settle_time_limit / ts.dt);
    s += fmt::format("filling and settling: at most {:.0f} steps per fill (run.settle_time_limit = {:g} s), x {} fill(s): "
                     "at most {} on one core\n",
                     settle_steps, c.run.settle_time_limit, seeds,
                     Progress::format_duration(time(settle_steps * static_cast<double>(seeds))));
    const std::size_t jobs = c.run.jobs > 0 ? static_cast<std::size_t>(c.run.jobs) : cores;
    s += memory_line(largest_bed, std::max<std::size_t>(1, std::min(jobs, points * seeds)));
  }
  return s;
}

}  // namespace pdamp::study
