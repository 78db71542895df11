#pragma once
// The isolated-damper study: the cavities are driven sinusoidally, x(t) = A sin(w t) along d,
// and the bed's response is measured over whole cycles once it is steady.
//
//   F_bed(t):   force the particles exert on the walls, along d (sum over the dampers)
//   F_drive = -F_bed: the force the drive must add to move the particles,
//     modelled as F_drive = M_eff x'' + C_eff x'. With x = A sin(w t):
//     first harmonic of F_drive = S sin(w t) + C cos(w t),  M_eff = -S / (A w^2),  C_eff = C / (A w)
//   dissipated power  P = D_window / T_window (ledger), drive power = W_window / T_window
//     (for a pure translational drive only the first harmonic carries mean power, so the drive
//     power is 1/2 C_eff (A w)^2; at steady state it equals P up to the bed's energy change)
//   loss factor  eta = C_eff / (w M_eff)  (the tangent of the phase of the complex effective mass)
//   mean wall force: the mean of F_bed (vector) over the window (the weight when at rest)
// Steady state is detected (steady_state.hpp): after min_cycles, blocks of B (even) cycles; after
// each block its dissipated power P_k and first-harmonic wall-force amplitude |F1|_k are compared
// with the previous block's, and the point is steady when both relative changes are <= tolerance.
// The figures reported are over the whole measured window, all n blocks after min_cycles (an even
// number of cycles: a bed that answers at half the drive frequency is measured over whole cycles
// of its own motion), with the block-to-block spread as standard errors of the window's mean,
//   SE(P) = s(P_1..P_n) / sqrt(n),  SE(|F1|) = s(|F1|_1..|F1|_n) / sqrt(n)  (s: sample deviation).
// A point not steady at max_cycles is reported with settled = false and its last relative change.
#include <array>
#include <cstdint>
#include <memory>
#include <functional>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/dem/energy_ledger.hpp"
#include "pdamp/study/steady_state.hpp"

namespace pdamp::study {

struct DrivePoint {
  double amplitude = 0.0;  // m
  double frequency = 0.0;  // Hz
};

struct DamperPointResult {
  DrivePoint drive;
  std::uint64_t fill_seed = 0;       // the seed of the fill this point was run on
  double acceleration_ratio = 0.0;   // A w^2 / |g| (the "Gamma" of vibrated beds); 0 without gravity
  double dt = 0.0;                   // s (adjusted for whole steps per cycle)
  std::uint64_t steps_per_cycle = 0;
  double dissipated_power = 0.0;     // W
  double drive_power = 0.0;          // W
  double force_amplitude = 0.0;      // N, first harmonic of F_bed along d
  double force_phase = 0.0;          // rad, of F_bed relative to the displacement A sin(w t)
  double effective_mass = 0.0;       // kg
  double effective_mass_ratio = 0.0; // M_eff / particle mass
  double effective_damping = 0.0;    // N s/m
  double loss_factor = 0.0;
  Vec3 mean_force;                   // N, mean of F_bed (vector)
  dem::Dissipation dissipation_pp, dissipation_pw;  // J over the window
  double balance_residual = 0.0;     // (dE + D - W) / D over the whole run of this point
  double max_overlap_ratio = 0.0;
  // Steady state (see above).
  bool settled = false;
  double cycles = 0.0;               // drive cycles run at this point (min_cycles + blocks x block_cycles)
  std::size_t blocks = 0;            // measured blocks (the window)
  double block_cycles = 0.0;         // cycles per block (even)
  double relative_change = 0.0;      // last block-to-block change, the larger of P's and |F1|'s
  double power_standard_error = 0.0;            // W, block-to-block spread of P over sqrt(blocks)
  double force_amplitude_standard_error = 0.0;  // N, the same for |F1|
};

// Watches a drive point as it runs: what it is given becomes the time history and the ParaView
// files of the point (written by io/drive_point_files.hpp, not by the study).
class DrivePointObserver {
 public:
  virtual ~DrivePointObserver() = default;
  // Every history_every steps: time, x, x', x'', F_bed along d, F_bed (x, y, z), the particles'
  // kinetic energy and the energy they dissipated since the point started (SI units).
  virtual void history(const std::array<double, 10>& row) = 0;
  // At step 0 and every vtk_every steps: the beds.
  virtual void snapshot(std::uint64_t step, double time, const std::vector<dem::ParticleBed>& beds) = 0;
  // The point finished (not called for an abandoned one).
  virtual void finished() = 0;
};

struct IsolatedDamperOptions {
  SteadyStateRule rule;
  bool time_history = false;
  std::int64_t history_every = 10;
  std::int64_t vtk_every = 0;
  // The observer of point `point_index`; none: nothing is recorded during points.
  std::function<std::unique_ptr<DrivePointObserver>(std::size_t point_index)> observer;
};

// The settled beds of a case, ready to be driven (copied for every point).
struct PreparedDampers {
  std::vector<dem::DamperSetup> setups;
  std::vector<dem::ParticleBed> beds;
  std::vector<dem::FillReport> fills;
  dem::TimeStepReport time_step;
  double particle_mass = 0.0;
  std::uint64_t fill_seed = 0;  // run.seed of the configuration they were filled with
};

// Fill and settle every damper of the case with the fill seed run.seed, choose and check the
// time step.
// `report`, when given, receives status lines of long fills (dem::SettleSettings::report).
PreparedDampers prepare_dampers(const config::CaseConfig& c, const std::function<void(const std::string&)>& report = {});

// Run one drive point from the settled state. `on_steps` is told of progress (steps done).
DamperPointResult run_drive_point(const PreparedDampers& prepared, const config::CaseConfig& c, const DrivePoint& p,
                                  const IsolatedDamperOptions& options, std::size_t point_index,
                                  const std::function<void(std::uint64_t)>& on_steps = {});

// Largest wall speed amplitude of the drive (translations, plus rotations times the distance
// from the cavity centre to its farthest wall point), m/s.
double max_drive_velocity(const config::CaseConfig& c, const std::vector<dem::DamperSetup>& setups);

// Steps of a drive point that is steady after two blocks (for progress and the run-time
// estimate), and of one that runs to max_cycles.
// Refuses drive frequencies (structure.motion and its extra terms) that a step of dt seconds does
// not resolve (dem::require_steps_per_cycle).
void require_drive_resolved(const config::CaseConfig& c, double dt);

std::uint64_t drive_point_steps(double dt, const DrivePoint& p, const IsolatedDamperOptions& options);
std::uint64_t drive_point_max_steps(double dt, const DrivePoint& p, const IsolatedDamperOptions& options);

}  // namespace pdamp::study
