#pragma once
// The coupled DEM-FEM system and its time step: modal structure + particle beds in cavities.
//
// Modal equations (mass-normalised):  q'' + 2 zeta w q' + w^2 q = Q_ext(t) + Q_p,
//   Q_p = sum_c Phi_c^T [F_c; M_c]   (the particles' load on cavity c, see coupled_structure.hpp)
// One structure step t -> t + dt, kick-flow-kick (Strang splitting), the structure's
// counterpart of the particles' velocity Verlet, so the exchange is second order and conserves
// momentum exactly:
//   1. q' += Q_p dt/2                       half kick with the particles' load of the last step
//   2. (q, q') <- exact flow over dt of the damped modal oscillators under Q_ext(t + dt/2)
//      (fem::ModalIntegrator::advance, the integrator the structure-only runs use)
//   3. cavity poses at t + dt from q, with the velocity predicted as q' + Q_p dt/2
//   4. every bed takes its DEM step to t + dt with its cavity at that pose (walls move)
//   5. Q_p <- the beds' new wall loads projected on the modes
//   6. q' += Q_p dt/2                       second half kick
// Sub-cycling (m > 1 DEM steps per structure step, off by default): step 4 becomes m DEM steps of
// dt/m with the cavity at the structure state interpolated linearly between t and t + dt, and
// Q_p in steps 5-6 is the mean of their loads, so over the run the impulse the structure receives
// is minus the one the walls give the particles (up to the load of the last structure step,
// which the next step delivers); within a structure step the interpolated wall velocity is not
// the derivative of the interpolated position (the error is that of the interpolation, O(dt^2)).
// The particles' mass reaches the structure only through these contact loads.
// Energy bookkeeping (exact per step, J): input work Q_ext . (q_{n+1} - q_n) of the flow;
// structural damping = input work of the flow minus its change of 1/2 |q'|^2 + 1/2 w^2 q^2;
// exchange work with the particles = the kicks' change of 1/2 |q'|^2.
// Reference dashpots (a linear damper of known coefficient c at a cavity, the test double and
// yardstick of a particle damper): the force F = -c v_c on the cavity's centre, with v_c the
// cavity's (absolute) velocity at the pose the beds see in step 4, joins the particles' load of
// step 5; it dissipates c |v_c|^2 dt per step (StructureLedger::dashpot).
#include <Eigen/Core>

#include <vector>

#include "pdamp/core/state_bytes.hpp"

#include "pdamp/coupling/coupled_structure.hpp"
#include "pdamp/dem/particle_bed.hpp"
#include "pdamp/fem/modal_integrator.hpp"

namespace pdamp::coupling {

struct StructureLedger {
  double input_work = 0.0;       // by the excitation, on the structure (relative coordinates)
  double base_work = 0.0;        // base excitation: by the moving base on the particles, through
                                 // the walls' base velocity (the part of the particles' wall work
                                 // the relative structure does not see)
  double damping = 0.0;          // dissipated by structural damping
  double exchange_work = 0.0;    // received from the particles (negative when they take energy)
  double dashpot = 0.0;          // dissipated by reference dashpots
};

// A linear viscous damper on the centre of cavity `cavity`, translations only, N s/m.
struct ReferenceDashpot {
  std::size_t cavity = 0;
  double coefficient = 0.0;
};

class CoupledSystem {
 public:
  // `beds` are settled at their cavities' rest poses. The drive is amplitude * sin(2 pi f t).
  CoupledSystem(const CoupledStructure& structure, std::vector<dem::ParticleBed> beds,
                std::vector<dem::DamperSetup> setups);

  // Prepares a frequency point: structure step dt (the DEM steps dt / substeps), drive amplitude
  // and frequency. Keeps the current structure and particle state (continuation).
  void set_drive(double frequency, double amplitude, double dt, int substeps = 1);
  // Puts the structure in the linear steady state of time `time_` and carries every bed rigidly
  // with its cavity to the matching pose (an independent frequency point starts so).
  void start_from_linear_steady_state();

  void step();

  // Adds a reference dashpot (before set_drive). Throws std::invalid_argument for a cavity index
  // out of range or a negative coefficient.
  void add_reference_dashpot(const ReferenceDashpot& d);
  // The translational force on the structure at cavity c's centre (particles' wall load plus
  // any dashpot at that cavity), N, as of the last step.
  Vec3 cavity_force(std::size_t c) const;

  double time() const { return time_; }
  double dt() const { return dt_; }
  int substeps() const { return substeps_; }
  double dem_dt() const { return dt_ / substeps_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qdot() const { return qdot_; }
  const Eigen::VectorXd& qddot() const { return qddot_; }
  const Eigen::VectorXd& particle_load() const { return particle_load_; }
  double structure_energy() const;
  const StructureLedger& structure_ledger() const { return ledger_; }
  // Response x = e_r^T Phi_r q (plus the base motion for a base excitation), and its rates.
  double response_displacement(std::size_t r) const;
  double response_velocity(std::size_t r) const;
  double response_acceleration(std::size_t r) const;

  const std::vector<dem::ParticleBed>& beds() const { return beds_; }
  std::vector<dem::ParticleBed>& beds() { return beds_; }
  dem::RigidPose cavity_pose(std::size_t c) const { return pose_at(c, q_, qdot_, time_); }
  const CoupledStructure& structure() const { return structure_; }
  bool has_particles() const;

  // The system's state at the end of a step, for a checkpoint (coupled_system_state.cpp): the
  // modal state q, q', q'' and the particles' load of the last step (the next half kick reads
  // it), the clock t (the drive's and the cavities' phase), the structure's ledger, the reference
  // dashpots' forces, and every bed's state (particle_bed.hpp). What set_drive() derives (the
  // drive, the flow's coefficients, the steps) is not part of it. Import into a system of the same
  // structure and beds after the same set_drive() (a point continued mid-way), or before it (a
  // continuation sweep's next point); throws pdamp::Error on a state of another layout or size.
  void export_state(StateWriter& w) const;
  void import_state(StateReader& r);

 private:
  double drive(double t) const;
  // Pose of cavity c for modal state (q, q') at time t (base motion added for a base excitation).
  dem::RigidPose pose_at(std::size_t c, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot, double t) const;
  void update_particle_load();
  void update_dashpots(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);
  bool has_contents() const { return has_particles() || !dashpots_.empty(); }
  void update_acceleration();

  const CoupledStructure& structure_;
  std::vector<dem::ParticleBed> beds_;
  std::vector<dem::DamperSetup> setups_;
  double frequency_ = 0.0, amplitude_ = 0.0, omega_drive_ = 0.0, dt_ = 0.0, time_ = 0.0;
  int substeps_ = 1;
  fem::ModalIntegrator flow_{Eigen::VectorXd(), Eigen::VectorXd(), 0.0};  // step 2's exact flow
  Eigen::VectorXd q_, qdot_, qddot_, particle_load_, q_start_, qdot_start_, q_sub_, qdot_sub_, load_sum_,
      external_load_;
  StructureLedger ledger_;
  std::vector<ReferenceDashpot> dashpots_;
  std::vector<Vec3> dashpot_force_;  // per dashpot, N
};

}  // namespace pdamp::coupling
