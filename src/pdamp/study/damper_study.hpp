#pragma once
// The isolated-damper sweep: every (amplitude, frequency) point of a prescribed-motion case, run
// to steady state from the settled bed of each fill seed (run.fill_seeds: seeds run.seed,
// run.seed + 1, ...), spread over worker threads. The study produces results (point_study.hpp);
// the writer (io/damper_tables.hpp, io/study_output.hpp) turns them into damper.csv (one row per
// seed and point), damper_summary.csv (one row per point: mean, sample standard deviation and K
// over the seeds), summary.json, the resolved configuration, a run manifest and a plot.
#include <cstdint>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/study/isolated_damper.hpp"
#include "pdamp/study/point_study.hpp"
#include "pdamp/study/sample_statistics.hpp"

namespace pdamp::study {

struct DamperStudyOptions {
  int jobs = 0;        // 0 = from the config / all cores
  bool quiet = false;  // no progress line
  bool plot = true;
  // Time histories and ParaView files of the points (output.time_history, output.vtk_every);
  // none: not recorded.
  std::function<std::unique_ptr<DrivePointObserver>(std::size_t point_index)> observer;
};

// One drive point over the fill seeds.
struct DamperPointSummary {
  DrivePoint drive;
  double acceleration_ratio = 0.0;
  std::size_t seeds = 0;  // K
  SampleStatistic dissipated_power, drive_power, force_amplitude, force_phase, effective_mass,
      effective_mass_ratio, effective_damping, loss_factor;
  bool all_settled = true;
};

struct DamperStudyResult {
  std::vector<PreparedDampers> prepared;    // one per fill seed
  std::vector<DamperPointResult> points;    // seed-major; per seed amplitude-major, frequency-minor
  std::vector<DamperPointSummary> summary;  // per drive point, over the seeds
  double wall_seconds = 0.0;
};

// The study as points and tasks (point_study.hpp): one task per (fill seed, drive point).
// Construction fills and settles the beds of every seed.
class DamperStudy : public PointStudy {
 public:
  DamperStudy(const config::CaseConfig& c, const DamperStudyOptions& options);

  std::string point_label(std::size_t point) const override;
  std::string point_identity(std::size_t point) const override;
  std::uint64_t task_steps(std::size_t task) const override;
  int jobs() const { return jobs_; }
  // The whole result, once every point is in (complete()).
  DamperStudyResult finish(double wall_seconds) const;
  const std::vector<PreparedDampers>& prepared() const { return r_.prepared; }

 protected:
  void run_task(std::size_t task, const TaskContext& context) override;
  void store(std::size_t point, std::string_view payload) override;

 private:
  const config::CaseConfig& c_;
  DamperStudyOptions options_;
  int jobs_ = 1;
  std::vector<DrivePoint> drive_;
  IsolatedDamperOptions point_options_;
  DamperStudyResult r_;
};

// Runs every point in this process (threads); writes no file.
DamperStudyResult run_damper_study(const config::CaseConfig& c, const DamperStudyOptions& options);

// The per-point summaries of `points` (seed-major, `points_per_seed` points per seed, the same
// drive points in the same order for every seed).
std::vector<DamperPointSummary> summarise_over_seeds(const std::vector<DamperPointResult>& points,
                                                     std::size_t points_per_seed);

// Text block with the derived quantities of a case (used by `pdamp check` and at run start).
std::string describe_prepared(const config::CaseConfig& c, const std::vector<PreparedDampers>& p);

}  // namespace pdamp::study
