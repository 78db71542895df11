#include "pdamp/study/frf_preparation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pdamp/dem/cavity_overlap.hpp"
#include "pdamp/study/frequency_point.hpp"
#include "pdamp/study/sweep_refinement.hpp"

namespace pdamp::study {

namespace {

double cavity_scale_of(const StudyCase& sc) {
  for (const auto& [name, v] : sc.values)
    if (name == "cavity_scale") return v;
  return 1.0;
}

// Whole cycles of the warm-up and of a block, as run_frequency_point counts them.
double warmup_cycles(const SteadyStateRule& rule) { return std::ceil(rule.min_cycles); }
double block_cycles(const SteadyStateRule& rule) { return std::floor(rule.block_cycles); }

// Blocks a point runs at most: the first always; another while it stays within max_cycles.
double max_blocks(const SteadyStateRule& rule) {
  const double room = std::ceil(rule.max_cycles) - warmup_cycles(rule);
  return std::max(1.0, std::floor(room / std::max(1.0, block_cycles(rule))));
}

std::uint64_t point_steps(double frequency, double dem_dt, int substeps, double cycles) {
  const auto m = static_cast<std::uint64_t>(std::max(1, substeps));
  return static_cast<std::uint64_t>(cycles) * point_steps_per_cycle(frequency, dem_dt * static_cast<double>(m)) * m;
}

}  // namespace

double expected_point_cycles(const SteadyStateRule& rule) {
  return warmup_cycles(rule) + std::min(2.0, max_blocks(rule)) * block_cycles(rule);
}

double max_point_cycles(const SteadyStateRule& rule) { return warmup_cycles(rule) + max_blocks(rule) * block_cycles(rule); }

std::uint64_t expected_point_steps(double frequency, double dem_dt, int substeps, const SteadyStateRule& rule) {
  return point_steps(frequency, dem_dt, substeps, expected_point_cycles(rule));
}

std::uint64_t max_point_steps(double frequency, double dem_dt, int substeps, const SteadyStateRule& rule) {
  return point_steps(frequency, dem_dt, substeps, max_point_cycles(rule));
}

std::vector<StudyTask> FrfPreparation::study_tasks() const {
  std::vector<StudyTask> out;
  for (const auto& t : tasks) out.push_back({t.points, t.cost, t.after});
  return out;
}

FrfPreparation prepare_frf_study(const config::CaseConfig& c) {
  FrfPreparation p;
  const std::vector<StudyCase> study_cases = expand_study(c);
  p.seeds = fill_seeds(c.run);
  p.parameters = study_parameter_names(c);
  p.frequencies = c.sweep.frequencies;
  p.continuation = c.sweep.mode != config::SweepConfig::Mode::Independent;
  p.rule = steady_state_rule(c.sweep);
  p.substeps = std::max(1, c.run.dem_substeps);

  // Runs: every case on every fill seed, case-major; one structure per cavity scale.
  for (const auto& sc : study_cases)
    for (std::size_t s = 0; s < p.seeds.size(); ++s) {
      PreparedRun run;
      run.info = sc;
      run.seed = p.seeds[s];
      run.seed_index = s;
      Rng rng(run.seed);
      for (std::size_t d = 0; d < sc.config.dampers.size(); ++d)
        run.setups.push_back(dem::make_damper_setup(sc.config.dampers[d], d, rng));
      dem::require_separate_cavities(run.setups, sc.config.dampers);
      auto& slot = p.structures[cavity_scale_of(sc)];
      if (!slot)
        slot = std::make_unique<coupling::CoupledStructure>(coupling::build_coupled_structure(sc.config, run.setups));
      run.structure = slot.get();
      for (const auto& d : run.setups) {
        run.empty = run.empty && d.radii.empty();
        run.particles += d.radii.size();
      }
      p.runs.push_back(std::move(run));
    }

  // The step of every run (from the empty structure's linear cavity speeds: no fill needed), and
  // how its beds are settled.
  for (auto& run : p.runs) {
    if (run.empty) continue;
    const config::RunConfig& rc = run.info.config.run;
    for (const auto& d : run.setups)
      dem::require_capacity(d.geometry, d.radii, d.fill,
                            fmt::format("{}: {}.particles (case {})", c.source_file, d.name, run.info.index));
    double v_cavity = 0.0;
    for (std::size_t d = 0; d < run.setups.size(); ++d)
      for (double f : p.frequencies)
        v_cavity = std::max(v_cavity, coupling::linear_cavity_speed(*run.structure, d, f) * run.info.amplitude);
    const double v_max = rc.max_impact_speed.value_or(dem::default_impact_speed(run.setups, v_cavity, rc.gravity));
    run.time_step = dem::choose_time_step(rc, run.setups, v_max, c.source_file);
    for (double f : p.frequencies)  // the structure's step: dem_substeps DEM steps
      dem::require_steps_per_cycle(run.time_step.dt * rc.dem_substeps, f, c.sweep.origin);
    run.settle = {run.time_step.dt, rc.settle_time_limit, rc.settle_kinetic_tolerance,
                  static_cast<std::uint64_t>(std::ceil(rc.settle_time_limit / run.time_step.dt))};
  }

  // The tasks: one per (run, frequency), or one per run for a continuation sweep (its refinement
  // slots inside it); otherwise one per refinement slot (sweep_refinement.hpp), in rounds of kRefineRoundPoints, each after its run's
  // requested points and earlier rounds, scheduled at the mean cost of the run's points.
  const std::size_t nf = p.frequencies.size();
  p.refine_slots = c.sweep.refine ? static_cast<std::size_t>(std::max(0, c.sweep.refine_points)) : 0;
  const std::size_t ppr = p.points_per_run();
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const PreparedRun& run = p.runs[k];
    const std::size_t first = p.tasks.size();
    auto add = [&](PreparedTask& t, std::size_t i) {
      t.points.push_back(k * ppr + i);
      if (run.empty) return;
      const std::uint64_t n = expected_point_steps(p.frequencies[i], run.time_step.dt, p.substeps, p.rule);
      t.steps += n;
      t.max_steps += max_point_steps(p.frequencies[i], run.time_step.dt, p.substeps, p.rule);
      t.cost += static_cast<double>(n) * static_cast<double>(run.particles);
    };
    if (p.continuation) {
      // The branch, then its refinement slots in the same task: each inserted point continues
      // from the branch's state at the point before it (branch_jumps.hpp), so they run on the
      // branch's worker, after its requested points; they are not in the step total.
      PreparedTask t;
      for (std::size_t i = 0; i < nf; ++i) add(t, i);
      for (std::size_t s = 0; s < p.refine_slots; ++s) t.points.push_back(k * ppr + nf + s);
      p.tasks.push_back(std::move(t));
      continue;
    } else {
      for (std::size_t i = 0; i < nf; ++i) {
        PreparedTask t;
        add(t, i);
        p.tasks.push_back(std::move(t));
      }
    }
    double mean_cost = 0.0;
    for (std::size_t t = first; t < p.tasks.size(); ++t) mean_cost += p.tasks[t].cost / static_cast<double>(nf);
    std::vector<std::size_t> before;
    for (std::size_t t = first; t < p.tasks.size(); ++t) before.push_back(t);
    for (std::size_t j = 0; j < p.refine_slots; j += kRefineRoundPoints) {
      const std::size_t round_first = p.tasks.size();
      for (std::size_t s = j; s < std::min(p.refine_slots, j + kRefineRoundPoints); ++s) {
        PreparedTask t;
        t.points.push_back(k * ppr + nf + s);
        t.cost = mean_cost;
        t.after = before;
        p.tasks.push_back(std::move(t));
      }
      for (std::size_t t = round_first; t < p.tasks.size(); ++t) before.push_back(t);
    }
  }
  return p;
}

}  // namespace pdamp::study
