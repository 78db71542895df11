#include "pdamp/fem/newmark.hpp"

#include <stdexcept>

#include "pdamp/core/error.hpp"

namespace pdamp::fem {

NewmarkIntegrator::NewmarkIntegrator(const AssembledSystem& s, double dt, double alpha, double beta)
    : sys_(s), dt_(dt), alpha_(alpha), beta_(beta) {
  if (!(dt > 0)) throw std::invalid_argument("NewmarkIntegrator: dt must be > 0");
  damping_ = alpha * s.mass + beta * s.stiffness;
  const SparseMatrix keff = s.stiffness + (2.0 / dt) * damping_ + (4.0 / (dt * dt)) * s.mass;
  keff_.compute(keff);
  if (keff_.info() != Eigen::Success) throw SimulationError("Newmark: factorisation of the effective stiffness failed");
  const Eigen::Index n = s.stiffness.rows();
  u_ = v_ = a_ = Eigen::VectorXd::Zero(n);
}

void NewmarkIntegrator::initialize(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0) {
  u_ = u0;
  v_ = v0;
  Eigen::SimplicialLDLT<SparseMatrix> msolve(sys_.mass);
  if (msolve.info() != Eigen::Success) throw SimulationError("Newmark: the mass matrix is singular");
  a_ = msolve.solve(f0 - damping_ * v0 - sys_.stiffness * u0);
}

void NewmarkIntegrator::step(const Eigen::VectorXd& f) {
  const double c0 = 4.0 / (dt_ * dt_), c1 = 4.0 / dt_, c2 = 2.0 / dt_;
  const Eigen::VectorXd rhs = f + sys_.mass * (c0 * u_ + c1 * v_ + a_) + damping_ * (c2 * u_ + v_);
  const Eigen::VectorXd u_new = keff_.solve(rhs);
  const Eigen::VectorXd a_new = c0 * (u_new - u_) - c1 * v_ - a_;
  v_ += 0.5 * dt_ * (a_ + a_new);
  u_ = u_new;
  a_ = a_new;
}

Eigen::VectorXd solve_static(const AssembledSystem& s, const Eigen::VectorXd& f) {
  Eigen::SimplicialLDLT<SparseMatrix> solver(s.stiffness);
  const Eigen::VectorXd d = solver.vectorD();
  const double dmax = d.cwiseAbs().maxCoeff();
  if (solver.info() != Eigen::Success || d.minCoeff() <= 1e-12 * dmax)
    throw InputError("static solution: the stiffness matrix is singular; the structure is not held (clamp a "
                     "node set or add springs)");
  return solver.solve(f);
}

Eigen::VectorXd nodal_load(const DofMap& dofs, int node, const Vector6& load) {
  if (dofs.has_links()) {
    // A load on a dependent DOF acts through the links: T^T f.
    Eigen::VectorXd full = Eigen::VectorXd::Zero(dofs.num_global());
    full.segment<6>(6 * node) = load;
    return dofs.reduce_load(full);
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.num_free());
  for (int c = 0; c < 6; ++c) {
    const int i = dofs.free_index.at(static_cast<std::size_t>(6 * node + c));
    if (i >= 0) f[i] = load[c];
  }
  return f;
}

}  // namespace pdamp::fem
