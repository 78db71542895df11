#pragma once
// The structure side of a coupled case: the finite-element model with the empty cavities added as
// point masses, its modes, and the modal rows of every point the coupling touches.
//
//   cavity centre c (rest position c_0) rigidly carried by its attachment: with the attachment's
//   six motions w_a = Phi_a q (translation u_a and small rotation r_a of a node, or the mean of a
//   node region), the centre moves by  u_c = u_a + r_a x d,  r_c = r_a,  d = c_0 - x_a, i.e.
//     w_c = T(d) Phi_a q = Phi_c q,   T(d) = [I  -[d]x ; 0  I]
//   and the particles' load on the walls (force F, moment M about c) enters the modal equations as
//     Q = Phi_c^T [F; M]                       (virtual work: delta w_c^T [F; M] = delta q^T Q)
//   a force P sin(w t) along e at point p: Q_ext = Phi_p^T [e; 0] P sin(w t)
//   base motion (supports accelerating as a sin(w t) along e, relative coordinates):
//     Q_ext = -(e . Gamma_translation) a sin(w t)      (Gamma: participation factors)
//   response along e_r at point p_r: x = e_r^T Phi_r q (relative; the base motion is added back
//   for a base excitation).
// Cavity placement (cavity_placement.hpp): a cavity on the surface must have its footprint over
// the structure and touch it without entering the material; a bored one must lie in the material
// with cavity.wall_thickness all round, and its material is taken out of the model. Attachment,
// force and response points must lie in the material.
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/fem/from_config.hpp"
#include "pdamp/fem/modal_model.hpp"

namespace pdamp::coupling {

using RowVector = Eigen::RowVectorXd;

struct AttachedCavity {
  fem::ModalRows rows;        // Phi_c: 6 x n, motion of the cavity centre
  double reach = 0.0;         // largest distance from the centre to a wall point, m
  std::string description;    // "node 12 at 0.4 mm" / "mean of 9 nodes within 5 mm"
};

struct CoupledStructure {
  fem::Model model;
  fem::ModalModel modes;
  std::vector<std::string> notes;
  std::vector<AttachedCavity> cavities;   // one per damper
  Eigen::VectorXd unit_load;              // Q_ext per unit amplitude (N or m/s^2)
  bool base_excitation = false;
  Vec3 excitation_direction{0, 0, 1};
  std::vector<RowVector> response_rows;   // e_r^T Phi_r, one per response point
  std::vector<Vec3> response_directions;

  int num_modes() const { return modes.num_modes(); }
};

// Builds and checks everything above (InputError naming the key for any misplaced point).
CoupledStructure build_coupled_structure(const config::CaseConfig& c, const std::vector<dem::DamperSetup>& dampers);

// The linear steady state of the structure alone (no particles) under the unit excitation at
// frequency f: q(t) = Im(G e^{i w t}) per mode, as (q(0), q'(0)). Rigid-body modes get zero.
void linear_steady_state(const CoupledStructure& s, double frequency, double amplitude, Eigen::VectorXd& q,
                         Eigen::VectorXd& qdot);

// Linear first-harmonic response (complex amplitude of displacement per unit load) at each
// response point, from modal superposition; base excitation: absolute motion.
std::vector<std::complex<double>> linear_response(const CoupledStructure& s, double frequency);

}  // namespace pdamp::coupling

namespace pdamp::coupling {
// Upper bound of the linear velocity amplitude of cavity c's walls per unit excitation at
// frequency f (the empty structure; base excitation: absolute): |v_centre| + |omega| reach,
// m/s per N or per m/s^2.
double linear_cavity_speed(const CoupledStructure& s, std::size_t c, double frequency);
}  // namespace pdamp::coupling
