// The API the coupling uses: locating points, point masses, modal rows of nodes and regions,
// participation factors and effective masses.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include <algorithm>
#include <cmath>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/attachments.hpp"
#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/locate.hpp"
#include "pdamp/fem/modal_solver.hpp"
#include "pdamp/io/mode_files.hpp"

namespace {

using namespace pdamp::fem;

PlateSpec small_plate() {
  PlateSpec s;
  s.length = 0.2;
  s.width = 0.06;
  s.thickness = 0.003;
  s.elements_x = 10;
  s.elements_y = 3;
  s.clamped = {PlateEdge::XMin};
  return s;
}

TEST(FemLocate, PointsOnAndOffThePlate) {
  const Model m = build_rectangular_plate(small_plate());
  // A point inside element (i = 3, j = 1): weights are bilinear shape functions, summing to one.
  const Location in = locate(m, Vector3(0.065, 0.025, 0.001));
  EXPECT_EQ(in.kind, Location::Kind::Shell);
  EXPECT_EQ(in.element, 1 * 10 + 3);
  EXPECT_NEAR(in.distance, 0.001, 1e-12);
  EXPECT_TRUE(in.inside());  // 1 mm above the mid-surface of a 3 mm plate
  double sum = 0;
  Vector3 x = Vector3::Zero();
  for (std::size_t i = 0; i < in.nodes.size(); ++i) {
    sum += in.weights[i];
    x += in.weights[i] * m.nodes[static_cast<std::size_t>(in.nodes[i])];
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
  EXPECT_NEAR((x - Vector3(0.065, 0.025, 0)).norm(), 0.0, 1e-12);  // the foot point
  // Beyond the free edge by 5 mm: outside, distance measured to the edge.
  const Location out = locate(m, Vector3(0.205, 0.03, 0.0));
  EXPECT_NEAR(out.distance, 0.005, 1e-12);
  EXPECT_FALSE(out.inside());
  const NearestNode nn = nearest_node(m, Vector3(0.199, 0.041, 0.0));
  EXPECT_EQ(nn.node, 2 * 11 + 10);
  EXPECT_NEAR(nn.distance, std::hypot(0.001, 0.001), 1e-12);
  // Node spacing 20 mm: only (0.10, 0.02) and (0.10, 0.04) are within 21 mm of (0.10, 0.03).
  EXPECT_EQ(nodes_within(m, Vector3(0.1, 0.03, 0), 0.021).size(), 2u);
}

TEST(FemPointMass, TotalMassAndRigidOffsetInertia) {
  // Both attachments add exactly m to the translational mass. The rigid link at offset d adds the
  // parallel-axis term m |d|^2 to the rotary inertia about the node (about x: m (dy^2 + dz^2)).
  const Model bare = build_rectangular_plate(small_plate());
  const double m0 = total_mass(bare);
  for (auto how : {MassAttachment::NearestNode, MassAttachment::Distributed}) {
    Model m = bare;
    const AttachmentReport r = add_point_mass(m, Vector3(0.117, 0.033, 0.0), 0.25, Vector3::Zero(), how);
    EXPECT_NEAR(total_mass(m) - m0, 0.25, 1e-12);
    EXPECT_EQ(r.nodes.size(), how == MassAttachment::NearestNode ? 1u : 4u);
  }
  Model m = bare;
  const Vector3 p(0.2, 0.06, 0.01);  // 10 mm above the corner node
  const AttachmentReport r = add_point_mass(m, p, 2.0, Vector3(1e-4, 0, 0), MassAttachment::NearestNode, 0.02);
  EXPECT_NEAR(r.distance, 0.01, 1e-15);
  const SparseMatrix mm = assemble_full_mass(m, MassKind::Consistent) - assemble_full_mass(bare, MassKind::Consistent);
  const int rx = 6 * r.nodes.front() + 3;
  EXPECT_NEAR(mm.coeff(rx, rx), 1e-4 + 2.0 * 0.01 * 0.01, 1e-15);
  // The point's u_y = u_y,node + (r x d)_y = u_y,node - d_z r_x: coupling term -m d_z.
  EXPECT_NEAR(mm.coeff(6 * r.nodes.front() + 1, rx), -2.0 * 0.01, 1e-15);
  EXPECT_THROW(add_point_mass(m, p, 2.0, Vector3::Zero(), MassAttachment::NearestNode), pdamp::InputError);
}

TEST(FemModalModel, RowsParticipationAndEffectiveMass) {
  // Dense path with all modes: the modes are complete, so the effective masses of each rigid-body
  // direction sum to the rigid-body mass of the free DOFs, and Phi^T M Phi = I.
  PlateSpec s = small_plate();
  s.elements_x = 4;
  s.elements_y = 2;
  const Model model = build_rectangular_plate(s);
  const AssembledSystem sys = assemble(model, MassKind::Consistent);
  ModalOptions o;
  o.count = sys.dofs.num_free();
  const ModalModel m = solve_modes(model, sys, o);
  const Eigen::MatrixXd eff = m.effective_mass();
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(eff.row(j).sum() / m.rigid_mass[j], 1.0, 1e-9) << j;
  Eigen::MatrixXd phi(sys.dofs.num_free(), m.num_modes());
  for (int k = 0; k < m.num_modes(); ++k) phi.col(k) = sys.dofs.restrict(m.shapes.col(k));
  EXPECT_NEAR((phi.transpose() * sys.mass * phi - Eigen::MatrixXd::Identity(m.num_modes(), m.num_modes())).cwiseAbs().maxCoeff(), 0, 1e-9);
  // phi_k^T K phi_k = omega_k^2; the highest (drilling) modes of the dense solve carry relative
  // round-off ~1e-9 (cond(M) ~ 1e7 from the small drilling inertia), hence 1e-7.
  EXPECT_NEAR((phi.transpose() * sys.stiffness * phi).diagonal().cwiseSqrt().cwiseQuotient(m.omega).maxCoeff(), 1.0, 1e-7);
  // Node rows, region average and rigid offset rows.
  const int a = 14, b = 13;  // two nodes of the free edge
  const std::vector<int> region{a, b};
  EXPECT_NEAR((m.average_rows(region) - 0.5 * (m.node_rows(a) + m.node_rows(b))).norm(), 0, 1e-14);
  const Vector3 d(0, 0, 0.01);
  const ModalRows off = m.offset_rows(a, d);
  const ModalRows na = m.node_rows(a);
  // u_x at a point 10 mm above the node: u_x + r_y d_z. The same few operations in another
  // order (and fused or not): equal to a few ulps of the size of the terms.
  const double eps = std::numeric_limits<double>::epsilon();
  const double scale_x = na.row(0).norm() + 0.01 * na.row(4).norm(), scale_y = na.row(1).norm() + 0.01 * na.row(3).norm();
  EXPECT_NEAR((off.row(0) - (na.row(0) + 0.01 * na.row(4))).norm(), 0, 8.0 * eps * scale_x);
  EXPECT_NEAR((off.row(1) - (na.row(1) - 0.01 * na.row(3))).norm(), 0, 8.0 * eps * scale_y);
  const Location loc = locate(model, model.nodes[static_cast<std::size_t>(a)]);
  EXPECT_NEAR((m.location_rows(loc) - na).norm(), 0, 1e-12);
}

TEST(FemModeFiles, CsvAndVtuAreComplete) {
  const Model model = build_rectangular_plate(small_plate());
  ModalOptions o;
  o.count = 3;
  const ModalModel m = solve_modes(model, o);
  const std::vector<std::string> classes{"a", "b", "c"};
  const std::string csv = pdamp::io::modes_csv(m, classes);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_EQ(csv.rfind("mode,frequency_Hz,damping_ratio,class,", 0), 0u);
  const std::string vtu = pdamp::io::modes_vtu(model, m);
  EXPECT_NE(vtu.find("NumberOfPoints=\"44\" NumberOfCells=\"30\""), std::string::npos);
  EXPECT_NE(vtu.find("Name=\"mode_03\""), std::string::npos);
  const std::string pvd = pdamp::io::modes_pvd(m);
  EXPECT_NE(pvd.find("file=\"modes/mode_03.vtu\""), std::string::npos);
}

}  // namespace

#include "pdamp/fem/modal_point.hpp"

namespace {

TEST(FemModalPoint, RecoveryAndLoadProjection) {
  // u_p = Phi_p q and Q = Phi_p^T F are transposes of each other: the power F . u_p' equals
  // Q . q' (virtual work), checked with a random state.
  using namespace pdamp::fem;
  PlateSpec s = small_plate();
  const Model model = build_rectangular_plate(s);
  ModalOptions o;
  o.count = 5;
  const ModalModel m = solve_modes(model, o);
  const ModalPoint p{m.node_rows(43)};
  ModalIntegrator integ(m, 1e-6);
  integ.set_state(Eigen::VectorXd::Random(5), Eigen::VectorXd::Random(5));
  const Vector6 f = Vector6::Random();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  p.add_load(f, q);
  EXPECT_NEAR(f.dot(p.velocity(integ)), q.dot(integ.qdot()), 1e-12 * std::abs(q.dot(integ.qdot())) + 1e-15);
  EXPECT_NEAR((p.displacement(integ) - m.node_rows(43) * integ.q()).norm(), 0.0, 1e-15);
}

}  // namespace
