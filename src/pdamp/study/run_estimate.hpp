#pragma once
// How long `pdamp run` will take on a frequency-response study, from its preparation
// (frf_preparation.hpp: the same time steps, settling plan, tasks and expected steps the run
// uses) and one bounded trial of the real stepper on the real bed.
//
// Trial: the run with the most spheres has its beds poured and settled (dem::fill_cavity, the
// run's own fill) and is then stepped coupled to its structure (coupling::CoupledSystem, the
// step every point takes) at the lowest sweep frequency, the one of the largest linear response
// and the highest, each from the settled beds and the linear steady state, as a point starts:
// the warm-up of a point untimed (ceil(sweep.min_cycles) cycles: the bed,
// carried rigidly at first, takes cycles to be thrown about, and the first cycles step about
// three times faster than the shaken bed), then one block (sweep.block_cycles) timed.
// Bounded: a bed of more than kTrialSpheres spheres is replaced by kTrialSpheres of them in a
// cavity scaled down by the same volume ratio (trial_setup: the same fill fraction); the warm-up
// stops after kTrialWarmSeconds and the timed stepping after kTrialSeconds of wall time. Both wall time and this thread's CPU time are
// measured: wall time under the machine's present load, CPU time without it.
// Model, per run r with n_r spheres and step dt_r:
//   stepping  t = steps x n_r x tau(f),  tau = trial time / (trial steps x trial spheres) at the
//             trial frequencies, linear in f between them (the cost of a step is linear in the
//             sphere count, the structure's part is small; it depends on how the bed moves:
//             1.3e7 to 2.5e7 particle-steps per CPU-second over the quickstart's sweep);
//   fill      t = t_fill,trial x (n_r / n_trial) x (dt_trial / dt_r)
//             (the simulated settling time is set by gravity and the bed, not by dt).
// Steps per point: the preparation's expected count, the fewest the steady-state rule allows
// (ceil(min_cycles) + 2 block_cycles cycles); at most: every point to max_cycles.
// Wall time on J workers: the tasks handed out longest first to the worker free first (as the
// runner does); a run's fill is made by the first task of that run, a second task of the same
// run waits for it. Not counted: building the structures, writing tables and plots.
#include <cstdint>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/study/frf_preparation.hpp"

namespace pdamp::study {

inline constexpr std::size_t kTrialSpheres = 1000;
inline constexpr double kTrialWarmSeconds = 1.5;  // per trial frequency
inline constexpr double kTrialSeconds = 1.0;      // per trial frequency

// The damper as a bounded trial builds it: at most `max_spheres` of its spheres in its cavity
// scaled down by the same volume ratio (a dimension not below three of its largest spheres).
dem::DamperSetup trial_setup(const dem::DamperSetup& d, std::size_t max_spheres);

// One trial frequency: DEM steps timed, their wall and CPU seconds.
struct TrialPoint {
  double frequency = 0.0;  // Hz
  std::uint64_t steps = 0;
  double wall_seconds = 0.0, cpu_seconds = 0.0;
};

struct SteppingTrial {
  bool done = false;              // false: every run is linear (nothing to step)
  std::size_t run = 0;            // the run whose beds were used
  std::size_t spheres = 0;        // in the trial beds
  bool scaled = false;            // cavity scaled down (more than kTrialSpheres spheres)
  std::vector<TrialPoint> points;  // by frequency: the lowest, the busiest, the highest of the sweep
  std::uint64_t fill_steps = 0;   // of pouring and settling
  double fill_wall_seconds = 0.0, fill_cpu_seconds = 0.0;
  // Seconds per particle-step at `frequency`: linear between the trial frequencies, constant
  // beyond them (a calm bed off resonance keeps more contacts than the shaken one at the peak).
  double wall_per_particle_step(double frequency) const;
  double cpu_per_particle_step(double frequency) const;
};

struct RunEstimate {
  SteppingTrial trial;
  int workers = 1;
  double expected_cycles = 0.0, max_cycles = 0.0;   // per point (frf_preparation.hpp)
  std::uint64_t steps = 0, max_steps = 0;           // DEM steps of all points
  double particle_steps = 0.0, max_particle_steps = 0.0;
  // CPU seconds (trial CPU rates) and wall seconds (trial wall rates, scheduled on `workers`).
  double fill_cpu = 0.0, points_cpu = 0.0, max_points_cpu = 0.0;
  double wall = 0.0, max_wall = 0.0;
  double longest_task_wall = 0.0;
  std::vector<double> run_fill_wall;   // per run
  std::vector<double> task_wall;       // per task, expected
};

// Runs the trial (bounded as above) and the model over the preparation's runs and tasks.
RunEstimate estimate_frf_run(const config::CaseConfig& c, const FrfPreparation& p, int workers);

// The wall time of `task_seconds` (run `task_run[i]`) on `workers`, handed out in `order`, each
// run's fill (`fill_seconds`) made by its first task. Returns the finishing time of the last.
double schedule_wall_time(const std::vector<std::size_t>& order, const std::vector<double>& task_seconds,
                          const std::vector<std::size_t>& task_run, const std::vector<double>& fill_seconds,
                          int workers);

}  // namespace pdamp::study
