#pragma once
// Straight two-node 3-D beam element, 12 DOFs (six per node, global frame).
//
// Local axes: x from node 0 to node 1 (length L), z = the part of BeamSection::orientation normal
// to x, y = z x x. Local DOFs per node (u, v, w, theta_x, theta_y, theta_z). Small rotations are
// rotation-vector components, so v' = theta_z and w' = -theta_y for Euler-Bernoulli bending.
//   axial     EA/L [1 -1; -1 1]                     torsion  GJ/L [1 -1; -1 1]
//   bending in x-y (v, theta_z), with Phi_y = 12 E I_z / (kappa_y G A L^2):
//     E I_z / ((1 + Phi_y) L^3) [12 6L -12 6L; 6L (4+Phi_y)L^2 -6L (2-Phi_y)L^2; ...]
//   bending in x-z (w, theta_y): the same with I_y, Phi_z and the signs of the 6L terms flipped.
// Euler-Bernoulli: Phi = 0 (cubic Hermite, exact for end loads). Timoshenko: Phi from the shear
// factors; the element is then exact for end loads including shear deflection.
// Consistent mass: cubic-Hermite translational inertia rho A L / 420 [156 22L 54 -13L; ...],
// linear axial and torsional inertia (polar second moment I_y + I_z); the Timoshenko option adds
// the section rotary inertia rho I int psi^2 dx with the section rotation psi linear between the
// nodal rotations, rho I L / 6 [2 1; 1 2] (the rotation DOFs are section rotations there, not
// slopes; the slope-based form rho I/(30 L) [36 3L ...] would put rotary inertia on the shear
// deflection and was measured 9 % low on a thick beam's third mode). Lumped: HRZ (mass_lumping.hpp).
// Rod (BeamSection::rod, Nastran CROD): axial EA/L and torsion GJ/L only, no bending or shear
// stiffness; consistent mass linear in all three translations, rho A L / 6 [2 1; 1 2] each (the
// transverse motion of a rod is the linear interpolation of its ends, so no rotational inertia
// is coupled in), and the polar inertia rho J L / 6 [2 1; 1 2] about the axis (J is the polar
// moment of a circular section; Nastran's CROD carries no polar inertia, a difference only in
// the rod's own torsion modes). A rod's orientation does not matter; when it is parallel to the
// rod, a perpendicular is chosen.
// Validity: slender straight beams, small displacements, no warping, shear centre = centroid.
// Reference: J. S. Przemieniecki, Theory of Matrix Structural Analysis (1968), ch. 5 and 11.
#include <Eigen/Core>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

using Matrix12 = Eigen::Matrix<double, 12, 12>;

// Rows are the local axes x, y, z in global components (local = R * global).
Eigen::Matrix3d beam_rotation(const Vector3& x0, const Vector3& x1, const Vector3& orientation);

Matrix12 beam_stiffness(const Vector3& x0, const Vector3& x1, const BeamSection& s, const Material& m);
Matrix12 beam_consistent_mass(const Vector3& x0, const Vector3& x1, const BeamSection& s, const Material& m);

// Section properties of common shapes (local y = width direction, local z = height direction).
BeamSection rectangular_section(double width, double height, double poisson_ratio);
BeamSection circular_section(double diameter, double poisson_ratio);

}  // namespace pdamp::fem
