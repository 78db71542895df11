// Element-level checks: rigid-body modes of single elements, mass totals, and the membrane and
// bending patch tests of MacNeal & Harder (distorted five-element patch), flat and rotated in 3-D.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <functional>

#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/beam3d.hpp"
#include "pdamp/fem/mass_lumping.hpp"
#include "pdamp/fem/shell_mitc4.hpp"

namespace {

using namespace pdamp::fem;

const Material kSteel{2.1e11, 0.3, 7850.0};

// A general rotation (about a skew axis) to place elements off the global planes.
Eigen::Matrix3d skew_rotation() {
  return Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix();
}

int count_zero_eigenvalues(const Eigen::MatrixXd& k, double relative) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues();
  int zeros = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) zeros += std::abs(ev[i]) < relative * ev.cwiseAbs().maxCoeff();
  return zeros;
}

TEST(FemShellElement, ExactlySixRigidBodyModes) {
  // Distorted quad, thickness/size 0.1 so that all deformation modes are well above round-off:
  // the smallest elastic eigenvalue (bending, E h^3 / 12) is ~1e-3 of the largest
  // (membrane, E h), while rigid-body modes sit at ~1e-15 of it. Threshold 1e-10 separates them.
  const Eigen::Matrix3d r = skew_rotation();
  std::array<Vector3, 4> x = {Vector3(0, 0, 0), Vector3(1.1, 0.1, 0), Vector3(0.9, 1.2, 0), Vector3(-0.1, 0.8, 0)};
  for (auto& p : x) p = r * p + Vector3(0.3, -0.2, 0.5);
  const Matrix24 k = shell_stiffness(x, 0.1, kSteel);
  EXPECT_EQ(count_zero_eigenvalues(k, 1e-10), 6);
  EXPECT_EQ(count_zero_eigenvalues(k, 1e-7), 6);  // and no near-zero (spurious) mode
}

TEST(FemBeamElement, ExactlySixRigidBodyModes) {
  BeamSection s = rectangular_section(0.02, 0.01, 0.3);
  for (auto theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
    s.theory = theory;
    const Matrix12 k = beam_stiffness(Vector3(0.1, 0.2, 0.3), Vector3(0.5, -0.1, 0.6), s, kSteel);
    EXPECT_EQ(count_zero_eigenvalues(k, 1e-12), 6);
  }
}

TEST(FemShellElement, MassTotals) {
  // Rigid translation picks the element mass rho h A exactly, for consistent and HRZ-lumped mass.
  const Eigen::Matrix3d r = skew_rotation();
  std::array<Vector3, 4> x = {Vector3(0, 0, 0), Vector3(2, 0, 0), Vector3(2.5, 1, 0), Vector3(0, 1.5, 0)};
  const double area = 0.5 * ((x[2] - x[0]).cross(x[3] - x[1])).norm();
  for (auto& p : x) p = r * p;
  const double h = 0.01, mass = kSteel.density * h * area;
  const Matrix24 m = shell_consistent_mass(x, h, kSteel);
  const Eigen::VectorXd lumped = hrz_lumped_diagonal(m);
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(24);
    for (int n = 0; n < 4; ++n) u[6 * n + c] = 1.0;
    EXPECT_NEAR(u.dot(m * u) / mass, 1.0, 1e-12);
    EXPECT_NEAR(u.dot(lumped.cwiseProduct(u)) / mass, 1.0, 1e-12);
  }
  EXPECT_GT(lumped.minCoeff(), 0.0);
}

TEST(FemBeamElement, MassTotals) {
  const BeamSection s = circular_section(0.01, 0.3);
  const Vector3 a(0, 0, 0), b(0.3, 0.4, 0);  // length 0.5
  const double mass = kSteel.density * s.area * 0.5;
  const Matrix12 m = beam_consistent_mass(a, b, s, kSteel);
  const Eigen::VectorXd lumped = hrz_lumped_diagonal(m);
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(12);
    u[c] = u[6 + c] = 1.0;
    EXPECT_NEAR(u.dot(m * u) / mass, 1.0, 1e-12);
    EXPECT_NEAR(u.dot(lumped.cwiseProduct(u)) / mass, 1.0, 1e-12);
  }
  EXPECT_GT(lumped.minCoeff(), 0.0);
}

// MacNeal-Harder patch: rectangle 0.24 x 0.12 with four interior nodes, five distorted quads.
Model patch_model(const Eigen::Matrix3d& r, double thickness) {
  Model m;
  m.add_material(kSteel);
  m.shell_sections.push_back({thickness, 0});
  const double xy[8][2] = {{0, 0}, {0.24, 0}, {0.24, 0.12}, {0, 0.12}, {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  for (const auto& p : xy) m.add_node(r * Vector3(p[0], p[1], 0));
  for (const auto& e : {std::array<int, 4>{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}})
    m.shells.push_back({e, 0});
  return m;
}

// Solves for the interior nodes (4..7) with every DOF of the corner nodes (0..3) prescribed
// from `field` (local patch coordinates -> local 6-vector), and returns the largest error of the
// interior DOFs relative to the largest prescribed value.
double patch_error(const Eigen::Matrix3d& r, double thickness, const std::function<Vector6(double, double)>& field) {
  const Model m = patch_model(r, thickness);
  const Eigen::MatrixXd k(assemble_full_stiffness(m));
  Eigen::VectorXd exact(48);
  for (int n = 0; n < 8; ++n) {
    const Vector3 local = r.transpose() * m.nodes[static_cast<std::size_t>(n)];
    const Vector6 f = field(local.x(), local.y());
    exact.segment<3>(6 * n) = r * f.head<3>();
    exact.segment<3>(6 * n + 3) = r * f.tail<3>();
  }
  const Eigen::MatrixXd kii = k.bottomRightCorner(24, 24), kib = k.bottomLeftCorner(24, 24);
  const Eigen::VectorXd ui = kii.fullPivLu().solve(-kib * exact.head(24));
  return (ui - exact.tail(24)).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
}

TEST(FemShellElement, MembranePatchTest) {
  // Constant strain u = 1e-3 (x + y/2), v = 1e-3 (y + x/2): bilinear interpolation represents it
  // exactly and the drilling rotation omega = (v,x - u,y)/2 = 0, so the interior nodes must be
  // exact to round-off (1e-9 allows for the conditioning of K_II).
  const auto field = [](double x, double y) {
    Vector6 f = Vector6::Zero();
    f[0] = 1e-3 * (x + y / 2);
    f[1] = 1e-3 * (y + x / 2);
    return f;
  };
  EXPECT_LT(patch_error(Eigen::Matrix3d::Identity(), 0.001, field), 1e-9);
  EXPECT_LT(patch_error(skew_rotation(), 0.001, field), 1e-9);
}

TEST(FemShellElement, BendingPatchTest) {
  // Constant curvature w = 1e-3 (x^2 + x y + y^2)/2 with Kirchhoff rotations theta_x = w,y,
  // theta_y = -w,x: the MITC4 tying-point shear strains vanish exactly for this field (the
  // mid-side secant slope of a quadratic equals its tangent), the rotations are linear, so the
  // element must reproduce it exactly on the distorted patch (thin: span/thickness = 240).
  const auto field = [](double x, double y) {
    Vector6 f = Vector6::Zero();
    f[2] = 1e-3 * (x * x + x * y + y * y) / 2;
    f[3] = 1e-3 * (x / 2 + y);    // w,y
    f[4] = -1e-3 * (x + y / 2);   // -w,x
    return f;
  };
  EXPECT_LT(patch_error(Eigen::Matrix3d::Identity(), 0.001, field), 1e-9);
  EXPECT_LT(patch_error(skew_rotation(), 0.001, field), 1e-9);
  // Control: a cubic deflection (non-constant moment) is not in the element's space, so the
  // same check must see a clear error; otherwise the test would prove nothing.
  const auto cubic = [](double x, double y) {
    Vector6 f = Vector6::Zero();
    f[2] = 1e-1 * x * x * x;
    f[4] = -3e-1 * x * x;
    (void)y;
    return f;
  };
  EXPECT_GT(patch_error(Eigen::Matrix3d::Identity(), 0.001, cubic), 1e-4);
}

}  // namespace
