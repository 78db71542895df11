#pragma once
// Multipoint constraints from rigid links (Nastran RBE2) and interpolation links (RBE3), as exact
// linear relations u_d = sum_j c_dj u_j that eliminate the dependent DOFs d. The assembled system
// then lives on the remaining DOFs: u_full = T u_reduced (T has an identity row for every
// retained DOF, the coefficients c_dj in the row of a dependent DOF, zero rows for fixed DOFs),
// K_r = T^T K T, M_r = T^T M T, f_r = T^T f.
//
// RBE2 (independent node i, dependent node d, offset D = x_d - x_i, chosen components):
//   u_d = u_i + r_i x D   (translations),   r_d = r_i   (rotations).
// RBE3 (reference node R, independent nodes k with weights w_k and components c_k,
// offsets D_k = x_k - x_R): the reference motion q = (u_R, r_R) is the weighted least-squares
// rigid fit of the independent motions, the definition Nastran gives for RBE3:
//   minimise  sum_k (S_k (u_k - G_k q))^T W_k S_k (u_k - G_k q),   G_k = [[I, -[D_k]x], [0, I]],
// S_k selecting the components c_k, W_k = w_k on translations and w_k L_c^2 on rotations
// (L_c = mean |D_k|, Nastran's characteristic length, which makes the weights dimensionally
// consistent); hence q = A^-1 sum_k G_k^T S_k^T W_k S_k u_k,  A = sum_k G_k^T S_k^T W_k S_k G_k.
// The reference node's chosen components take the matching rows of q. An RBE3 adds no
// stiffness: a rigid motion of the independent nodes moves the reference rigidly with them.
//
// Chains (a dependent node of one link being independent in another) are resolved by
// substitution; a cycle, a DOF made dependent twice, a dependent DOF that is also fixed (SPC),
// or an RBE3 whose independent nodes do not determine the reference motion is an InputError
// naming the element and node.
#include <string>
#include <utility>
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

struct DependentDof {
  int dof = -1;                               // global DOF (6 * node + component)
  std::vector<std::pair<int, double>> terms;  // (global DOF, coefficient), none of them dependent
};

// Every dependent DOF of the model's links, resolved down to non-dependent DOFs (fixed DOFs may
// appear in the terms; they are held at zero). Sorted by DOF. Empty without links.
std::vector<DependentDof> link_constraints(const Model& model);

// "node 1042" with the node's label from the file where Model::node_labels is set, else its
// index.
std::string node_name(const Model& model, int node);

}  // namespace pdamp::fem
