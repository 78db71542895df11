#pragma once
// Assembly of the global sparse stiffness and mass matrices, with the fixed DOFs eliminated.
//
// The free-DOF system is  M_ff u_f'' + C_ff u_f' + K_ff u_f = f_f ; fixed DOFs are held at zero
// (homogeneous constraints), so eliminating them is just dropping their rows and columns. DOFs that
// no element, spring or mass touches (zero stiffness and zero mass) are fixed automatically so
// the system stays regular (e.g. the unused DOFs of an SDOF node). Matrices are symmetric, both
// triangles stored, column-major (Eigen::SparseMatrix<double>).
//
// Rigid and interpolation links (constraints.hpp) add exact multipoint constraints: the dependent
// DOFs are eliminated too, u_full = T u_r with T (num_global x num_free) holding an identity row
// per retained DOF and the link coefficients in the rows of dependent DOFs; then
// K_r = T^T K T, M_r = T^T M T, and loads reduce as f_r = T^T f. Without links T is the plain
// selection of the free DOFs and is not stored (the matrices and maps are exactly those of the
// selection).
#include <Eigen/SparseCore>

#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

enum class MassKind { Consistent, Lumped };

using SparseMatrix = Eigen::SparseMatrix<double>;

// Global DOF (6 * node + component) <-> free-DOF index. Every free (retained) DOF is one global
// DOF; dependent DOFs of links have free_index -1 like fixed ones, and follow from `transform`.
struct DofMap {
  std::vector<int> free_index;   // per global DOF; -1 when fixed or dependent
  std::vector<int> global_index; // per free DOF
  SparseMatrix transform;        // T, num_global x num_free; empty (0 x 0) when the model has no links
  int num_free() const { return static_cast<int>(global_index.size()); }
  int num_global() const { return static_cast<int>(free_index.size()); }
  bool has_links() const { return transform.rows() > 0; }
  // Full-length displacement (fixed DOFs = 0, dependent DOFs from the links): T u_free.
  Eigen::VectorXd expand(const Eigen::VectorXd& free) const;
  // The free DOFs' values of a full-length displacement (exact inverse of expand for vectors
  // that satisfy the constraints, e.g. mode shapes and rigid-body motions).
  Eigen::VectorXd restrict(const Eigen::VectorXd& full) const;
  // A full-length load (forces and moments on global DOFs) as the work-equivalent load on the
  // free DOFs: T^T f (the selection of the free entries without links).
  Eigen::VectorXd reduce_load(const Eigen::VectorXd& full) const;
};

struct AssembledSystem {
  DofMap dofs;
  SparseMatrix stiffness;  // K_ff
  SparseMatrix mass;       // M_ff
};

// All global DOFs, no constraint applied (for patch tests and checks).
SparseMatrix assemble_full_stiffness(const Model& model);
SparseMatrix assemble_full_mass(const Model& model, MassKind kind);

// The constrained system. Throws InputError when nothing is left free.
AssembledSystem assemble(const Model& model, MassKind kind);

// Total translational mass of the model (kg), from the full mass matrix and a rigid translation.
double total_mass(const Model& model, MassKind kind = MassKind::Consistent);

// Rigid-body motion vectors (num_global x 6): columns are unit translations along x, y, z and unit
// rotations about x, y, z through `reference` (u = r x (x - reference) for rotations).
Eigen::MatrixXd rigid_body_vectors(const Model& model, const Vector3& reference);

}  // namespace pdamp::fem
