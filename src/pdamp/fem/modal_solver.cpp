#include "pdamp/fem/modal_solver.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include "pdamp/core/error.hpp"

namespace pdamp::fem {

namespace {

// y = (K - sigma M)^-1 x, the operator Spectra's shift-invert mode needs.
class ShiftInvertOp {
 public:
  using Scalar = double;
  ShiftInvertOp(const SparseMatrix& k, const SparseMatrix& m) : k_(k), m_(m) {}
  Eigen::Index rows() const { return k_.rows(); }
  Eigen::Index cols() const { return k_.cols(); }
  void set_shift(double sigma) {
    const SparseMatrix a = k_ - sigma * m_;
    solver_.compute(a);
    if (solver_.info() != Eigen::Success)
      throw SimulationError("modal analysis: factorisation of K - sigma M failed (is the structure held?)");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, k_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, k_.rows());
    y = solver_.solve(x);
  }

 private:
  const SparseMatrix& k_;
  const SparseMatrix& m_;
  Eigen::SimplicialLDLT<SparseMatrix> solver_;
};

struct Eigenpairs {
  Eigen::VectorXd lambda;
  Eigen::MatrixXd vectors;  // free DOFs x n
};

// Range of the diagonal ratios K_ii / M_ii over DOFs carrying both: the element-level eigenvalue
// scales. Round-off in computed eigenvalues is ~1e-16 of the largest.
struct EigenScale {
  double lo = 1.0, hi = 1.0;
};
EigenScale eigen_scale(const AssembledSystem& s) {
  const Eigen::VectorXd kd = s.stiffness.diagonal(), md = s.mass.diagonal();
  EigenScale e{std::numeric_limits<double>::infinity(), 0.0};
  for (Eigen::Index i = 0; i < kd.size(); ++i)
    if (kd[i] > 0 && md[i] > 0) {
      e.lo = std::min(e.lo, kd[i] / md[i]);
      e.hi = std::max(e.hi, kd[i] / md[i]);
    }
  if (!std::isfinite(e.lo)) e = {1.0, 1.0};
  return e;
}

Eigenpairs dense_solve(const AssembledSystem& s, int count) {
  const Eigen::MatrixXd k(s.stiffness), m(s.mass);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(k, m, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success)
    throw SimulationError("modal analysis: the mass matrix is not positive definite (a DOF without mass?)");
  return {es.eigenvalues().head(count), es.eigenvectors().leftCols(count)};
}

Eigenpairs lanczos_solve(const AssembledSystem& s, int count, double sigma, double tol) {
  ShiftInvertOp op(s.stiffness, s.mass);
  Spectra::SparseSymMatProd<double> bop(s.mass);
  const Eigen::Index n = s.stiffness.rows();
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * count + 1, count + 20));
  Spectra::SymGEigsShiftSolver<ShiftInvertOp, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      eigs(op, bop, count, ncv, sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 2000, tol, Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw SimulationError(fmt::format("modal analysis: the Lanczos iteration did not converge for {} modes", count));
  return {eigs.eigenvalues(), eigs.eigenvectors()};
}

}  // namespace

Vector3 mass_centre(const Model& model, MassKind kind) {
  // First moments from the rigid-body vectors about the origin (translations t_d, rotations
  // rho_d: u = e_d x x): for every mass, offset point masses included, rho_a^T M t_b sums
  // m e_b . (e_a x x), so  m c_x = rho_z^T M t_y = -rho_y^T M t_z  (and cyclically). Each
  // coordinate is taken from both pairs, weighted by the masses along the two translations.
  const SparseMatrix m = assemble_full_mass(model, kind);
  const Eigen::MatrixXd r = rigid_body_vectors(model, Vector3::Zero());
  const Eigen::MatrixXd mr = m * r;
  const Eigen::MatrixXd rr = r.transpose() * mr;  // 6 x 6 rigid-body mass about the origin
  Vector3 c = Vector3::Zero();
  for (int d = 0; d < 3; ++d) {
    const int a = (d + 1) % 3, b = (d + 2) % 3;  // c_d from (rho_b, t_a) and (rho_a, t_b)
    const double mass = rr(a, a) + rr(b, b);
    c[d] = mass > 0 ? (rr(3 + b, a) - rr(3 + a, b)) / mass : 0.0;
  }
  return c;
}

ModalModel solve_modes(const Model& model, const ModalOptions& options) {
  return solve_modes(model, assemble(model, options.mass), options);
}

ModalModel solve_modes(const Model& model, const AssembledSystem& s, const ModalOptions& options) {
  const int nfree = s.dofs.num_free();
  if (options.count < 1) throw InputError(fmt::format("{}: at least one mode is needed", options.count_origin));
  if (options.count > nfree)
    throw InputError(fmt::format("{}: {} modes asked for, but the model has only {} free degrees of freedom; allowed: [1, {}]",
                                 options.count_origin, options.count, nfree, nfree));
  const EigenScale scale = eigen_scale(s);
  // Shift: small and negative, so K - sigma M is positive definite with rigid-body modes, close
  // to the lowest eigenvalues (fast convergence), and not so small that K - sigma M is needlessly
  // ill-conditioned.
  const double sigma = -std::max(1e-6 * scale.lo, 1e-11 * scale.hi);
  Eigenpairs e = nfree <= kDenseLimit || options.count >= nfree / 2
                     ? dense_solve(s, options.count)
                     : lanczos_solve(s, options.count, sigma, options.tolerance);
  // Ascending order, mass normalisation, sign convention.
  std::vector<int> order(static_cast<std::size_t>(options.count));
  for (int i = 0; i < options.count; ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return e.lambda[a] < e.lambda[b]; });

  ModalModel out;
  out.free_dofs = nfree;
  out.omega.resize(options.count);
  out.shapes = Eigen::MatrixXd::Zero(model.num_dofs(), options.count);
  // Rigid-body eigenvalues come out at round-off level, ~2e-16 of the largest element scale;
  // the lowest elastic ones of practical meshes are above 1e-10 of it (a 90-element slender beam:
  // 2e-10; a 20 x 4 plate 0.5 mm thick: 6e-10).
  const double rigid_limit = 2e-14 * scale.hi;
  for (int k = 0; k < options.count; ++k) {
    const int src = order[static_cast<std::size_t>(k)];
    Eigen::VectorXd phi = e.vectors.col(src);
    phi /= std::sqrt(phi.dot(s.mass * phi));
    Eigen::Index imax = 0;
    double vmax = 0;
    for (Eigen::Index i = 0; i < phi.size(); ++i)
      if (s.dofs.global_index[static_cast<std::size_t>(i)] % kDofPerNode < 3 && std::abs(phi[i]) > vmax + 1e-12 * vmax) {
        vmax = std::abs(phi[i]);
        imax = i;
      }
    if (phi[imax] < 0) phi = -phi;
    const double lambda = e.lambda[src];
    if (lambda < rigid_limit) {
      out.omega[k] = 0.0;
      if (k == out.rigid_modes) ++out.rigid_modes;
    } else {
      out.omega[k] = std::sqrt(lambda);
    }
    out.shapes.col(k) = s.dofs.expand(phi);
  }
  out.zeta = modal_damping_ratios(out.omega, options.damping, out.rigid_modes);
  out.reference = mass_centre(model, options.mass);
  const Eigen::MatrixXd r = rigid_body_vectors(model, out.reference);
  Eigen::MatrixXd rf(nfree, 6);
  for (int j = 0; j < 6; ++j) rf.col(j) = s.dofs.restrict(r.col(j));
  const Eigen::MatrixXd mr = s.mass * rf;  // free DOFs x 6
  Eigen::MatrixXd phif(nfree, options.count);
  for (int k = 0; k < options.count; ++k) phif.col(k) = s.dofs.restrict(out.shapes.col(k));
  out.participation = mr.transpose() * phif;
  for (int j = 0; j < 6; ++j) out.rigid_mass[j] = rf.col(j).dot(mr.col(j));
  return out;
}

}  // namespace pdamp::fem
