#pragma once
// Exact time stepping of the modal equations for a force held constant over each step.
//
//   q'' + 2 zeta omega q' + omega^2 q = Q   (per mode; Q constant on [t, t + dt])
// has the exact discrete solution (zero-order-hold, "exponential integrator")
//   q(t+dt)  = a00 q + a01 q' + b0 Q
//   q'(t+dt) = a10 q + a11 q' + b1 Q
// with [a00 a01; a10 a11] = exp(A dt), A = [0 1; -omega^2 -2 zeta omega], and
// [b0; b1] = int_0^dt exp(A s) ds [0; 1]. The coefficients are computed once per mode:
//  - in the dimensionless time h = omega dt, for h (2 + 2 zeta) <= 512: the exponential of the
//    augmented 3 x 3 matrix h [[0 1 0]; [-1 -2zeta 1]; [0 0 0]] by scaling and squaring of a Taylor
//    series (no cancellation for small h, where b0 ~ dt^2/2);
//  - otherwise in closed form, e^{-zeta h} [c I + s (G + zeta I)] with c = cos(nu h), s = sin(nu h)/nu,
//    nu^2 = 1 - zeta^2 (cosh/sinh when over-damped), combined exponentials avoiding overflow.
//  - omega = 0 (rigid-body mode): q(t+dt) = q + q' dt + Q dt^2/2, q'(t+dt) = q' + Q dt.
// The map is the exact flow, so it is unconditionally stable and free of numerical damping and
// period error for any dt; the only approximation is the hold of Q over the step (use the force
// at mid-step for second-order accuracy in a smoothly varying load).
// The acceleration reported after a step is q'' = Q - 2 zeta omega q' - omega^2 q at the end of
// the step with the step's force.
// Reference: e.g. N. C. Nigam, S. Narayanan, Applications of Random Vibrations (1994), and the
// "exact piecewise-constant" scheme of Chopra, Dynamics of Structures, sec. 5.2 (linear
// interpolation of excitation, here constant).
#include <Eigen/Core>

#include "pdamp/fem/modal_model.hpp"

namespace pdamp::fem {

struct ModalTransition {
  double a00 = 1, a01 = 0, a10 = 0, a11 = 1, b0 = 0, b1 = 0;
};

ModalTransition modal_transition(double omega, double zeta, double dt);

class ModalIntegrator {
 public:
  ModalIntegrator(const Eigen::VectorXd& omega, const Eigen::VectorXd& zeta, double dt);
  ModalIntegrator(const ModalModel& model, double dt) : ModalIntegrator(model.omega, model.zeta, dt) {}

  // Advance one step with the modal force Q held over it. No allocation.
  void step(const Eigen::VectorXd& modal_force);
  // The same exact flow over one step applied to a state held by the caller (the coupled step,
  // which kicks q' with the particles' load between flows). Leaves this integrator's own state
  // alone. No allocation.
  void advance(Eigen::VectorXd& q, Eigen::VectorXd& qdot, const Eigen::VectorXd& modal_force);

  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);
  void reset();  // q = q' = q'' = 0, t = 0

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qdot() const { return v_; }
  const Eigen::VectorXd& qddot() const { return acc_; }
  double dt() const { return dt_; }
  double time() const { return static_cast<double>(steps_) * dt_; }
  long long steps() const { return steps_; }
  int num_modes() const { return static_cast<int>(q_.size()); }

 private:
  double dt_;
  long long steps_ = 0;
  Eigen::ArrayXd a00_, a01_, a10_, a11_, b0_, b1_, omega2_, two_zeta_omega_;
  Eigen::VectorXd q_, v_, acc_, tmp_;
};

}  // namespace pdamp::fem
