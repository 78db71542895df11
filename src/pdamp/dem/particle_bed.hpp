#pragma once
// A particle bed: the spheres of one cavity, its moving walls, and one central-difference step.
//
//   Newton-Euler per sphere:  m dv/dt = sum F_c + m g,   I dw/dt = sum T_c   (I = 2/5 m R^2)
//   Velocity Verlet (kick-drift-kick), exact for the central-difference scheme:
//     v_{n+1/2} = v_n + F_n/m dt/2,  x_{n+1} = x_n + v_{n+1/2} dt,  F_{n+1} = F(x_{n+1}, v_c),
//     v_{n+1} = v_{n+1/2} + F_{n+1}/m dt/2          (same for w with T/I)
//   Which velocities v_c the contact forces see is the bed's choice (BedContacts::velocities):
//     kPredicted (default): the predicted end-of-step velocities v*_{n+1} = v_{n+1/2} + F_n/m dt/2
//       (and w* likewise), which differ from v_{n+1} by O(dt^2), centred on t_{n+1} like the
//       positions;
//     kHalfStep (as LIGGGHTS' and LAMMPS' velocity Verlet): v_{n+1/2}, w_{n+1/2}, half a step
//       behind the positions (the spring increment v_t dt is then exactly the step's
//       displacement, x_{n+1} - x_n = v_{n+1/2} dt).
//   Either way the ledger books the damping power of a force F_d with v* (-F_d . v*_rel): the work
//   F_{n+1} does on the leapfrog motion is F_{n+1} . (v_{n+1/2} + v_{n+3/2})/2 dt = F_{n+1} . v_{n+1} dt,
//   to which v* is second order; booking with v_{n+1/2} would leave an O(dt) bias (0.7 % of the
//   dissipation on the shaken box of bench/liggghts at 0.2 dt_R). Likewise the tangential spring
//   F_e, whose increment is v_{n+1/2} dt with kHalfStep, does the work -F_e . (v*_rel - v_rel) dt
//   beyond what its increment stores (its half-step lag acts as a negative damping): the ledger
//   books it with the tangential damping (zero with kPredicted). The energy balance then closes to
//   second order in dt up to the model's own terms (contact_law.hpp, docs/theory/contact.md §7).
//   With kPredicted the booking velocities are the force's and are read once (no cost); with
//   kHalfStep the contact batches read both.
//   The walls are at their pose (and velocity) of t_{n+1}. Contact branch vectors: from a sphere's
//   centre to the contact point, (R - delta/2) n. The load on the cavity is minus the sum of the wall-contact forces on the
//   spheres, and its moment about the cavity centre. Gravity acts on the spheres only (the
//   cavity's own weight belongs to the structure). Units: SI.
#include <cstdint>
#include <vector>

#include "pdamp/core/error.hpp"
#include "pdamp/core/state_bytes.hpp"
#include "pdamp/core/vec3.hpp"
#include "pdamp/dem/cavity.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/energy_ledger.hpp"
#include "pdamp/dem/neighbour_list.hpp"
#include "pdamp/dem/pair_contacts.hpp"
#include "pdamp/dem/wall_contacts.hpp"
#include "pdamp/dem/particles.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp::dem {

// Force and moment (about the cavity centre) that the particles exert on the cavity walls.
struct WallLoad {
  Vec3 force;   // N
  Vec3 moment;  // N m
};

// Which velocities the contact forces see (the header above; docs/theory/contact.md).
enum class ContactVelocities : std::uint8_t {
  kHalfStep,   // v_{n+1/2}, w_{n+1/2} (LIGGGHTS, LAMMPS)
  kPredicted,  // v*_{n+1} = v_{n+1/2} + F_n/m dt/2, w* likewise
};

struct BedContacts {
  ContactPairParams particle_particle;
  ContactPairParams particle_wall;
  ContactVelocities velocities = ContactVelocities::kPredicted;
};

class ParticleBed {
 public:
  ParticleBed(CavityGeometry geometry, const RigidPose& pose, BedContacts contacts, const Vec3& gravity);

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  const CavityGeometry& geometry() const { return geometry_; }
  const RigidPose& pose() const { return pose_; }
  const Vec3& gravity() const { return gravity_; }
  const BedContacts& contacts() const { return contacts_; }

  // Call once the particles are in place (and whenever they were moved by hand, their radii or
  // masses changed, or the step changes): sets the neighbour skin and rebuilds the list (pair histories are kept), creates
  // the wall histories when the particle count changed (else keeps them), and evaluates the
  // forces of the current state without advancing any contact history (only the slip of a spring
  // that the present forces cap is booked; a second preparation changes nothing).
  void prepare(const RigidPose& pose, double dt);

  // One step of length dt; `pose_next` is the cavity's pose at the end of the step.
  void step(double dt, const RigidPose& pose_next);

  const WallLoad& wall_load() const { return wall_load_; }
  const EnergyLedger& ledger() const { return ledger_; }
  EnergyState energy_state() const;
  std::uint64_t steps() const { return steps_; }
  std::size_t contact_count() const { return contact_count_; }
  double max_overlap_ratio() const { return max_overlap_ratio_; }  // max delta / R_min this step
  const NeighbourList& neighbours() const { return neighbours_; }

  // The bed's state between two steps, for a checkpoint (particle_bed_state.cpp): the cavity
  // pose, every particle field, the neighbour list with its pair histories, the wall histories,
  // the ledger and the step records. What a step overwrites before reading (the predicted
  // velocities, the near-wall marks, the batches' scratch) is not part of it; the constants
  // derived from the particles (1/m, 1/I, R*, m*) are derived again on import by the same
  // arithmetic as prepare(). import_state() takes the state into a bed of the same cavity and
  // particle count (throws pdamp::Error otherwise, or on a state of another layout); the bed then
  // steps on exactly as the exported one would have, without prepare().
  void export_state(StateWriter& w) const;
  void import_state(StateReader& r);

 private:
  void derive_particle_constants();
  struct Advance {
    std::size_t lost;  // the first sphere outside the cavity, or the particle count
    bool moved;        // a sphere moved past the neighbour list's limit
  };
  Advance advance(double dt);
  template <bool kUniform>
  void advance_motion(double dt, bool predict);
  template <bool kTrack>
  bool advance_tests(bool& moved);
  bool inside(const Vec3& local) const;
  SimulationError lost_particle(std::size_t i) const;
  void check_contained() const;
  void start_forces(double half_dt);
  void kick(double half_dt);
  void contact_forces(double dt);
  const Vec3* contact_velocity() const;
  const Vec3* contact_spin() const;
  void particle_contacts(double dt);
  template <bool kUniform, bool kBranchFree>
  void particle_contacts_pass(double dt);
  void wall_contacts(double dt);

  CavityGeometry geometry_;
  RigidPose pose_;
  BedContacts contacts_;
  Vec3 gravity_;
  Particles particles_;
  NeighbourList neighbours_;
  std::vector<Vec3> predicted_velocity_, predicted_angular_velocity_;  // what the contacts see (above)
  bool forces_valid_ = false;                 // force/torque hold F_n (for the predictor)
  std::vector<ContactHistory> wall_history_;  // particle-major, face_count() per particle
  std::vector<std::uint8_t> wall_touching_;   // per particle: bit k set while face k's history is live
  std::vector<std::uint8_t> near_wall_;       // per particle: 1 unless advance() found it clear of all faces
  double elastic_energy_ = 0.0;               // stored in all contacts at the last evaluation
  WallLoad wall_load_;
  EnergyLedger ledger_;
  std::uint64_t steps_ = 0;
  std::size_t contact_count_ = 0;
  double max_overlap_ratio_ = 0.0;
  double r_min_ = 0.0;
  std::vector<double> inverse_mass_, inverse_inertia_;  // 1/m, 1/I, set by prepare
  PairContactBatch pair_batch_;                         // scratch of particle_contacts
  WallContactBatch wall_batch_;                         // scratch of wall_contacts
  bool equal_spheres_ = false;                          // set by prepare: all radii and masses equal
  UniformPairs uniform_pairs_;                          // their R*, m*
  bool dense_pairs_ = true;                             // > 1/10 of the listed pairs touched last time
};

}  // namespace pdamp::dem
