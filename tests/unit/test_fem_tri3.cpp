// Three-node shell (DKT bending, Allman membrane): rigid-body modes, mass totals, and the
// membrane and bending patch tests on the MacNeal-Harder patch cut into triangles, flat and
// rotated in 3-D.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/locate.hpp"
#include "pdamp/fem/modal_solver.hpp"
#include "pdamp/io/mode_files.hpp"
#include "pdamp/fem/mass_lumping.hpp"
#include "pdamp/fem/shell_tri3.hpp"

namespace {

using namespace pdamp::fem;

const Material kSteel{2.1e11, 0.3, 7850.0};

Eigen::Matrix3d skew_rotation() { return Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix(); }

std::vector<double> sorted_abs_eigenvalues(const Eigen::MatrixXd& k) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues();
  std::vector<double> v;
  for (Eigen::Index i = 0; i < ev.size(); ++i) v.push_back(std::abs(ev[i]));
  std::sort(v.begin(), v.end());
  return v;
}

TEST(FemTriShellElement, ExactlySixRigidBodyModes) {
  // Scalene triangle placed off the global planes, thickness/size 0.1: the smallest elastic
  // eigenvalue (drilling penalty 1e-3 G h against membrane E h) is ~1e-5 of the largest, rigid
  // modes sit at round-off (~1e-15). The 7th eigenvalue above 1e-7 also shows that there is no
  // spurious mode (Allman's constant-drilling mode is held by the penalty).
  const Eigen::Matrix3d r = skew_rotation();
  std::array<Vector3, 3> x = {Vector3(0, 0, 0), Vector3(1.1, 0.1, 0), Vector3(0.3, 0.9, 0)};
  for (auto& p : x) p = r * p + Vector3(0.3, -0.2, 0.5);
  const Matrix18 k = tri_shell_stiffness(x, 0.1, kSteel);
  const auto ev = sorted_abs_eigenvalues(k);
  const double top = ev.back();
  for (int i = 0; i < 6; ++i) EXPECT_LT(ev[static_cast<std::size_t>(i)], 1e-10 * top) << i;
  EXPECT_GT(ev[6], 1e-7 * top);
  // Rigid-body motions themselves give zero strain energy (not just six small eigenvalues).
  for (int j = 0; j < 6; ++j) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(18);
    for (std::size_t n = 0; n < 3; ++n) {
      Vector3 axis = Vector3::Zero();
      if (j < 3) {
        axis[j] = 1;
        u.segment<3>(6 * static_cast<Eigen::Index>(n)) = axis;
      } else {
        axis[j - 3] = 1;
        u.segment<3>(6 * static_cast<Eigen::Index>(n)) = axis.cross(x[n]);
        u.segment<3>(6 * static_cast<Eigen::Index>(n) + 3) = axis;
      }
    }
    EXPECT_LT(u.dot(k * u), 1e-12 * top * u.squaredNorm()) << "rigid motion " << j;
  }
}

TEST(FemTriShellElement, DegenerateTriangleRefused) {
  const std::array<Vector3, 3> line = {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(2, 0, 0)};
  EXPECT_THROW(tri_shell_stiffness(line, 0.01, kSteel), pdamp::InputError);
}

TEST(FemTriShellElement, MassTotals) {
  // A rigid translation picks rho h A exactly, consistent and HRZ-lumped.
  const Eigen::Matrix3d r = skew_rotation();
  std::array<Vector3, 3> x = {Vector3(0, 0, 0), Vector3(2, 0, 0), Vector3(0.5, 1.5, 0)};
  for (auto& p : x) p = r * p;
  const double h = 0.01, mass = kSteel.density * h * 1.5;
  const Matrix18 m = tri_shell_consistent_mass(x, h, kSteel);
  const Eigen::VectorXd lumped = hrz_lumped_diagonal(m);
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(18);
    for (int n = 0; n < 3; ++n) u[6 * n + c] = 1.0;
    EXPECT_NEAR(u.dot(m * u) / mass, 1.0, 1e-12);
    EXPECT_NEAR(u.dot(lumped.cwiseProduct(u)) / mass, 1.0, 1e-12);
  }
  EXPECT_GT(lumped.minCoeff(), 0.0);
}

// MacNeal-Harder patch (0.24 x 0.12, four interior nodes), each of its five quads cut in two.
Model patch_model(const Eigen::Matrix3d& r, double thickness) {
  Model m;
  m.add_material(kSteel);
  m.shell_sections.push_back({thickness, 0});
  const double xy[8][2] = {{0, 0}, {0.24, 0}, {0.24, 0.12}, {0, 0.12}, {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  for (const auto& p : xy) m.add_node(r * Vector3(p[0], p[1], 0));
  for (const auto& q : {std::array<int, 4>{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}}) {
    m.triangles.push_back({{q[0], q[1], q[2]}, 0});
    m.triangles.push_back({{q[0], q[2], q[3]}, 0});
  }
  return m;
}

// Interior nodes (4..7) solved with the corner nodes (0..3) prescribed from `field`; the largest
// interior error relative to the largest prescribed value.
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

TEST(FemTriShellElement, MembranePatchTest) {
  // Constant strain with a rigid rotation: u = 1e-3 (x + 0.3 y), v = 1e-3 (0.2 x + y),
  // theta_z = omega = (v,x - u,y)/2 = -5e-5. Allman's field contains every linear field with
  // theta_z = omega (the mid-side corrections vanish for equal corner rotations) and the
  // drilling penalty is zero on it, so the interior is exact to round-off (1e-9: conditioning).
  const auto field = [](double x, double y) {
    Vector6 f = Vector6::Zero();
    f[0] = 1e-3 * (x + 0.3 * y);
    f[1] = 1e-3 * (0.2 * x + y);
    f[5] = 0.5e-3 * (0.2 - 0.3);
    return f;
  };
  EXPECT_LT(patch_error(Eigen::Matrix3d::Identity(), 0.001, field), 1e-9);
  EXPECT_LT(patch_error(skew_rotation(), 0.001, field), 1e-9);
  // Control: the same field with the drilling rotations off their consistent value is not a
  // solution; the check must see that.
  const auto wrong = [&](double x, double y) {
    Vector6 f = field(x, y);
    f[5] = 1e-3;
    return f;
  };
  EXPECT_GT(patch_error(Eigen::Matrix3d::Identity(), 0.001, wrong), 1e-4);
}

TEST(FemTriShellElement, BendingPatchTest) {
  // Constant curvature w = 1e-3 (x^2 + x y + y^2)/2 with theta_x = w,y, theta_y = -w,x: DKT
  // passes the constant-curvature patch test (Batoz et al. 1980), so the interior is exact.
  const auto field = [](double x, double y) {
    Vector6 f = Vector6::Zero();
    f[2] = 1e-3 * (x * x + x * y + y * y) / 2;
    f[3] = 1e-3 * (x / 2 + y);
    f[4] = -1e-3 * (x + y / 2);
    return f;
  };
  EXPECT_LT(patch_error(Eigen::Matrix3d::Identity(), 0.001, field), 1e-9);
  EXPECT_LT(patch_error(skew_rotation(), 0.001, field), 1e-9);
  const auto cubic = [](double x, double y) {
    Vector6 f = Vector6::Zero();
    f[2] = 1e-1 * x * x * x;
    f[4] = -3e-1 * x * x;
    (void)y;
    return f;
  };
  EXPECT_GT(patch_error(Eigen::Matrix3d::Identity(), 0.001, cubic), 1e-4);
}

TEST(FemTriShellElement, LocateOnTrianglesGivesBarycentricWeights) {
  // Plate 0.2 x 0.06 in 10 x 3 cells of two triangles. A point 1 mm above the mid-surface maps
  // to its vertical foot, with linear (barycentric) weights that sum to one and interpolate the
  // foot exactly; a point beyond the edge maps to the nearest point of the edge, weights in [0, 1].
  PlateSpec s;
  s.elements_x = 10;
  s.elements_y = 3;
  s.triangles = true;
  const Model m = build_rectangular_plate(s);
  const Location in = locate(m, Vector3(0.063, 0.027, 0.001));
  EXPECT_EQ(in.kind, Location::Kind::Triangle);
  EXPECT_NEAR(in.distance, 0.001, 1e-12);
  EXPECT_TRUE(in.inside());
  ASSERT_EQ(in.nodes.size(), 3u);
  double sum = 0;
  Vector3 x = Vector3::Zero();
  for (std::size_t i = 0; i < 3; ++i) {
    sum += in.weights[i];
    EXPECT_GE(in.weights[i], 0.0);
    x += in.weights[i] * m.nodes[static_cast<std::size_t>(in.nodes[i])];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_LT((x - Vector3(0.063, 0.027, 0.0)).norm(), 1e-12);
  const Location out = locate(m, Vector3(0.1, -0.01, 0.0));
  EXPECT_NEAR(out.distance, 0.01, 1e-12);
  EXPECT_NEAR(out.foot.y(), 0.0, 1e-12);
  EXPECT_FALSE(out.inside());
  for (double w : out.weights) EXPECT_TRUE(w >= 0 && w <= 1) << w;
}

TEST(FemTriShellElement, ModeFileWritesTriangleCells) {
  // VTK cell type 5 (VTK_TRIANGLE) for each of the 2 x 2 cells' two triangles, no quads (9).
  PlateSpec s;
  s.elements_x = 2;
  s.elements_y = 2;
  s.triangles = true;
  s.clamped = {PlateEdge::XMin};
  const Model m = build_rectangular_plate(s);
  ModalOptions o;
  o.count = 2;
  const std::string vtu = pdamp::io::modes_vtu(m, solve_modes(m, o));
  EXPECT_NE(vtu.find("NumberOfCells=\"8\""), std::string::npos);
  const auto types = vtu.substr(vtu.find("Name=\"types\""));
  EXPECT_NE(types.find(" 5\n"), std::string::npos) << types.substr(0, 200);
  EXPECT_EQ(types.substr(0, types.find("</DataArray>")).find(" 9\n"), std::string::npos);
}

}  // namespace
