// Multipoint constraints (rigid links = RBE2, interpolation links = RBE3) and scalar DOF
// springs (CELAS) through assembly: rigid motion of an RBE2-stiffened edge, the RBE3 reference
// as the weighted average, two-mass frequencies, total mass, and the refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/attachments.hpp"
#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/modal_solver.hpp"
#include "pdamp/fem/newmark.hpp"

namespace {

using namespace pdamp::fem;

Model strip(bool triangles = false) {
  PlateSpec s;
  s.length = 0.2;
  s.width = 0.06;
  s.thickness = 0.003;
  s.elements_x = 10;
  s.elements_y = 4;
  s.material = {2.1e11, 0.3, 7850.0};
  s.clamped = {PlateEdge::XMin};
  s.triangles = triangles;
  return build_rectangular_plate(s);
}

TEST(FemLinks, RigidLinkEdgeMovesRigidly) {
  // The free edge x = 0.2 tied by an RBE2 to its middle node; a tip force and a twisting moment
  // on the independent node. Every edge node must follow u_i + r_i x d, r_d = r_i to round-off
  // (the constraint is eliminated exactly, 1e-12 of the motion), and the edge must not bend
  // (without the link the same load warps it by several per cent of the tip deflection).
  for (bool tri : {false, true}) {
    Model m = strip(tri);
    const auto edge = m.node_sets.at("x_max");
    const int mid = edge[edge.size() / 2];
    RigidLink link;
    link.independent = mid;
    for (int n : edge)
      if (n != mid) link.dependent.push_back(n);
    m.rigid_links.push_back(link);
    const AssembledSystem sys = assemble(m, MassKind::Consistent);
    Vector6 load = Vector6::Zero();
    load[2] = 50.0;
    load[3] = 2.0;  // moment about x: twists the edge
    const Eigen::VectorXd u = sys.dofs.expand(solve_static(sys, nodal_load(sys.dofs, mid, load)));
    const Vector3 ui = u.segment<3>(6 * mid), ri = u.segment<3>(6 * mid + 3);
    double worst = 0;
    for (int n : edge) {
      const Vector3 d = m.nodes[static_cast<std::size_t>(n)] - m.nodes[static_cast<std::size_t>(mid)];
      worst = std::max(worst, (u.segment<3>(6 * n) - (ui + ri.cross(d))).norm());
      worst = std::max(worst, (u.segment<3>(6 * n + 3) - ri).norm() * 0.03);
    }
    EXPECT_LT(worst, 1e-12 * ui.norm()) << (tri ? "triangles" : "quads");
    EXPECT_GT(ri.x(), 0.0);

    // Control: the same load on the unlinked strip, at the same node: the edge deforms.
    const Model free_edge = strip(tri);
    const AssembledSystem s2 = assemble(free_edge, MassKind::Consistent);
    const Eigen::VectorXd u2 = s2.dofs.expand(solve_static(s2, nodal_load(s2.dofs, mid, load)));
    double dev = 0;
    const Vector3 u2i = u2.segment<3>(6 * mid), r2i = u2.segment<3>(6 * mid + 3);
    for (int n : edge) {
      const Vector3 d = m.nodes[static_cast<std::size_t>(n)] - m.nodes[static_cast<std::size_t>(mid)];
      dev = std::max(dev, (u2.segment<3>(6 * n) - (u2i + r2i.cross(d))).norm());
    }
    EXPECT_GT(dev, 1e-2 * u2i.norm());
  }
}

TEST(FemLinks, InterpolationReferenceIsWeightedAverage) {
  // An RBE3 reference node at the weighted centroid of four plate nodes (translations 123 as
  // independent components, weights 1, 2, 3, 4). For a reference at the weighted centroid the
  // rigid least-squares fit decouples: its translation is exactly the weighted average of the
  // independent translations, whatever the plate does. A separate free node carries the
  // reference (no element), so the RBE3 must add no stiffness: the first modes are those of the
  // plate alone to round-off (1e-9).
  Model m = strip();
  const std::vector<int> ind = {15, 16, 26, 27};
  const std::vector<double> w = {1, 2, 3, 4};
  Vector3 c = Vector3::Zero();
  for (std::size_t k = 0; k < 4; ++k) c += w[k] * m.nodes[static_cast<std::size_t>(ind[k])] / 10.0;
  const Model plain = m;
  const int ref = m.add_node(c + Vector3(0, 0, 0.01));  // off the plate plane
  InterpolationLink link;
  link.reference = ref;
  link.reference_components = kAllComponents;
  link.nodes = ind;
  link.weights = w;
  link.node_components.assign(4, 0x7u);
  m.interpolation_links.push_back(link);
  ModalOptions o;
  o.count = 4;
  const ModalModel linked = solve_modes(m, o), alone = solve_modes(plain, o);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(linked.omega[k] / alone.omega[k], 1.0, 1e-9) << k;
  // Mode shapes: the reference translation vs the weighted average (the offset 0.01 along z
  // adds r x (0, 0, 0.01) from the fitted rotation, taken out here with the fit's rotation).
  for (int k = 0; k < 4; ++k) {
    Vector3 avg = Vector3::Zero();
    for (std::size_t j = 0; j < 4; ++j) avg += w[j] * linked.shapes.block<3, 1>(6 * ind[j], k) / 10.0;
    const Vector3 r = linked.shapes.block<3, 1>(6 * ref + 3, k);
    const Vector3 at_centroid = linked.shapes.block<3, 1>(6 * ref, k) - r.cross(Vector3(0, 0, 0.01));
    EXPECT_LT((at_centroid - avg).norm(), 1e-10 * avg.norm() + 1e-14) << k;
  }
  // A force on the reference is shared as F w_k / sum w (no moment at the weighted centroid):
  // the static answer equals that of the distributed load.
  Model flat = m;
  flat.nodes[static_cast<std::size_t>(ref)] = c;
  const AssembledSystem sys = assemble(flat, MassKind::Consistent);
  Vector6 f = Vector6::Zero();
  f[2] = 10.0;
  const Eigen::VectorXd u1 = sys.dofs.expand(solve_static(sys, nodal_load(sys.dofs, ref, f)));
  const AssembledSystem s0 = assemble(plain, MassKind::Consistent);
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(s0.dofs.num_free());
  for (std::size_t k = 0; k < 4; ++k) f0 += nodal_load(s0.dofs, ind[k], f * w[k] / 10.0);
  const Eigen::VectorXd u0 = s0.dofs.expand(solve_static(s0, f0));
  EXPECT_LT((u1.head(u0.size()) - u0).cwiseAbs().maxCoeff(), 1e-10 * u0.cwiseAbs().maxCoeff());
}

TEST(FemLinks, ScalarSpringTwoMassFrequencies) {
  // Two SDOF-like nodes on z: ground spring k1 (CELAS to ground) under m1, spring k2 between
  // m1 and m2. omega^2 are the eigenvalues of M^-1 K, K = [[k1 + k2, -k2], [-k2, k2]]:
  //   omega^2 = (a +- sqrt(a^2 - 4 k1 k2 / (m1 m2))) / 2,  a = (k1 + k2)/m1 + k2/m2.
  // A dense 2 x 2 problem: agreement to 1e-10.
  const double m1 = 2.0, m2 = 0.5, k1 = 3e4, k2 = 1e4;
  Model m;
  m.add_node(Vector3(0, 0, 0));
  m.add_node(Vector3(0, 0, 0.1));
  m.dof_mass = {{2, m1}, {8, m2}};
  m.dof_springs.push_back({2, -1, k1});
  m.dof_springs.push_back({2, 8, k2});
  ModalOptions o;
  o.count = 2;
  const ModalModel modes = solve_modes(m, o);
  const double a = (k1 + k2) / m1 + k2 / m2, disc = std::sqrt(a * a - 4 * k1 * k2 / (m1 * m2));
  EXPECT_NEAR(modes.omega[0] / std::sqrt((a - disc) / 2), 1.0, 1e-10);
  EXPECT_NEAR(modes.omega[1] / std::sqrt((a + disc) / 2), 1.0, 1e-10);
  EXPECT_EQ(modes.free_dofs, 2);  // every untouched DOF fixed automatically
}

TEST(FemLinks, TotalMassWithTrianglesAndLinks) {
  // rho h L W of the plate in triangles plus a 0.1 kg point mass hung on an RBE2-dependent
  // node: total_mass (full matrix) and the reduced free-free system's rigid translation mass
  // (T^T M T through the links) both give it, to round-off.
  Model m = strip(true);
  m.fixed.assign(m.fixed.size(), false);  // free-free
  const int extra = m.add_node(Vector3(0.25, 0.03, 0.0));
  add_point_mass(m, m.nodes[static_cast<std::size_t>(extra)], 0.1, Vector3::Zero(), MassAttachment::NearestNode, 1.0);
  RigidLink link;
  link.independent = m.node_sets.at("x_max")[2];
  link.dependent = {extra};
  m.rigid_links.push_back(link);
  const double expected = 7850.0 * 0.003 * 0.2 * 0.06 + 0.1;
  EXPECT_NEAR(total_mass(m) / expected, 1.0, 1e-12);
  EXPECT_NEAR(total_mass(m, MassKind::Lumped) / expected, 1.0, 1e-12);
  ModalOptions o;
  o.count = 8;
  const ModalModel modes = solve_modes(m, o);
  EXPECT_EQ(modes.rigid_modes, 6);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(modes.rigid_mass[j] / expected, 1.0, 1e-12) << j;
}

TEST(FemLinks, ChainedLinksResolve) {
  // RBE2 a -> b and b -> c: c follows a rigidly through b.
  Model m;
  m.add_node(Vector3(0, 0, 0));
  m.add_node(Vector3(1, 0, 0));
  m.add_node(Vector3(1, 1, 0));
  m.dof_mass = {{12, 1.0}, {13, 1.0}, {14, 1.0}};
  for (int c = 0; c < 6; ++c) m.dof_springs.push_back({c, -1, 1.0e3});
  m.rigid_links.push_back({0, {1}, kAllComponents});
  m.rigid_links.push_back({1, {2}, kAllComponents});
  const AssembledSystem sys = assemble(m, MassKind::Consistent);
  EXPECT_EQ(sys.dofs.num_free(), 6);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[5] = 1e-3;  // rotation about z of node 0
  const Eigen::VectorXd u = sys.dofs.expand(q);
  EXPECT_NEAR(u[12], -1e-3, 1e-15);  // r x (1, 1, 0) = (-1e-3, 1e-3, 0)
  EXPECT_NEAR(u[13], 1e-3, 1e-15);
  EXPECT_NEAR(u[17], 1e-3, 1e-15);
}

TEST(FemLinks, Refusals) {
  Model base = strip();
  {
    Model m = base;  // dependent DOF also clamped
    m.rigid_links.push_back({m.node_sets.at("x_max")[0], {m.node_sets.at("x_min")[0]}, kAllComponents});
    EXPECT_THROW(assemble(m, MassKind::Consistent), pdamp::InputError);
  }
  {
    Model m = base;  // cycle
    m.rigid_links.push_back({20, {21}, kAllComponents});
    m.rigid_links.push_back({21, {20}, 0x1u});
    EXPECT_THROW(assemble(m, MassKind::Consistent), pdamp::InputError);
  }
  {
    Model m = base;  // RBE3 on collinear nodes with translations only: rotation about the line free
    InterpolationLink l;
    l.reference = 30;
    l.nodes = {12, 13, 14};  // (1..3, 1) on the grid: one line along x
    l.weights = {1, 1, 1};
    l.node_components.assign(3, 0x7u);
    m.interpolation_links.push_back(l);
    try {
      assemble(m, MassKind::Consistent);
      ADD_FAILURE() << "collinear RBE3 accepted";
    } catch (const pdamp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("interpolation link 0"), std::string::npos) << e.what();
    }
  }
  {
    Model m = base;  // node labels in messages
    m.node_labels.resize(m.nodes.size());
    for (std::size_t i = 0; i < m.node_labels.size(); ++i) m.node_labels[i] = 1000 + static_cast<long long>(i);
    m.rigid_links.push_back({20, {21}, kAllComponents});
    m.rigid_links.push_back({22, {21}, kAllComponents});
    try {
      assemble(m, MassKind::Consistent);
      ADD_FAILURE() << "DOF dependent twice accepted";
    } catch (const pdamp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("node 1021"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
