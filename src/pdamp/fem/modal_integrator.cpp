#include "pdamp/fem/modal_integrator.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace pdamp::fem {

namespace {

// exp(H) of the augmented dimensionless matrix by scaling and squaring of a Taylor series.
Eigen::Matrix3d augmented_exponential(double h, double zeta) {
  Eigen::Matrix3d a;
  a << 0, 1, 0, -1, -2 * zeta, 1, 0, 0, 0;
  a *= h;
  const double norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  while (norm / std::ldexp(1.0, squarings) > 0.25) ++squarings;
  const Eigen::Matrix3d x = a / std::ldexp(1.0, squarings);
  Eigen::Matrix3d e = Eigen::Matrix3d::Identity(), term = Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 20; ++k) {
    term = term * x / k;
    e += term;
  }
  for (int i = 0; i < squarings; ++i) e = e * e;
  return e;
}

// Closed form of exp(h G), G = [0 1; -1 -2 zeta], as the 2x2 matrix (dimensionless time).
Eigen::Matrix2d closed_form_exponential(double h, double zeta) {
  const double x = (1 - zeta * zeta) * h * h;  // (nu h)^2, negative when over-damped
  double ec, es;  // e^{-zeta h} c and e^{-zeta h} s, s = sin(nu h) / nu
  if (x > 1e-8) {
    const double nu = std::sqrt(1 - zeta * zeta);
    const double decay = std::exp(-zeta * h);
    ec = decay * std::cos(nu * h);
    es = decay * std::sin(nu * h) / nu;
  } else if (x < -1e-8) {
    const double mu = std::sqrt(zeta * zeta - 1);
    const double ep = std::exp((mu - zeta) * h), em = std::exp((-mu - zeta) * h);
    ec = 0.5 * (ep + em);
    es = 0.5 * (ep - em) / mu;
  } else {
    // Near-critical: series of cos(sqrt x) and sin(sqrt x)/sqrt(x) in x = (nu h)^2.
    const double decay = std::exp(-zeta * h);
    ec = decay * (1 - x / 2 + x * x / 24);
    es = decay * h * (1 - x / 6 + x * x / 120);
  }
  Eigen::Matrix2d e;
  e << ec + zeta * es, es, -es, ec - zeta * es;
  return e;
}

}  // namespace

ModalTransition modal_transition(double omega, double zeta, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("modal_transition: dt must be > 0");
  if (!(omega >= 0) || !(zeta >= 0)) throw std::invalid_argument("modal_transition: omega and zeta must be >= 0");
  ModalTransition t;
  if (omega == 0.0) {
    t.a00 = 1;
    t.a01 = dt;
    t.a10 = 0;
    t.a11 = 1;
    t.b0 = 0.5 * dt * dt;
    t.b1 = dt;
    return t;
  }
  // State y = (q, q'/omega), input p = Q/omega^2; y' = omega ([0 1; -1 -2 zeta] y + [0; p]).
  const double h = omega * dt;
  double e00, e01, e10, e11, e02, e12;
  if (h * (2 + 2 * zeta) <= 512.0) {
    const Eigen::Matrix3d e = augmented_exponential(h, zeta);
    e00 = e(0, 0); e01 = e(0, 1); e10 = e(1, 0); e11 = e(1, 1); e02 = e(0, 2); e12 = e(1, 2);
  } else {
    const Eigen::Matrix2d e = closed_form_exponential(h, zeta);
    e00 = e(0, 0); e01 = e(0, 1); e10 = e(1, 0); e11 = e(1, 1);
    e02 = 1 - e00;  // the static solution y = (p, 0) is an equilibrium
    e12 = -e10;
  }
  t.a00 = e00;
  t.a01 = e01 / omega;
  t.a10 = e10 * omega;
  t.a11 = e11;
  t.b0 = e02 / (omega * omega);
  t.b1 = e12 / omega;
  return t;
}

ModalIntegrator::ModalIntegrator(const Eigen::VectorXd& omega, const Eigen::VectorXd& zeta, double dt) : dt_(dt) {
  const Eigen::Index n = omega.size();
  if (zeta.size() != n) throw std::invalid_argument("ModalIntegrator: omega and zeta differ in size");
  for (auto* a : {&a00_, &a01_, &a10_, &a11_, &b0_, &b1_, &omega2_, &two_zeta_omega_}) a->resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const ModalTransition t = modal_transition(omega[k], zeta[k], dt);
    a00_[k] = t.a00; a01_[k] = t.a01; a10_[k] = t.a10; a11_[k] = t.a11; b0_[k] = t.b0; b1_[k] = t.b1;
    omega2_[k] = omega[k] * omega[k];
    two_zeta_omega_[k] = 2 * zeta[k] * omega[k];
  }
  q_ = v_ = acc_ = tmp_ = Eigen::VectorXd::Zero(n);
}

void ModalIntegrator::advance(Eigen::VectorXd& q, Eigen::VectorXd& qdot, const Eigen::VectorXd& f) {
  tmp_.array() = a00_ * q.array() + a01_ * qdot.array() + b0_ * f.array();
  qdot.array() = a10_ * q.array() + a11_ * qdot.array() + b1_ * f.array();
  q.swap(tmp_);
}

void ModalIntegrator::step(const Eigen::VectorXd& f) {
  advance(q_, v_, f);
  acc_.array() = f.array() - two_zeta_omega_ * v_.array() - omega2_ * q_.array();
  ++steps_;
}

void ModalIntegrator::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  if (q.size() != q_.size() || qdot.size() != v_.size()) throw std::invalid_argument("ModalIntegrator: state size");
  q_ = q;
  v_ = qdot;
  acc_ = -(two_zeta_omega_ * v_.array() + omega2_ * q_.array()).matrix();
}

void ModalIntegrator::reset() {
  q_.setZero();
  v_.setZero();
  acc_.setZero();
  steps_ = 0;
}

}  // namespace pdamp::fem
