#pragma once
// The main job: stepped-sine frequency-response studies of a finite-element structure carrying
// particle dampers, over the cases of a parameter study.
//
// Every case is run on run.fill_seeds fills (seeds run.seed, run.seed + 1, ...): a run is one case
// on one fill. For every run: fill and settle its dampers, choose the DEM step (the largest impact
// speed estimated from the empty structure's linear response at the cavities), then run every
// sweep frequency to steady state (frequency_point.hpp): independent points in parallel, or a
// continuation sweep (up or down) carrying the state from point to point. A case whose dampers
// hold no particle (fill ratio 0) is the empty structure: its response is the linear one.
// With checkpoints (run.checkpoint_cycles / checkpoint_minutes, when the runner keeps them) every
// point but the recorded one hands out its state on that schedule and when a stop is requested;
// a continuation branch also hands out, as each frequency finishes, the state the next one
// starts from, and continues at its first unfinished frequency when started again.
// Per case: the resonance (peak of the first response point), the peak reduction against the
// empty structure's linear peak at the same excitation amplitude, the half-power equivalent
// damping ratio, and the dissipated power and its split at resonance; over the runs of a case,
// the mean, the sample standard deviation and the number of fills K of each of these.
// Refinement (sweep.refine, independent sweeps): each run reserves sweep.refine_points extra
// point slots after its requested frequencies, in rounds of kRefineRoundPoints; a slot's
// frequency is planned (sweep_refinement.hpp) from the run's requested points and its earlier
// rounds, so a round's tasks come after those points' tasks; a slot not needed is recorded as
// skipped. The finished run lists its points in frequency order, each marked requested or refined.
// Intervals (frf_intervals.hpp): 95 % intervals of the resonance frequency, peak amplitude, peak
// reductions and half-power damping ratio of every run, from the points' standard errors and the
// resolution of the sampled curve; over the fills of a case, see summarise_cases.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/coupling/coupled_structure.hpp"
#include "pdamp/dem/filling.hpp"
#include "pdamp/dem/time_step.hpp"
#include "pdamp/study/branch_jumps.hpp"
#include "pdamp/study/frequency_point.hpp"
#include "pdamp/study/frf_preparation.hpp"
#include "pdamp/study/point_recording.hpp"
#include "pdamp/study/frf_intervals.hpp"
#include "pdamp/study/frf_metrics.hpp"
#include "pdamp/study/point_study.hpp"
#include "pdamp/study/sample_statistics.hpp"
#include "pdamp/study/study_cases.hpp"

namespace pdamp::study {

// One run: a case on one fill.
struct CaseResult {
  StudyCase info;
  std::uint64_t fill_seed = 0;
  std::size_t seed_index = 0;  // 0 .. K - 1
  std::vector<dem::FillReport> fills;
  std::size_t particles = 0;
  double particle_mass = 0.0;  // kg
  dem::TimeStepReport time_step;
  std::vector<FrequencyPointResult> points;  // in sweep order; refined: in frequency order
  std::vector<char> refined;                 // per point: 1 when added by refinement
  PeakMetrics peak;                          // first response point, displacement
  double reference_peak = 0.0;               // empty structure, same amplitude and sampling, m
  double reduction_db = 0.0, reduction_percent = 0.0;
  double exact_reference_peak = 0.0;         // empty structure's true peak (maximised on its modal FRF), m
  double reduction_exact_db = 0.0;           // peak against exact_reference_peak, dB
  std::size_t resonance_point = 0;           // index into points of the sample nearest the peak
  bool all_settled = true;
  std::size_t refined_points = 0;            // points added by refinement
  bool peak_resolved = false;                // the samples resolve the peak to sweep.refine_tolerance
  std::optional<BranchJump> jump;            // continuation sweep: the branch's largest jump (branch_jumps.hpp)
  // 95 % intervals (frf_intervals.hpp); NaN ends: none.
  Interval frequency_interval{}, peak_interval{}, reduction_db_interval{}, reduction_exact_db_interval{},
      damping_ratio_interval{};
};

// One case over its fills.
struct CaseSummary {
  StudyCase info;
  std::size_t seeds = 0;  // K
  SampleStatistic particles, particle_mass, dt, resonance_frequency, peak_displacement, reference_peak,
      exact_reference_peak, reduction_db, reduction_exact_db, reduction_percent, damping_ratio, power_at_resonance;
  bool all_settled = true;
  bool peak_resolved = true;  // every run's
  // 95 % intervals of the means over the fills: half-width sqrt(sum_k h_k^2 / K^2 + (t_{K-1} s / sqrt K)^2),
  // h_k the runs' half-widths, s the fills' sample standard deviation (none for K = 1).
  Interval frequency_interval{}, peak_interval{}, reduction_db_interval{}, reduction_exact_db_interval{},
      damping_ratio_interval{};
};

// The dissipated power of the particles at the run's resonance sample, W.
double power_at_resonance(const CaseResult& cr);

// The summaries of `runs` (case-major, `seeds` consecutive runs per case).
std::vector<CaseSummary> summarise_cases(const std::vector<CaseResult>& runs, std::size_t seeds);

struct FrfStudyOptions {
  int jobs = 0;
  bool quiet = false;
  bool plot = true;
  // Told of the recorded point (output.time_history, output.vtk_every) as soon as it finishes,
  // by the worker that ran it (io/coupled_recording.hpp writes it); it is also kept in the result
  // when it was computed in this process.
  std::function<void(const PointRecording&)> on_recording;
};

struct FrfStudyResult {
  std::vector<CaseResult> cases;         // the runs: case-major, fill seeds minor
  std::vector<CaseSummary> summaries;    // per case, over its fill seeds
  std::size_t fill_seeds = 1;            // K
  std::vector<std::string> parameters;   // varied parameter names (columns)
  std::vector<std::string> notes;        // structure and attachment notes
  std::vector<double> frequencies_hz;    // the structure's natural frequencies (kept modes)
  std::vector<double> baseline_frequencies;  // fine grid over the sweep range
  std::vector<double> baseline_amplitude;    // empty structure, per unit excitation, first response
  PeakMetrics baseline_peak;                 // per unit excitation, maximised on the modal FRF
  const coupling::CoupledStructure* reference_structure = nullptr;  // valid during the run
  PointRecording recording;              // output.time_history / vtk_every: the recorded point
  std::string recording_note;            // what was recorded, or why nothing was
  double wall_seconds = 0.0;
};

// The study as points and tasks (point_study.hpp). Its structures, every run's time step and
// settling, and its tasks are those of prepare_frf_study (frf_preparation.hpp), the preparation
// `pdamp check` estimates from; a run's fill is poured and settled when a task of that run first
// needs it (or by finish()), so a shard or a rank fills only the runs it computes.
class FrfStudy : public PointStudy {
 public:
  FrfStudy(const config::CaseConfig& c, const FrfStudyOptions& options);
  FrfStudy(const config::CaseConfig& c, const FrfStudyOptions& options, FrfPreparation preparation);
  ~FrfStudy() override;

  const FrfPreparation& preparation() const { return prep_; }

  std::string point_label(std::size_t point) const override;
  std::string point_identity(std::size_t point) const override;
  std::uint64_t task_steps(std::size_t task) const override;

  // The whole result, once every point is in (complete()); fills the runs not yet filled.
  FrfStudyResult finish(double wall_seconds);
  int jobs() const { return jobs_; }

 protected:
  void run_task(std::size_t task, const TaskContext& context) override;
  void store(std::size_t point, std::string_view payload) override;

 private:
  struct Run;
  void prepare(std::size_t run);
  // A refinement slot (point index within its run >= nf_): `known` once the run's earlier
  // rounds are in; then its frequency, or none when the slot is not needed.
  struct SlotPlan {
    bool known = false;
    std::optional<double> frequency;
    double before = 0.0;  // continuation: the branch point the slot continues from, Hz
  };
  SlotPlan slot_plan(std::size_t run, std::size_t index) const;
  // A continuation branch: its requested points and first `slots` refinement slots (not-needed
  // ones left out), false when one of them is not in yet; and the next bisection of its jump
  // (branch_jumps.hpp) from such samples, in any order.
  bool branch_samples(std::size_t run, std::size_t slots, std::vector<double>& f, std::vector<double>& a) const;
  std::optional<BranchBisection> branch_plan(std::vector<double> f, std::vector<double> a) const;

  const config::CaseConfig& c_;
  FrfStudyOptions options_;
  RecordingRequest recording_;
  std::size_t record_run_ = 0, record_point_ = 0;
  std::mutex recording_mutex_;
  int jobs_ = 1;
  std::size_t nf_ = 0;
  std::size_t ppr_ = 0;  // points per run: nf_ requested + the refinement slots
  bool continuation_ = false;
  SteadyStateRule rule_;
  FrfPreparation prep_;
  std::vector<std::unique_ptr<Run>> runs_;
  FrfStudyResult r_;  // filled as points come in
};

// Runs every point of the study in this process (threads) and returns the result; writes no
// file (the writer is io/frf_output.hpp).
FrfStudyResult run_frf_study(const config::CaseConfig& c, const FrfStudyOptions& options);

}  // namespace pdamp::study
