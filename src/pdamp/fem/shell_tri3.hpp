#pragma once
// Three-node flat shell element: DKT plate bending (discrete Kirchhoff triangle), Allman membrane
// with drilling rotations, and the same small drilling penalty as the MITC4 quad. 18 DOFs: six
// per node (global frame, ux, uy, uz, rx, ry, rz).
//
// Why DKT and not MITC3. The structures pdamp models are thin (span / thickness 30 to 1000),
// where Kirchhoff theory is exact to O((h/L)^2). DKT has no transverse shear, so it cannot lock,
// passes the constant-curvature patch test, has no spurious modes with 3-point integration, and
// converges at the rate of the MITC4 quad for bending frequencies. MITC3 without a bubble is
// known to be markedly stiffer (it needs the cubic bubble of MITC3+ to compete). The cost is that
// transverse shear flexibility of thick plates (h/L > 0.1) is not represented.
//
// Geometry. Local frame: e1 along node 0 -> node 1, n = (x1 - x0) x (x2 - x0) / |...|,
// e2 = n x e1; local coordinates (x, y) relative to the centroid.
//
// Bending (Batoz, Bathe & Ho 1980). Rotations of the normal beta_x = theta_y, beta_y = -theta_x
// (Kirchhoff: beta_x = -w,x, beta_y = -w,y; the same sign convention as shell_mitc4.hpp:
// u(z) = u0 + z theta_y, v(z) = v0 - z theta_x). beta is interpolated quadratically over the six
// nodes (corners 1..3, mid-sides 4 = 23, 5 = 31, 6 = 12); the mid-side rotations are removed by
// imposing, at the corners and mid-sides, beta + grad w = 0 along each side with w cubic along
// the side and the normal rotation linear along it. The result is
//   beta_x = H_x(xi, eta) . U,   beta_y = H_y(xi, eta) . U,   U = (w_i, theta_x,i, theta_y,i), i = 1..3
// with H_x, H_y as in Batoz et al., eqs. (28)-(29) (coefficients a_k, b_k, c_k, d_k, e_k of the
// side vectors x_ij = x_i - x_j, y_ij = y_i - y_j). Curvatures
//   kappa = [beta_x,x ; beta_y,y ; beta_x,y + beta_y,x],   M = D_b kappa,  D_b = E h^3 / (12 (1 - nu^2)) [..]
// K_b = int B^T D_b B dA, with B linear: the 3-point rule (mid-sides) integrates it exactly.
//
// Membrane (Allman 1984, in Cook's form). The displacement (u, v) is the quadratic field of the
// six-node triangle whose mid-side values on side i -> j (length L, outward normal n_ij for the
// counter-clockwise order) are
//   u_m = (u_i + u_j) / 2 + L / 8 (theta_z,j - theta_z,i) n_ij
// (the drilling rotations theta_z enter as the rotation of the side's normal fibre; for a pure
// in-plane bending field this reproduces the quadratic term exactly). Strains
//   eps = [u,x ; v,y ; u,y + v,x],  N = D_m eps,  D_m = E h / (1 - nu^2) [..];  3-point rule, exact.
// The field is unchanged by equal theta_z at all nodes, a spurious zero-energy mode that the
// drilling penalty removes: energy 1/2 alpha G h int (theta_z - omega)^2 dA, omega = (v,x - u,y)/2
// of the quadratic field, theta_z linear, alpha = kAllmanDrillPenalty = 1e-3. Unlike the MITC4
// quad, whose drilling rotation has no stiffness but the penalty (there alpha = 1), Allman's
// theta_z already carries membrane stiffness through the side bending, so the penalty only has to
// hold the one spurious mode and is kept small so as not to stiffen the membrane. A rigid in-plane
// rotation (theta_z = omega everywhere) costs nothing, so a free element has exactly six
// zero-energy modes.
//
// Mass: consistent. Membrane: the Allman field's own kinetic energy, rho h T_a^T M_LST T_a (so that
// theta_z has the inertia of the side bending it causes, and K and M share one field), plus
// kAllmanDrillInertia rho h^3/12 int N^T N on theta_z for the spurious mode (keeps M positive
// definite). Bending: linear shape functions, rho h int N^T N for w and rho h^3/12 int N^T N for
// theta_x, theta_y (rotary inertia, as MITC4), int N_i N_j dA = A (1 + delta_ij) / 12. Lumped:
// the HRZ diagonal (mass_lumping.hpp), as for the quads.
//
// References: J.-L. Batoz, K.-J. Bathe, L.-W. Ho, "A study of three-node triangular plate bending
// elements", IJNME 15 (1980) 1771-1812; D. J. Allman, "A compatible triangular element including
// vertex rotations for plane elasticity analysis", Comput. Struct. 19 (1984) 1-8; R. D. Cook,
// "On the Allman triangle and a related quadrilateral element", Comput. Struct. 22 (1986)
// 1065-1067; T. J. R. Hughes, F. Brezzi, "On drilling degrees of freedom", CMAME 72 (1989) 105-121.
#include <Eigen/Core>

#include <array>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

using Matrix18 = Eigen::Matrix<double, 18, 18>;

inline constexpr double kAllmanDrillPenalty = 1.0e-3;
inline constexpr double kAllmanDrillInertia = 1.0e-2;  // same penalty / inertia ratio as MITC4's drilling

// Rows of `rotation` are e1, e2, n (local = rotation * global); `local` the in-plane coordinates
// of the three nodes relative to the centroid.
struct TriFrame {
  Eigen::Matrix3d rotation;
  Vector3 centroid;
  std::array<Eigen::Vector2d, 3> local;
  double area = 0.0;
};

// Throws InputError for a degenerate triangle (coincident or collinear nodes).
TriFrame tri_frame(const std::array<Vector3, 3>& x);

// Element matrices in the global frame, DOFs ordered node by node (ux, uy, uz, rx, ry, rz).
Matrix18 tri_shell_stiffness(const std::array<Vector3, 3>& x, double thickness, const Material& m);
Matrix18 tri_shell_consistent_mass(const std::array<Vector3, 3>& x, double thickness, const Material& m);

}  // namespace pdamp::fem
