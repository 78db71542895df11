// `pdamp check` and `pdamp run` prepare a frequency-response study through one function
// (prepare_frf_study): the time step of every run, its tasks and their expected steps that check
// reports and estimates from are those the run steps with; and the step model (expected: warm-up
// and two blocks; at most: every block up to max_cycles) is what the stepper really does.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/study/case_check.hpp"
#include "pdamp/study/frf_preparation.hpp"
#include "pdamp/study/frf_study.hpp"
#include "pdamp/study/run_estimate.hpp"

namespace pdamp::study {
namespace {

// An SDOF carrying a box of spheres: the empty box and two counts, three frequencies, two DEM
// steps per structure step (the step count of a point is then m x structure steps per cycle).
std::string sdof_case(double tolerance) {
  return fmt::format(R"(
[structure]
kind = "sdof"
sdof = {{ mass = 0.5, stiffness = 7895.6835, damping_ratio = 0.02, axis = "z" }}
[[damper]]
cavity = {{ shape = "box", size = [0.012, 0.012, 0.012] }}
attachment = {{ mass = 0.05 }}
particles = {{ diameter = 0.002, youngs_modulus = 2.0e8, count = 20 }}
[excitation]
kind = "force"
point = [0, 0, 0]
amplitude = 2.0
[sweep]
frequencies = [17.0, 20.0, 23.5]
mode = "independent"
min_cycles = 3
block_cycles = 2
max_cycles = 11
tolerance = {}
[[response]]
point = [0, 0, 0]
[study]
count = [0, 12, 20]
[run]
gravity = [0, 0, -9.81]
seed = 3
dem_substeps = 2
)",
                     tolerance);
}

TEST(FrfPreparation, CheckReportsTheTasksAndStepsTheRunUses) {
  const config::CaseConfig c = config::read_case_text(sdof_case(0.5), "case.toml");
  FrfStudyOptions o;
  o.jobs = 1;
  o.quiet = true;
  o.plot = false;
  FrfStudy study(c, o);
  // What check prepares, independently of the study object.
  const FrfPreparation check_prep = prepare_frf_study(c);
  ASSERT_EQ(study.tasks().size(), check_prep.tasks.size());
  std::uint64_t steps = 0;
  for (std::size_t t = 0; t < study.tasks().size(); ++t) {
    EXPECT_EQ(study.tasks()[t].points, check_prep.tasks[t].points) << "task " << t;
    EXPECT_EQ(study.tasks()[t].cost, check_prep.tasks[t].cost) << "task " << t;
    EXPECT_EQ(study.task_steps(t), check_prep.tasks[t].steps) << "task " << t;
    steps += study.task_steps(t);
  }
  // The linear case has no steps; the others: 3 frequencies x (3 + 2 x 2 cycles) x N x 2 each.
  EXPECT_GT(steps, 0u);
  const std::string report = check_case(c);
  EXPECT_NE(report.find(fmt::format("{} task(s), {} DEM steps expected", study.tasks().size(), steps)),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("assumes 7 cycles per point"), std::string::npos) << report;

  // The run: every run's step is the one check prepared, and every point took the steps of the
  // model for the blocks it ran (exactly the expected count when steady after two blocks).
  run_all_tasks(study, 1, true);
  const FrfStudyResult r = study.finish(0.0);
  ASSERT_EQ(r.cases.size(), check_prep.runs.size());
  std::size_t two_block_points = 0;
  for (std::size_t k = 0; k < r.cases.size(); ++k) {
    const PreparedRun& pr = check_prep.runs[k];
    if (pr.empty) continue;
    EXPECT_EQ(r.cases[k].time_step.dt, pr.time_step.dt) << "run " << k;
    for (std::size_t i = 0; i < r.cases[k].points.size(); ++i) {
      const FrequencyPointResult& p = r.cases[k].points[i];
      const double f = check_prep.frequencies[i];
      const std::uint64_t spc = point_steps_per_cycle(f, 2.0 * pr.time_step.dt);
      EXPECT_EQ(p.steps, (3u + 2u * static_cast<std::uint64_t>(p.blocks)) * spc * 2u) << "run " << k << " point " << i;
      EXPECT_LE(p.steps, max_point_steps(f, pr.time_step.dt, 2, check_prep.rule));
      if (p.blocks == 2) {
        ++two_block_points;
        EXPECT_EQ(p.steps, expected_point_steps(f, pr.time_step.dt, 2, check_prep.rule));
      }
    }
  }
  // A tolerance of 50 % between 2-cycle blocks is met at the first comparison by most points.
  EXPECT_GT(two_block_points, 0u);
}

TEST(FrfPreparation, AnUnsettledPointRunsTheLargestStepCount) {
  // A tolerance no chaotic bed meets: every point runs its warm-up and (11 - 3) / 2 = 4 blocks.
  const config::CaseConfig c = config::read_case_text(sdof_case(1e-12), "case.toml", {"study.count=[20]"});
  const FrfPreparation prep = prepare_frf_study(c);
  EXPECT_EQ(max_point_cycles(prep.rule), 11.0);
  EXPECT_EQ(expected_point_cycles(prep.rule), 7.0);
  const FrfStudyResult r = run_frf_study(c, FrfStudyOptions{.jobs = 1, .quiet = true, .plot = false});
  for (std::size_t i = 0; i < r.cases[0].points.size(); ++i) {
    const FrequencyPointResult& p = r.cases[0].points[i];
    EXPECT_FALSE(p.settled);
    EXPECT_EQ(p.steps, max_point_steps(prep.frequencies[i], prep.runs[0].time_step.dt, 2, prep.rule));
    EXPECT_EQ(p.steps, prep.tasks[i].max_steps);
  }
}

TEST(RunEstimate, TasksAreScheduledLongestFirstAndWaitForTheirRunsFill) {
  // Two workers; run 0 (fill 1 s) has tasks of 4 s and 3 s, run 1 (fill 2 s) one of 2 s.
  // Worker A: fill run 0 (0-1), task 0 (1-5). Worker B: task 1 needs run 0, waits for its fill
  // (to 1), runs 1-4; then task 2: fill run 1 (4-6) and run it (6-8). End 8 s.
  const std::vector<double> tasks = {4.0, 3.0, 2.0}, fills = {1.0, 2.0};
  const std::vector<std::size_t> run = {0, 0, 1}, order = {0, 1, 2};
  EXPECT_DOUBLE_EQ(schedule_wall_time(order, tasks, run, fills, 2), 8.0);
  // One worker: everything in a row, 1 + 4 + 3 + 2 + 2 = 12 s.
  EXPECT_DOUBLE_EQ(schedule_wall_time(order, tasks, run, fills, 1), 12.0);
}

}  // namespace
}  // namespace pdamp::study
