#pragma once
// Modal analysis: the lowest n eigenpairs of K phi = lambda M phi (lambda = omega^2) of the
// constrained model.
//
// Method. Large models: Lanczos (Spectra::SymGEigsShiftSolver, shift-invert mode) on
// (K - sigma M)^-1 M with a sparse LDL^T factorisation (Eigen::SimplicialLDLT, AMD ordering).
// The shift sigma is a small negative number, so that K - sigma M is positive definite even for
// an unconstrained structure (rigid-body modes at lambda = 0) and the eigenvalues nearest to it are
// the lowest ones. Small models (free DOFs <= kDenseLimit): dense generalized symmetric solver
// (Cholesky of M + symmetric QR), all modes. Shapes are normalised to phi^T M phi = 1, signs fixed
// so that the largest translation component of each shape is positive (repeatable output).
// Modes with omega^2 below 2e-14 max_i(K_ii / M_ii) (about 100 times the round-off level of the
// eigenvalues) are rigid-body modes: frequency 0, counted in ModalModel::rigid_modes. Meshes so
// fine that their lowest elastic eigenvalue falls below that (beams of thousands of elements)
// cannot tell an elastic mode from round-off in double precision.
// Reference: Spectra 1.0 documentation; B. N. Parlett, The Symmetric Eigenvalue Problem (1998).
#include <string>

#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/damping.hpp"
#include "pdamp/fem/modal_model.hpp"

namespace pdamp::fem {

inline constexpr int kDenseLimit = 600;

struct ModalOptions {
  int count = 10;
  MassKind mass = MassKind::Consistent;
  DampingSpec damping;
  double tolerance = 1e-12;     // relative convergence tolerance of the Lanczos iteration
  // Where `count` came from, for the error message ("case.toml:12: structure.modes.count").
  std::string count_origin = "modal analysis: number of modes";
};

ModalModel solve_modes(const Model& model, const ModalOptions& options);
// Same, on an assembled system (the model gives the node count and the mass centre).
ModalModel solve_modes(const Model& model, const AssembledSystem& system, const ModalOptions& options);

// Mass centre of the model (first moments of the full mass matrix, offset point masses
// included), m.
Vector3 mass_centre(const Model& model, MassKind kind);

}  // namespace pdamp::fem
