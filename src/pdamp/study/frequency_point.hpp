#pragma once
// One stepped-sine frequency point of a coupled system, measured at steady state.
//
// Structure steps per cycle N = ceil(T / (m dt_DEM)), m the DEM sub-steps per structure step, so
// every cycle is a whole number of steps of dt = T / N (the DEM step is dt / m).
// After `min_cycles`, blocks of B (even) cycles are measured; the point is steady when the
// first-harmonic displacement amplitude at the first response point changes by less than
// `tolerance` (relative) between two successive blocks. Blocks of an even number of cycles
// compare like with like when the bed answers at half the drive frequency. The reported values
// are those of the last block. A point that is not steady after `max_cycles` is reported with
// settled = false, never silently.
// Per response point: first-harmonic amplitude and phase (relative to the drive sin(w t)) of
// displacement, velocity and acceleration, peak |x| and RMS of the displacement.
// Energy over the last block: input work, structural damping, particle dissipation (split by
// mechanism and by pair kind), the exchange with the particles and the balance residual
//   (W_in - dE_structure - D_structure - dE_particles - D_particles) / (D_structure + D_particles).
// Uncertainty: every block measured after the warm-up gives one value of each response's
// first-harmonic displacement amplitude; their sample standard deviation s over the n blocks is
// the point's block-to-block spread, the standard uncertainty of the reported (last-block) value
// (one block's scatter, not s / sqrt(n): the value reported is one block's). `settle_change` is
// |a_last - a_previous| / a_last, to be read against the tolerance.
// Damping figures over the last block (docs/theory/coupling.md, "Damping figures"):
//   loss factor        eta = D / (2 pi U) per cycle, D the energy dissipated per cycle (structure
//                      and dampers; eta_d: the dampers alone), U the peak stored (strain) energy
//                      of the structure, max over the block of 1/2 sum_k omega_k^2 q_k^2
//   equivalent viscous damping ratio of the dampers, from the power balance on the mode k nearest
//                      the drive: a modal dashpot 2 zeta omega_k q_k' would dissipate the mean
//                      power P_d = zeta omega_k omega^2 |q_k|^2, so zeta_d = P_d / (omega_k omega^2 |q_k|^2)
//   effective (added) mass and damping of damper 0 at its cavity: with F and X the first-harmonic
//                      complex amplitudes of the force on the structure at the cavity and of the
//                      cavity's displacement, both along the excitation direction,
//                      Z = F / X,  m_eff = Re Z / omega^2,  c_eff = -Im Z / omega
//                      (a rigid mass m gives F = m omega^2 X; a dashpot c gives F = -i omega c X).
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/energy_ledger.hpp"
#include "pdamp/study/steady_state.hpp"

namespace pdamp::study {

class PointRecorder;  // point_recording.hpp

struct HarmonicValue {
  double amplitude = 0.0;
  double phase = 0.0;  // rad, relative to sin(w t)
};

struct ResponseMeasure {
  HarmonicValue displacement, velocity, acceleration;
  double peak_displacement = 0.0;
  double rms_displacement = 0.0;
};

struct PointEnergy {
  double input_work = 0.0;          // J over the block (base excitation: on the structure and, through
                                    // the walls' base motion, on the particles)
  double structural_damping = 0.0;  // J
  dem::Dissipation particle_particle, particle_wall;  // J
  double exchange_work = 0.0;       // J received by the structure from the particles
  double dashpot = 0.0;             // J dissipated by reference dashpots
  double balance_residual = 0.0;    // relative, see above
  double block_time = 0.0;          // s
  double particle_dissipation() const { return particle_particle.total() + particle_wall.total(); }
  double damper_dissipation() const { return particle_dissipation() + dashpot; }
};

struct DampingFigures {
  double loss_factor = 0.0;             // eta, structure and dampers
  double damper_loss_factor = 0.0;      // eta_d, the dampers (particles, reference dashpots)
  double equivalent_viscous_ratio = 0.0;  // zeta_d on the mode nearest the drive
  int mode = -1;                        // that mode (0-based)
  double effective_mass = 0.0;          // kg, damper 0 at its cavity
  double effective_damping = 0.0;       // N s/m
};

struct FrequencyPointResult {
  double frequency = 0.0;
  double amplitude = 0.0;      // of the excitation
  std::vector<ResponseMeasure> responses;
  bool settled = true;
  bool linear = false;         // computed from the linear response (no particles)
  double cycles = 0.0;         // run at this point
  double dt = 0.0;
  std::uint64_t steps = 0;
  PointEnergy energy;
  int blocks = 0;                          // measured after the warm-up
  std::vector<double> displacement_spread; // per response point: block-to-block sd of |X|, m (NaN for one block)
  double settle_change = 0.0;              // relative change of |X| (first response) between the last two blocks
  DampingFigures damping;
};

// Checkpoints of a point in progress. At every cycle boundary (warm-up and measuring cycles
// alike) the point asks `due(cycles run)`; when it answers true, `save` receives the point's
// state as bytes: the loop's (structure steps run, the measuring block under way with its
// harmonic sums, damping probe and energy snapshot, the amplitudes of the blocks so far, the
// previous block's figure) and the system's (coupled_system.hpp). A point given such a state
// back in `resume` (same system, frequency, amplitude, step and rule) continues from that cycle
// and returns bitwise the result of a run never interrupted. Taking a checkpoint only reads the
// state (the computation is not perturbed). A state from point_start_state() resumes a
// continuation sweep's next point from the end of the last finished one. The point uses no random
// numbers (the fill's are drawn before any point), so no generator state is carried.
struct PointCheckpointing {
  std::function<bool(std::uint64_t cycles)> due;
  std::function<void(std::uint64_t cycles, std::string state)> save;
  std::string_view resume;  // empty: start the point
};

// The state a continuation sweep's next point starts from (the system as the last point left it,
// no cycle run yet), as bytes for PointCheckpointing::resume.
std::string point_start_state(const coupling::CoupledSystem& system, double frequency);

// Puts `system` into the state a point_start_state() holds, whatever frequency it was taken for
// (a continuation branch's refinement starts an inserted point from the state the branch had
// after the point before it). Throws Error for a state of a point under way or of another system.
void restore_start_state(coupling::CoupledSystem& system, std::string_view state);

// Runs the system at `frequency` until steady (see above). `start_linear`: start from the linear
// steady state with the bed carried along (an independent point); otherwise continue from the
// current state. `on_steps` is told of progress.
// With `substeps` > 1 the structure takes steps of substeps DEM steps (sub-cycling); `steps` and
// progress count DEM steps.
// `checkpoints` (may be null): see PointCheckpointing; a resumed state of another frequency,
// response count or layout throws pdamp::Error.
FrequencyPointResult run_frequency_point(coupling::CoupledSystem& system, double frequency, double amplitude,
                                         double dem_dt, const SteadyStateRule& rule, bool start_linear,
                                         const std::function<void(std::uint64_t)>& on_steps = {},
                                         int substeps = 1, PointRecorder* recorder = nullptr,
                                         const PointCheckpointing* checkpoints = nullptr);

// The same point from the linear response of the structure alone (no particles).
FrequencyPointResult linear_frequency_point(const coupling::CoupledStructure& s, double frequency, double amplitude);

// Steps of `step` per cycle at `frequency`: ceil(1 / (f step)), the count every point runs per
// cycle (with step = m dt_DEM, the structure's step). Expected and largest steps of a point:
// frf_preparation.hpp.
std::uint64_t point_steps_per_cycle(double frequency, double step);

}  // namespace pdamp::study
