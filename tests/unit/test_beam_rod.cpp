// The rod (BeamSection::rod, Nastran CROD): axial and torsional stiffness only, any orientation,
// a mass with no rotational coupling, and a fixed-free rod's axial modes.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/beam3d.hpp"
#include "pdamp/fem/modal_solver.hpp"

namespace {

using namespace pdamp::fem;

const Material kSteel{2.1e11, 0.3, 7850.0};

BeamSection rod(double area, double torsion) {
  BeamSection s;
  s.rod = true;
  s.area = area;
  s.torsion = torsion;
  s.iy = s.iz = 0;
  return s;
}

TEST(FemRod, AxialAndTorsionOnly) {
  // A rod along a skew direction: K has rank 2, the nonzero eigenvalues are 2 EA/L and 2 GJ/L
  // (eigenvectors u1 = -u2 along the axis, and the same in rotation), and a transverse or bending
  // motion costs nothing. The orientation is irrelevant (here parallel to the rod: accepted).
  const Vector3 x0(0.1, -0.2, 0.3), d = Vector3(1, 2, 2).normalized();
  const double l = 0.7, a = 3e-4, j = 2e-8;
  BeamSection s = rod(a, j);
  s.orientation = d;
  const Matrix12 k = beam_stiffness(x0, x0 + l * d, s, kSteel);
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Matrix12>(k).eigenvalues();
  const double ea = kSteel.youngs_modulus * a / l, gj = kSteel.shear_modulus() * j / l;
  int zeros = 0;
  for (int i = 0; i < 12; ++i) zeros += std::abs(ev[i]) < 1e-9 * ea;
  EXPECT_EQ(zeros, 10);
  EXPECT_NEAR(ev.maxCoeff(), 2 * ea, 1e-12 * ea);
  EXPECT_NEAR(ev[10], 2 * gj, 1e-9 * gj);
  // Stretch: u = (0, eps L d) gives the axial force EA eps at each end.
  Eigen::Matrix<double, 12, 1> u = Eigen::Matrix<double, 12, 1>::Zero();
  u.segment<3>(6) = 1e-4 * l * d;
  const Eigen::Matrix<double, 12, 1> f = k * u;
  EXPECT_LT((f.segment<3>(6) - kSteel.youngs_modulus * a * 1e-4 * d).norm(), 1e-9 * kSteel.youngs_modulus * a * 1e-4);
  // A transverse displacement of one end or a bending rotation: no force.
  u.setZero();
  u.segment<3>(6) = d.unitOrthogonal();
  u.segment<3>(3) = d.unitOrthogonal();
  EXPECT_LT((k * u).norm(), 1e-9 * ea);
  // Orientation never changes a rod.
  s.orientation = Vector3(0, 0, 1);
  EXPECT_LT((beam_stiffness(x0, x0 + l * d, s, kSteel) - k).norm(), 1e-9 * ea);
}

TEST(FemRod, MassIsTranslationalAndPolar) {
  // Total translational mass rho A L along every axis, polar inertia rho J L, nothing on the
  // bending rotations (they have no stiffness either, so the assembly leaves them out).
  const double l = 2.0, a = 1e-4, j = 3e-9;
  const Matrix12 m = beam_consistent_mass(Vector3::Zero(), Vector3(l, 0, 0), rod(a, j), kSteel);
  for (int c = 0; c < 3; ++c) {
    Eigen::Matrix<double, 12, 1> r = Eigen::Matrix<double, 12, 1>::Zero();
    r[c] = r[6 + c] = 1;
    EXPECT_NEAR(r.dot(m * r), kSteel.density * a * l, 1e-15);
  }
  EXPECT_NEAR(m(3, 3) + m(9, 9) + 2 * m(3, 9), kSteel.density * j * l, 1e-20);
  for (int c : {4, 5, 10, 11}) EXPECT_EQ(m.row(c).norm(), 0.0);
}

TEST(FemRod, ValidateAcceptsZeroBendingOnlyForRods) {
  Model m;
  m.add_material(kSteel);
  m.add_node({0, 0, 0});
  m.add_node({1, 0, 0});
  m.beam_sections.push_back(rod(1e-4, 0.0));
  m.beams.push_back({{0, 1}, 0});
  EXPECT_NO_THROW(m.validate());
  m.beam_sections[0].rod = false;
  EXPECT_THROW(m.validate(), pdamp::InputError);
  m.beam_sections[0].rod = true;
  m.beam_sections[0].area = 0;
  EXPECT_THROW(m.validate(), pdamp::InputError);
}

TEST(FemRod, FixedFreeAxialModes) {
  // A fixed-free rod of 40 elements, lateral and torsional DOFs held: axial modes
  // f_n = (2n - 1) c / (4 L), c = sqrt(E / rho). The consistent linear element converges from
  // above with error (k h)^2 / 24 relative for the n-th mode (k = (2n-1) pi / 2L, h = L / 40):
  // 2e-4 for mode 1, 2e-3 for mode 3; the bounds below allow 1.5 times that.
  const int ne = 40;
  const double l = 1.0, a = 1e-4;
  Model m;
  m.add_material(kSteel);
  m.beam_sections.push_back(rod(a, 1e-9));
  for (int i = 0; i <= ne; ++i) m.add_node({l * i / ne, 0, 0});
  for (int i = 0; i < ne; ++i) m.beams.push_back({{i, i + 1}, 0});
  for (int c = 0; c < 6; ++c) m.fix_dof(0, c);
  for (int i = 1; i <= ne; ++i)
    for (int c : {1, 2, 3}) m.fix_dof(i, c);
  ModalOptions o;
  o.count = 3;
  const Eigen::VectorXd f = solve_modes(m, o).frequencies_hz();
  const double c = std::sqrt(kSteel.youngs_modulus / kSteel.density);
  for (int n = 1; n <= 3; ++n) {
    const double exact = (2 * n - 1) * c / (4 * l);
    const double kh = (2 * n - 1) * std::numbers::pi / (2 * l) * (l / ne);
    EXPECT_GT(f[n - 1], exact);
    EXPECT_LT(f[n - 1] / exact - 1, 1.5 * kh * kh / 24) << "mode " << n;
  }
}

}  // namespace
