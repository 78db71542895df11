#pragma once
// What a coupled frequency point can record besides its measured values: time histories of the
// structure's response, the walls' forces and the energy ledger, and snapshots of the particles,
// the cavities and the deformed structure for ParaView. Recorded in memory by a PointRecorder that
// the point's loop calls after every step; written afterwards by io/coupled_recording (no file is
// written from the stepping loop).
//
// History columns (every `history_every` steps): time; per response point displacement, velocity
// and acceleration along its direction; per damper the wall force on the structure (x, y, z);
// the structure's modal energy E_s = 1/2 sum (q'^2 + w^2 q^2), the particles' energy E_p
// (kinetic, elastic, gravitational), and, accumulated since the point started, the excitation's
// work W, structural damping D_s, the dampers' dissipation D_d (particles and reference
// dashpots). Over any interval W - dE_s - D_s - dE_p - D_d = 0 up to the step's error (the
// balance of docs/theory/coupling.md §4).
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pdamp/core/vec3.hpp"
#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/cavity.hpp"
#include "pdamp/dem/particles.hpp"
#include "pdamp/dem/rigid_motion.hpp"
#include "pdamp/fem/model.hpp"

namespace pdamp::study {

struct RecordingRequest {
  bool history = false;
  std::uint64_t history_every = 10;  // steps
  std::uint64_t vtk_every = 0;       // steps; 0 = no snapshots
  double last_cycles = 0.0;          // record only the point's last cycles (0 = the whole point)
  bool any() const { return history || vtk_every > 0; }
};

struct HistorySample {
  double time = 0.0;
  std::vector<double> response;  // per response point: displacement, velocity, acceleration
  std::vector<Vec3> wall_force;  // per damper, N
  double structure_energy = 0.0, particle_energy = 0.0;
  double input_work = 0.0, structural_damping = 0.0, damper_dissipation = 0.0;
};

struct RecordedFrame {
  double time = 0.0;
  std::uint64_t step = 0;
  std::vector<dem::Particles> particles;  // per damper
  std::vector<dem::RigidPose> cavities;   // per damper
  Eigen::VectorXd displacement;           // the structure's nodal DOFs Phi q (6 per node), m and rad
};

struct PointRecording {
  std::size_t run = 0;       // index of the run (case x fill seed)
  double frequency = 0.0;    // Hz
  fem::Model model;          // the structure the frames' displacements belong to
  std::vector<dem::CavityGeometry> cavities;  // per damper
  std::vector<std::string> response_names;
  std::vector<HistorySample> history;
  std::vector<RecordedFrame> frames;
  bool empty() const { return history.empty() && frames.empty(); }
};

// Observes one point (structure steps counted from 1). `last_cycles` is honoured without knowing
// in advance when the point settles: the recorder keeps a rolling window of the last cycles.
class PointRecorder {
 public:
  PointRecorder(const RecordingRequest& request, double frequency, std::uint64_t steps_per_cycle);
  void observe(const coupling::CoupledSystem& s, std::uint64_t step);
  PointRecording take();

 private:
  HistorySample sample(const coupling::CoupledSystem& s) const;
  RecordingRequest request_;
  double frequency_;
  std::uint64_t window_steps_;  // 0 = unlimited
  bool started_ = false;
  coupling::StructureLedger ledger0_;
  double particle_dissipation0_ = 0.0;
  PointRecording out_;  // model, cavities, names; history and frames are moved in by take()
  std::deque<HistorySample> history_;
  std::deque<std::uint64_t> history_steps_;
  std::deque<RecordedFrame> frames_;
};

}  // namespace pdamp::study
