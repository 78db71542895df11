#include "pdamp/fem/shell_tri3.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/shell_mitc4.hpp"

namespace pdamp::fem {

namespace {

constexpr int dof(int i, int c) { return 6 * i + c; }

// Mid-side points in (xi, eta): exact for quadratic integrands on a triangle, weight A / 3 each.
constexpr double kPoints[3][2] = {{0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}};

using Row6 = Eigen::Matrix<double, 1, 6>;

// Quadratic shape functions of the six-node triangle in Batoz's numbering (corners 1, 2, 3 at
// xi, eta = (0,0), (1,0), (0,1); 4 = mid 23, 5 = mid 31, 6 = mid 12), and their natural derivatives.
struct Quadratic {
  Row6 n, dxi, deta;
};

Quadratic quadratic(double xi, double eta) {
  const double l = 1 - xi - eta;
  Quadratic q;
  q.n << l * (2 * l - 1), xi * (2 * xi - 1), eta * (2 * eta - 1), 4 * xi * eta, 4 * eta * l, 4 * xi * l;
  q.dxi << 1 - 4 * l, 4 * xi - 1, 0, 4 * eta, -4 * eta, 4 * (l - xi);
  q.deta << 1 - 4 * l, 0, 4 * eta - 1, 4 * xi, 4 * (l - eta), -4 * xi;
  return q;
}

// DKT: beta_x = Cx * N, beta_y = Cy * N as rows over the nine bending DOFs (w, theta_x, theta_y
// per corner); Cx, Cy are 9 x 6 coefficient matrices on the quadratic shape functions.
struct DktCoefficients {
  Eigen::Matrix<double, 9, 6> cx = Eigen::Matrix<double, 9, 6>::Zero();
  Eigen::Matrix<double, 9, 6> cy = Eigen::Matrix<double, 9, 6>::Zero();
};

DktCoefficients dkt_coefficients(const std::array<Eigen::Vector2d, 3>& p) {
  // Sides k = 4, 5, 6 join corners (2,3), (3,1), (1,2); x_ij = x_i - x_j.
  double a[3], b[3], c[3], d[3], e[3];
  const int si[3] = {1, 2, 0}, sj[3] = {2, 0, 1};
  for (int k = 0; k < 3; ++k) {
    const double x = p[static_cast<std::size_t>(si[k])].x() - p[static_cast<std::size_t>(sj[k])].x();
    const double y = p[static_cast<std::size_t>(si[k])].y() - p[static_cast<std::size_t>(sj[k])].y();
    const double l2 = x * x + y * y;
    a[k] = -x / l2;
    b[k] = 0.75 * x * y / l2;
    c[k] = (0.25 * x * x - 0.5 * y * y) / l2;
    d[k] = -y / l2;
    e[k] = (0.25 * y * y - 0.5 * x * x) / l2;
  }
  // Column of N4, N5, N6 = side index 0, 1, 2 + 3.
  DktCoefficients r;
  auto& X = r.cx;
  auto& Y = r.cy;
  // Corner i (0..2) and the two sides meeting there: side "after" (s1) and "before" (s0), as in
  // Batoz eq. (28): node 1 uses sides 6 (12) and 5 (31), node 2 uses 4 (23) and 6, node 3 uses 5 and 4.
  const int s_plus[3] = {2, 0, 1};   // k = 6, 4, 5
  const int s_minus[3] = {1, 2, 0};  // k = 5, 6, 4
  for (int i = 0; i < 3; ++i) {
    const int kp = s_plus[i], km = s_minus[i];
    const int cp = 3 + kp, cm = 3 + km;
    X(3 * i, cp) = 1.5 * a[kp];
    X(3 * i, cm) = -1.5 * a[km];
    X(3 * i + 1, cm) = b[km];
    X(3 * i + 1, cp) = b[kp];
    X(3 * i + 2, i) = 1.0;
    X(3 * i + 2, cm) = -c[km];
    X(3 * i + 2, cp) = -c[kp];
    Y(3 * i, cp) = 1.5 * d[kp];
    Y(3 * i, cm) = -1.5 * d[km];
    Y(3 * i + 1, i) = -1.0;
    Y(3 * i + 1, cm) = e[km];
    Y(3 * i + 1, cp) = e[kp];
    Y(3 * i + 2, cm) = -b[km];
    Y(3 * i + 2, cp) = -b[kp];
  }
  return r;
}

// Allman: six-node (u, v) field -> corner (u, v, theta_z). LST node order: corners 0, 1, 2,
// then mid-sides of (1,2), (2,0), (0,1) (Batoz's numbering, so `quadratic` serves both).
Eigen::Matrix<double, 12, 9> allman_transform(const std::array<Eigen::Vector2d, 3>& p) {
  Eigen::Matrix<double, 12, 9> ta = Eigen::Matrix<double, 12, 9>::Zero();
  for (int i = 0; i < 3; ++i) {
    ta(2 * i, 3 * i) = 1;
    ta(2 * i + 1, 3 * i + 1) = 1;
  }
  const int mi[3] = {1, 2, 0}, mj[3] = {2, 0, 1};
  for (int k = 0; k < 3; ++k) {
    const int a = mi[k], b = mj[k];
    // L n_out for the counter-clockwise side a -> b.
    const double lnx = p[static_cast<std::size_t>(b)].y() - p[static_cast<std::size_t>(a)].y();
    const double lny = -(p[static_cast<std::size_t>(b)].x() - p[static_cast<std::size_t>(a)].x());
    const int r = 2 * (3 + k);
    ta(r, 3 * a) = ta(r, 3 * b) = 0.5;
    ta(r + 1, 3 * a + 1) = ta(r + 1, 3 * b + 1) = 0.5;
    ta(r, 3 * b + 2) = lnx / 8;
    ta(r, 3 * a + 2) = -lnx / 8;
    ta(r + 1, 3 * b + 2) = lny / 8;
    ta(r + 1, 3 * a + 2) = -lny / 8;
  }
  return ta;
}

// Global nodal DOFs -> local DOFs: the element rotation on each translation and rotation triple.
Matrix18 rotation_transform(const TriFrame& f) {
  Matrix18 t = Matrix18::Zero();
  for (int b = 0; b < 6; ++b) t.block<3, 3>(3 * b, 3 * b) = f.rotation;
  return t;
}

}  // namespace

TriFrame tri_frame(const std::array<Vector3, 3>& x) {
  TriFrame f;
  const Vector3 a = x[1] - x[0], b = x[2] - x[0];
  Vector3 n = a.cross(b);
  const double nn = n.norm();
  const double size2 = std::max({a.squaredNorm(), b.squaredNorm(), (x[2] - x[1]).squaredNorm()});
  if (!(nn > 1e-10 * size2)) throw InputError("triangular shell element: degenerate triangle (zero area or collinear nodes)");
  n /= nn;
  const Vector3 e1 = a.normalized();
  const Vector3 e2 = n.cross(e1);
  f.rotation.row(0) = e1.transpose();
  f.rotation.row(1) = e2.transpose();
  f.rotation.row(2) = n.transpose();
  f.centroid = (x[0] + x[1] + x[2]) / 3.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vector3 d = x[i] - f.centroid;
    f.local[i] = Eigen::Vector2d(d.dot(e1), d.dot(e2));
  }
  f.area = 0.5 * nn;
  return f;
}

Matrix18 tri_shell_stiffness(const std::array<Vector3, 3>& x, double h, const Material& m) {
  const TriFrame f = tri_frame(x);
  const auto& p = f.local;
  const double e = m.youngs_modulus, nu = m.poisson_ratio, g = m.shear_modulus();
  Eigen::Matrix3d dm;
  dm << 1, nu, 0, nu, 1, 0, 0, 0, 0.5 * (1 - nu);
  const Eigen::Matrix3d d_membrane = dm * (e * h / (1 - nu * nu));
  const Eigen::Matrix3d d_bending = dm * (e * h * h * h / (12 * (1 - nu * nu)));
  const double d_drill = kAllmanDrillPenalty * g * h;
  const double w = f.area / 3.0;

  // Natural -> Cartesian derivatives: [d/dx; d/dy] = J^-1 [d/dxi; d/deta], J = [[x21, y21], [x31, y31]].
  Eigen::Matrix2d j;
  j << p[1].x() - p[0].x(), p[1].y() - p[0].y(), p[2].x() - p[0].x(), p[2].y() - p[0].y();
  const Eigen::Matrix2d jinv = j.inverse();

  const Eigen::Matrix<double, 12, 9> ta = allman_transform(p);

  const DktCoefficients dkt = dkt_coefficients(p);
  const int bend[9] = {dof(0, 2), dof(0, 3), dof(0, 4), dof(1, 2), dof(1, 3), dof(1, 4), dof(2, 2), dof(2, 3), dof(2, 4)};
  const int memb[9] = {dof(0, 0), dof(0, 1), dof(0, 5), dof(1, 0), dof(1, 1), dof(1, 5), dof(2, 0), dof(2, 1), dof(2, 5)};

  Eigen::Matrix<double, 9, 9> kb = Eigen::Matrix<double, 9, 9>::Zero(), km = kb;
  for (const auto& pt : kPoints) {
    const Quadratic q = quadratic(pt[0], pt[1]);
    const Row6 nx = jinv(0, 0) * q.dxi + jinv(0, 1) * q.deta;
    const Row6 ny = jinv(1, 0) * q.dxi + jinv(1, 1) * q.deta;
    // Bending.
    Eigen::Matrix<double, 3, 9> bb;
    // (Coefficient-wise products throughout: small fixed sizes.)
    bb.row(0) = nx.lazyProduct(dkt.cx.transpose());
    bb.row(1) = ny.lazyProduct(dkt.cy.transpose());
    bb.row(2) = ny.lazyProduct(dkt.cx.transpose()) + nx.lazyProduct(dkt.cy.transpose());
    kb.noalias() += w * bb.transpose() * d_bending * bb;
    // Membrane (quadratic field) and drilling penalty.
    Eigen::Matrix<double, 3, 12> bl = Eigen::Matrix<double, 3, 12>::Zero();
    Eigen::Matrix<double, 1, 12> omega = Eigen::Matrix<double, 1, 12>::Zero();
    for (int a = 0; a < 6; ++a) {
      bl(0, 2 * a) = nx[a];
      bl(1, 2 * a + 1) = ny[a];
      bl(2, 2 * a) = ny[a];
      bl(2, 2 * a + 1) = nx[a];
      omega(2 * a + 1) = 0.5 * nx[a];
      omega(2 * a) = -0.5 * ny[a];
    }
    const Eigen::Matrix<double, 3, 9> bmem = bl.lazyProduct(ta);
    Eigen::Matrix<double, 1, 9> bd = -omega.lazyProduct(ta);
    const double lin[3] = {1 - pt[0] - pt[1], pt[0], pt[1]};
    for (int i = 0; i < 3; ++i) bd(3 * i + 2) += lin[i];
    km.noalias() += w * (bmem.transpose() * d_membrane * bmem + d_drill * bd.transpose() * bd);
  }
  Matrix18 k = Matrix18::Zero();
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 9; ++c) {
      k(bend[r], bend[c]) += kb(r, c);
      k(memb[r], memb[c]) += km(r, c);
    }
  const Matrix18 t = rotation_transform(f);
  Matrix18 kg = t.transpose() * k * t;
  return 0.5 * (kg + kg.transpose());
}

Matrix18 tri_shell_consistent_mass(const std::array<Vector3, 3>& x, double h, const Material& m) {
  const TriFrame f = tri_frame(x);
  const double rho = m.density;
  // Bending part: linear shape functions, int N_i N_j dA = A (1 + delta_ij) / 12.
  const double factors[3] = {rho * h, rho * h * h * h / 12, rho * h * h * h / 12};  // w, theta_x, theta_y
  Matrix18 ml = Matrix18::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double nn = f.area * (i == j ? 2.0 : 1.0) / 12.0;
      for (int c = 0; c < 3; ++c) ml(dof(i, 2 + c), dof(j, 2 + c)) = factors[c] * nn;
      ml(dof(i, 5), dof(j, 5)) = kAllmanDrillInertia * rho * h * h * h / 12 * nn;
    }
  // Membrane part: the Allman field, rho h T_a^T M_LST T_a, with the six-node mass in closed form
  // (A / 180: corner-corner 6 / -1, corner-opposite mid-side -4, adjacent 0, mid-mid 32 / 16).
  Eigen::Matrix<double, 6, 6> lst;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      const bool ca = a < 3, cb = b < 3;
      double v = 0;
      if (ca && cb) v = a == b ? 6 : -1;
      else if (!ca && !cb) v = a == b ? 32 : 16;
      else v = (ca ? a : b) == (ca ? b : a) - 3 ? -4 : 0;  // corner i is opposite mid-side 3 + i
      lst(a, b) = v * f.area / 180.0;
    }
  Eigen::Matrix<double, 12, 12> m12 = Eigen::Matrix<double, 12, 12>::Zero();
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 2; ++c) m12(2 * a + c, 2 * b + c) = rho * h * lst(a, b);
  const Eigen::Matrix<double, 12, 9> ta = allman_transform(f.local);
  const Eigen::Matrix<double, 9, 9> mm = ta.transpose().lazyProduct(m12.lazyProduct(ta));
  const int memb[9] = {dof(0, 0), dof(0, 1), dof(0, 5), dof(1, 0), dof(1, 1), dof(1, 5), dof(2, 0), dof(2, 1), dof(2, 5)};
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 9; ++c) ml(memb[r], memb[c]) += mm(r, c);
  const Matrix18 t = rotation_transform(f);
  Matrix18 mg = t.transpose() * ml * t;
  return 0.5 * (mg + mg.transpose());
}

}  // namespace pdamp::fem
