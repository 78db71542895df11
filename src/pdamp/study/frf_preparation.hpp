#pragma once
// The preparation of a frequency-response study, the one place where `pdamp run` (FrfStudy) and
// `pdamp check` (its run-time estimate) learn what a case will do: the structures, every run's
// DEM time step, how each run's fill is poured and settled, and the tasks with the steps each is
// expected to take. Nothing is filled or stepped here.
//
// Runs: every case on every fill seed (run.seed, run.seed + 1, ...), case-major. The structure is
// built once per cavity scale (the cavities' placement depends on their size). A run's time step
// comes from the empty structure's linear cavity speeds over the sweep (no fill needed).
// Steps of a frequency point (frequency_point.hpp): N = ceil(T / (m dt)) structure steps per
// cycle, m = run.dem_substeps DEM steps each; a point runs ceil(min_cycles) warm-up cycles then
// blocks of B = block_cycles until two successive blocks agree or one more block would pass
// max_cycles. Expected (the fewest the rule allows): ceil(min_cycles) + 2 B cycles, N m DEM
// steps each; at most: the warm-up and every block up to max_cycles.
// Settling plan of a run: each of its beds is poured and settled once (at the run's dt, at most
// run.settle_time_limit of simulated time, until the kinetic energy per sphere is below
// run.settle_kinetic_tolerance m g d); how many steps that takes is known only once it is done.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/coupling/coupled_structure.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/dem/time_step.hpp"
#include "pdamp/study/point_study.hpp"
#include "pdamp/study/steady_state.hpp"
#include "pdamp/study/study_cases.hpp"

namespace pdamp::study {

struct SettlePlan {
  double dt = 0.0;                  // s, the run's DEM step
  double time_limit = 0.0;          // s simulated, per bed
  double kinetic_tolerance = 0.0;   // KE per sphere / (m g d)
  std::uint64_t max_steps = 0;      // ceil(time_limit / dt), per bed
};

struct PreparedRun {
  StudyCase info;
  std::uint64_t seed = 0;
  std::size_t seed_index = 0;                // 0 .. K - 1
  std::vector<dem::DamperSetup> setups;
  const coupling::CoupledStructure* structure = nullptr;  // owned by the preparation
  bool empty = true;                         // no particle at all: linear response
  std::size_t particles = 0;
  dem::TimeStepReport time_step;             // not chosen for an empty run
  SettlePlan settle;
};

struct PreparedTask {
  std::vector<std::size_t> points;  // run in this order (point = run x frequencies + frequency)
  std::uint64_t steps = 0;          // expected DEM steps (0 for a linear run)
  std::uint64_t max_steps = 0;      // every point to max_cycles
  double cost = 0.0;                // expected particle-steps
  std::vector<std::size_t> after;   // tasks that must finish first (a refinement round's)
};

struct FrfPreparation {
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> parameters;  // varied parameter names (columns)
  std::vector<double> frequencies;      // the sweep, Hz
  bool continuation = false;
  SteadyStateRule rule;
  int substeps = 1;                     // run.dem_substeps
  std::map<double, std::unique_ptr<coupling::CoupledStructure>> structures;  // by cavity scale
  std::vector<PreparedRun> runs;        // case-major, fill seeds minor
  std::vector<PreparedTask> tasks;      // one per (run, frequency), or one per run (continuation);
                                        // then one per refinement slot (no steps expected: its
                                        // frequency is planned when it runs)
  std::size_t refine_slots = 0;         // per run (sweep.refine; continuation: inside the branch task)

  // The requested frequencies and the refinement slots: point = run x points_per_run + index.
  std::size_t points_per_run() const { return frequencies.size() + refine_slots; }
  const coupling::CoupledStructure& base_structure() const { return *structures.begin()->second; }
  // The tasks as the scheduler takes them.
  std::vector<StudyTask> study_tasks() const;
};

// Expected and largest DEM steps of one point at `frequency` (see above).
std::uint64_t expected_point_steps(double frequency, double dem_dt, int substeps, const SteadyStateRule& rule);
std::uint64_t max_point_steps(double frequency, double dem_dt, int substeps, const SteadyStateRule& rule);
// The cycles a point runs when it is steady after two blocks, and at most.
double expected_point_cycles(const SteadyStateRule& rule);
double max_point_cycles(const SteadyStateRule& rule);

// Builds everything above; throws InputError for a case that cannot run (overfull or overlapping
// cavities, unsafe step, a frequency with too few steps per cycle).
FrfPreparation prepare_frf_study(const config::CaseConfig& c);

}  // namespace pdamp::study
