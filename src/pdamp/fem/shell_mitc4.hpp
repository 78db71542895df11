#pragma once
// Four-node flat shell element: MITC4 plate bending and transverse shear (Bathe & Dvorkin),
// bilinear membrane, and a small drilling-rotation penalty. 24 DOFs: six per node (global frame).
//
// Geometry. Local frame of the element: normal n = (x2 - x0) x (x3 - x1) / |...|, e1 along the
// mid-side line from edge 3-0 to edge 1-2 projected on the plane, e2 = n x e1. The element is
// formulated on the mean plane through the centroid. A warped quad (nodes at heights z_i off that
// plane, as in a faceted twisted blade) is joined to its nodes by rigid offsets (warping
// correction): the flat element's DOFs at the projected points are u_p = u - z_i theta_y,
// v_p = v + z_i theta_x (local axes), so rigid-body motions of the real nodes stay strain-free.
// Valid for mild warp (a few degrees per element).
//
// Kinematics (Reissner-Mindlin, local axes x, y in plane, z along n; rotations theta_x, theta_y
// are rotation-vector components, right hand):
//   u(z) = u0 + z theta_y,   v(z) = v0 - z theta_x,   w(z) = w0
//   membrane  eps = [u0,x ; v0,y ; u0,y + v0,x]                      N = D_m eps,  D_m = E h/(1-nu^2) [..]
//   bending   kappa = [theta_y,x ; -theta_x,y ; theta_y,y - theta_x,x]  M = D_b kappa, D_b = E h^3/(12(1-nu^2)) [..]
//   shear     gamma = [w,x + theta_y ; w,y - theta_x]                   Q = k G h gamma,  k = 5/6
// MITC4 shear: the covariant shear strains gamma_xi = w,xi + beta . x,xi (beta = (theta_y, -theta_x))
// are sampled at the mid-sides A (0,1), C (0,-1) and B (-1,0), D (1,0) and interpolated
//   gamma_xi = (1+eta)/2 gamma_xi^A + (1-eta)/2 gamma_xi^C,  gamma_eta = (1-xi)/2 gamma_eta^B + (1+xi)/2 gamma_eta^D,
// then mapped to Cartesian with the inverse Jacobian. This removes shear locking: the element is
// accurate for thin plates (span/thickness up to 1e3 and more) and passes the constant-moment
// patch test. All terms use 2 x 2 Gauss integration (no spurious zero-energy modes).
// Drilling: energy 1/2 alpha G h int (theta_z - omega)^2 dA with omega = (v,x - u,y)/2 (Hughes &
// Brezzi), alpha = kDrillPenalty = 1 (gamma = G, Hughes & Brezzi's choice); rigid rotations about
// n cost nothing, so an unconstrained element has exactly six zero-energy modes. On a flat plate
// the drilling rotation is decoupled from bending and only stiffens coarse in-plane modes a little
// (+0.2 % on the 20 x 6 plate's first in-plane mode against alpha = 1e-3). On a non-coplanar mesh
// (a twisted blade) a node's rotation about one element's normal is part of its neighbours'
// bending, and a weak penalty leaves it nearly free: with alpha = 1e-3 a strip of 60 degrees
// pre-twist came out 2.3 % soft in bending against CalculiX and did not approach it under mesh
// refinement (20 x 6 to 80 x 24); with alpha = 1 it is within 0.3 % (tests/physics/test_fem_plate_tri.cpp).
//
// Mass: consistent, rho h int N^T N for u, v, w, rho h^3/12 int N^T N for theta_x, theta_y
// (rotary inertia of the Mindlin plate), and a fictitious drilling inertia
// kDrillInertia rho h^3/12 int N^T N which keeps M positive definite with the drilling mode far
// above the structural ones. kDrillInertia = 10 keeps the drilling stiffness-to-inertia ratio
// 1.2 G / (rho h^2) (with alpha = 1): larger, its modes would be so far above the structure's
// that the modal solver's round-off threshold (set from the largest K_ii / M_ii) would swallow
// the first modes of a thin plate; it is still ~1e-3 of the in-plane rotary inertia of an
// element's own mass for h / element size = 0.05, so it does not change structural modes. Lumped: the HRZ diagonal (mass_lumping.hpp).
//
// References: E. N. Dvorkin, K.-J. Bathe, "A continuum mechanics based four-node shell element
// for general nonlinear analysis", Eng. Comput. 1 (1984) 77-88; K.-J. Bathe, E. N. Dvorkin, "A
// four-node plate bending element based on Mindlin/Reissner plate theory and a mixed
// interpolation", IJNME 21 (1985) 367-383; T. J. R. Hughes, F. Brezzi, "On drilling degrees of
// freedom", CMAME 72 (1989) 105-121; K.-J. Bathe, Finite Element Procedures (1996), sec. 5.4.
#include <Eigen/Core>

#include <array>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

using Matrix24 = Eigen::Matrix<double, 24, 24>;

inline constexpr double kShellShearFactor = 5.0 / 6.0;
inline constexpr double kDrillPenalty = 1.0;
inline constexpr double kDrillInertia = 10.0;

// Element frame: rows of `rotation` are e1, e2, n (local = rotation * global); `local` holds the
// in-plane coordinates of the four nodes relative to the centroid.
struct ShellFrame {
  Eigen::Matrix3d rotation;
  Vector3 centroid;
  std::array<Eigen::Vector2d, 4> local;
  std::array<double, 4> warp{};  // heights of the nodes above the mean plane, m
  double area = 0.0;
};

ShellFrame shell_frame(const std::array<Vector3, 4>& x);

// Bilinear shape functions and their natural derivatives at (xi, eta) in [-1, 1]^2.
Eigen::Vector4d quad_shape(double xi, double eta);

// Element matrices in the global frame, DOFs ordered node by node (ux, uy, uz, rx, ry, rz).
Matrix24 shell_stiffness(const std::array<Vector3, 4>& x, double thickness, const Material& m);
Matrix24 shell_consistent_mass(const std::array<Vector3, 4>& x, double thickness, const Material& m);

}  // namespace pdamp::fem
