#include "pdamp/fem/beam3d.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "pdamp/core/error.hpp"

namespace pdamp::fem {

namespace {

Matrix12 to_global(const Matrix12& local, const Eigen::Matrix3d& r) {
  Matrix12 t = Matrix12::Zero();
  for (int b = 0; b < 4; ++b) t.block<3, 3>(3 * b, 3 * b) = r;
  Matrix12 g = t.transpose() * local * t;
  return 0.5 * (g + g.transpose());
}

// Scatter a 4x4 bending block acting on local DOFs (a0, b0, a1, b1) = (6*0+ia, 6*0+ib, 6+ia, 6+ib).
void add_block(Matrix12& k, const Eigen::Matrix4d& blk, int ia, int ib) {
  const int idx[4] = {ia, ib, 6 + ia, 6 + ib};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) k(idx[i], idx[j]) += blk(i, j);
}

void add_pair(Matrix12& k, double a, double b, int c) {
  k(c, c) += a;
  k(c + 6, c + 6) += a;
  k(c, c + 6) += b;
  k(c + 6, c) += b;
}

// Bending block for (v, theta_z) when sign = +1, for (w, theta_y) when sign = -1.
Eigen::Matrix4d bending_stiffness(double ei, double phi, double l, double sign) {
  const double s = sign * l;
  Eigen::Matrix4d b;
  b << 12, 6 * s, -12, 6 * s,
       6 * s, (4 + phi) * l * l, -6 * s, (2 - phi) * l * l,
       -12, -6 * s, 12, -6 * s,
       6 * s, (2 - phi) * l * l, -6 * s, (4 + phi) * l * l;
  return b * (ei / ((1 + phi) * l * l * l));
}

Eigen::Matrix4d bending_mass(double m, double l, double sign) {
  const double s = sign * l;
  Eigen::Matrix4d b;
  b << 156, 22 * s, 54, -13 * s,
       22 * s, 4 * l * l, 13 * s, -3 * l * l,
       54, 13 * s, 156, -22 * s,
       -13 * s, -3 * l * l, -22 * s, 4 * l * l;
  return b * (m / 420.0);
}

// Section rotary inertia rho I int psi^2 dx with the section rotation psi interpolated linearly
// between the nodal rotations (Timoshenko: the rotation DOFs are section rotations, not slopes).
Eigen::Matrix4d rotary_mass(double rho_i, double l) {
  Eigen::Matrix4d b = Eigen::Matrix4d::Zero();
  b(1, 1) = b(3, 3) = 2;
  b(1, 3) = b(3, 1) = 1;
  return b * (rho_i * l / 6.0);
}

// The element's rotation; a rod takes any orientation (its stiffness and mass are the same about
// its axis), so a parallel one is replaced by the global axis least aligned with the rod.
Eigen::Matrix3d section_rotation(const Vector3& x0, const Vector3& x1, const BeamSection& s) {
  if (s.rod) {
    const Vector3 d = (x1 - x0).normalized();
    const Vector3 o = s.orientation;
    if (!(o.norm() > 0) || o.cross(d).norm() <= 1e-6 * o.norm()) {
      Eigen::Index axis = 0;
      d.cwiseAbs().minCoeff(&axis);
      return beam_rotation(x0, x1, Vector3::Unit(axis));
    }
  }
  return beam_rotation(x0, x1, s.orientation);
}

}  // namespace

Eigen::Matrix3d beam_rotation(const Vector3& x0, const Vector3& x1, const Vector3& orientation) {
  const Vector3 d = x1 - x0;
  const double l = d.norm();
  if (!(l > 0)) throw InputError("beam element: zero length");
  const Vector3 ex = d / l;
  Vector3 ez = orientation - orientation.dot(ex) * ex;
  if (!(ez.norm() > 1e-8 * orientation.norm()))
    throw InputError("beam element: the orientation vector is parallel to the beam axis");
  ez.normalize();
  const Vector3 ey = ez.cross(ex);
  Eigen::Matrix3d r;
  r.row(0) = ex.transpose();
  r.row(1) = ey.transpose();
  r.row(2) = ez.transpose();
  return r;
}

Matrix12 beam_stiffness(const Vector3& x0, const Vector3& x1, const BeamSection& s, const Material& m) {
  const Eigen::Matrix3d r = section_rotation(x0, x1, s);
  const double l = (x1 - x0).norm();
  const double e = m.youngs_modulus, g = m.shear_modulus();
  if (s.rod) {
    Matrix12 k = Matrix12::Zero();
    add_pair(k, e * s.area / l, -e * s.area / l, 0);
    add_pair(k, g * s.torsion / l, -g * s.torsion / l, 3);
    return to_global(k, r);
  }
  double phi_y = 0, phi_z = 0;
  if (s.theory == BeamTheory::Timoshenko) {
    phi_y = 12 * e * s.iz / (s.shear_factor_y * g * s.area * l * l);
    phi_z = 12 * e * s.iy / (s.shear_factor_z * g * s.area * l * l);
  }
  Matrix12 k = Matrix12::Zero();
  add_pair(k, e * s.area / l, -e * s.area / l, 0);
  add_pair(k, g * s.torsion / l, -g * s.torsion / l, 3);
  add_block(k, bending_stiffness(e * s.iz, phi_y, l, +1), 1, 5);
  add_block(k, bending_stiffness(e * s.iy, phi_z, l, -1), 2, 4);
  return to_global(k, r);
}

Matrix12 beam_consistent_mass(const Vector3& x0, const Vector3& x1, const BeamSection& s, const Material& m) {
  const Eigen::Matrix3d r = section_rotation(x0, x1, s);
  const double l = (x1 - x0).norm();
  const double rho = m.density, mass = rho * s.area * l;
  Matrix12 mm = Matrix12::Zero();
  if (s.rod) {
    for (int c = 0; c < 3; ++c) add_pair(mm, mass / 3, mass / 6, c);
    const double polar = rho * s.torsion * l;
    add_pair(mm, polar / 3, polar / 6, 3);
    return to_global(mm, r);
  }
  add_pair(mm, mass / 3, mass / 6, 0);
  const double polar = rho * (s.iy + s.iz) * l;
  add_pair(mm, polar / 3, polar / 6, 3);
  add_block(mm, bending_mass(mass, l, +1), 1, 5);
  add_block(mm, bending_mass(mass, l, -1), 2, 4);
  if (s.theory == BeamTheory::Timoshenko) {
    add_block(mm, rotary_mass(rho * s.iz, l), 1, 5);
    add_block(mm, rotary_mass(rho * s.iy, l), 2, 4);
  }
  return to_global(mm, r);
}

BeamSection rectangular_section(double width, double height, double nu) {
  BeamSection s;
  s.area = width * height;
  s.iy = width * height * height * height / 12;  // about local y: bending in x-z (height along z)
  s.iz = height * width * width * width / 12;
  const double a = std::max(width, height), b = std::min(width, height);
  // St Venant torsion constant of a rectangle (Roark, table 10.7): J = a b^3 (1/3 - 0.21 b/a (1 - b^4/(12 a^4))).
  s.torsion = a * b * b * b * (1.0 / 3.0 - 0.21 * (b / a) * (1 - std::pow(b / a, 4) / 12));
  // Cowper's shear coefficient of a rectangle.
  s.shear_factor_y = s.shear_factor_z = 10 * (1 + nu) / (12 + 11 * nu);
  return s;
}

BeamSection circular_section(double d, double nu) {
  BeamSection s;
  s.area = std::numbers::pi * d * d / 4;
  s.iy = s.iz = std::numbers::pi * std::pow(d, 4) / 64;
  s.torsion = 2 * s.iy;
  s.shear_factor_y = s.shear_factor_z = 6 * (1 + nu) / (7 + 6 * nu);
  return s;
}

}  // namespace pdamp::fem
