// Three-node shells (DKT + Allman) against thin-plate and beam theory and against the MITC4
// plate on the same nodes: the cantilever square plate, the quickstart's 200 x 60 x 3 mm
// cantilever plate, a cantilever strip under a tip load, and a pre-twisted strip (warped quads)
// meshed both ways.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/classify.hpp"
#include "pdamp/fem/modal_solver.hpp"
#include "pdamp/fem/newmark.hpp"

namespace {

using namespace pdamp::fem;

// Converged Kirchhoff values of lambda = omega a^2 sqrt(rho h / D), cantilever square plate,
// nu = 0.3 (the reference of test_fem_plate.cpp).
constexpr double kLambda[5] = {3.4710, 8.5064, 21.284, 27.199, 30.955};

std::vector<double> square_lambdas(int n, bool triangles) {
  PlateSpec s;
  s.length = s.width = 1.0;
  s.thickness = 1e-3;
  s.elements_x = s.elements_y = n;
  s.material = {2.1e11, 0.3, 7850.0};
  s.clamped = {PlateEdge::XMin};
  s.triangles = triangles;
  ModalOptions o;
  o.count = 5;
  const ModalModel m = solve_modes(build_rectangular_plate(s), o);
  const double d = s.material.youngs_modulus * std::pow(s.thickness, 3) / (12 * (1 - 0.09));
  std::vector<double> out;
  for (int k = 0; k < 5; ++k) out.push_back(m.omega[k] * std::sqrt(s.material.density * s.thickness / d));
  return out;
}

TEST(FemPlateTriangles, CantileverSquarePlateConverges) {
  // Thin (a/h = 1000): DKT has no shear, so no locking. Within 0.5 % at 32 x 32 (two triangles
  // per cell), and errors above 0.05 % (five times the reference's own precision, ~0.01 %) must
  // fall by at least 2.5 from 16 to 32 cells per side (the h^2 rate gives 4).
  const auto l16 = square_lambdas(16, true), l32 = square_lambdas(32, true);
  for (int k = 0; k < 5; ++k) {
    const double e16 = l16[static_cast<std::size_t>(k)] / kLambda[k] - 1, e32 = l32[static_cast<std::size_t>(k)] / kLambda[k] - 1;
    std::printf("square plate, triangles, mode %d: error %+.3f %% (16 x 16), %+.3f %% (32 x 32)\n", k + 1, 100 * e16, 100 * e32);
    EXPECT_LT(std::abs(e32), 0.005) << "mode " << k + 1;
    if (std::abs(e16) > 5e-4) EXPECT_GT(std::abs(e16) / std::abs(e32), 2.5) << "mode " << k + 1;
  }
}

PlateSpec quickstart_plate(int nx, int ny, bool triangles) {
  PlateSpec s;  // examples/quickstart.toml: 200 x 60 x 3 mm steel, clamped at x = 0
  s.length = 0.2;
  s.width = 0.06;
  s.thickness = 0.003;
  s.elements_x = nx;
  s.elements_y = ny;
  s.material = {2.1e11, 0.3, 7850.0};
  s.clamped = {PlateEdge::XMin};
  s.triangles = triangles;
  return s;
}

TEST(FemPlateTriangles, QuickstartPlateMatchesQuadsOnTheSameNodes) {
  // The quickstart plate (20 x 6 cells) in triangles and in quads, same 147 nodes, and both
  // against a converged reference (quads at 80 x 24, whose first modes are within ~0.05 % of
  // the limit by the h^2 rate measured in test_fem_plate.cpp). Bending and torsion modes of the
  // two meshes agree within 1 % of each other (the acceptance figure for triangles on the same
  // nodes), and each is within 2 % of the reference: the 20 x 6 mesh's own discretisation error,
  // which grows as the square of the mode's wavenumber (quads: +0.1 % for bending 1 to +1.8 % for
  // bending 3).
  ModalOptions o;
  o.count = 5;
  const Model quads = build_rectangular_plate(quickstart_plate(20, 6, false));
  const Model tris = build_rectangular_plate(quickstart_plate(20, 6, true));
  ASSERT_EQ(quads.num_nodes(), tris.num_nodes());
  const ModalModel mq = solve_modes(quads, o), mt = solve_modes(tris, o);
  const ModalModel mr = solve_modes(build_rectangular_plate(quickstart_plate(80, 24, false)), o);
  const auto cq = classify_modes(quads, mq), ct = classify_modes(tris, mt), cr = classify_modes(build_rectangular_plate(quickstart_plate(80, 24, false)), mr);
  int checked = 0;
  for (int k = 0; k < 5; ++k) {
    const auto kq = static_cast<std::size_t>(k);
    std::printf("quickstart plate mode %d (%s / %s / %s): quads %.3f Hz, triangles %.3f Hz, reference %.3f Hz: "
                "tri/quad %+.3f %%, quad %+.3f %%, tri %+.3f %%\n",
                k + 1, cq[kq].c_str(), ct[kq].c_str(), cr[kq].c_str(), mq.omega[k] / (2 * M_PI), mt.omega[k] / (2 * M_PI),
                mr.omega[k] / (2 * M_PI), 100 * (mt.omega[k] / mq.omega[k] - 1), 100 * (mq.omega[k] / mr.omega[k] - 1),
                100 * (mt.omega[k] / mr.omega[k] - 1));
    EXPECT_EQ(cq[kq], ct[kq]) << "mode " << k + 1;
    EXPECT_EQ(cq[kq], cr[kq]) << "mode " << k + 1;
    if (cq[kq].rfind("bending", 0) != 0 && cq[kq].rfind("torsion", 0) != 0) continue;
    ++checked;
    EXPECT_LT(std::abs(mt.omega[k] / mq.omega[k] - 1), 0.01) << "mode " << k + 1;
    EXPECT_LT(std::abs(mq.omega[k] / mr.omega[k] - 1), 0.02) << "mode " << k + 1;
    EXPECT_LT(std::abs(mt.omega[k] / mr.omega[k] - 1), 0.02) << "mode " << k + 1;
  }
  EXPECT_GE(checked, 3);  // at least bending 1, 2 and torsion 1 among the first five
}

TEST(FemPlateTriangles, CantileverStripTipLoadMatchesBeamTheory) {
  // Strip 1 m x 0.05 m x 10 mm, nu = 0, clamped at x = 0, tip shear P: Euler-Bernoulli
  // delta = P L^3 / (3 E I) (DKT is a Kirchhoff element; the shear term P L / (k G A) is 6e-5 of
  // it here). With 40 cells along the span the discretisation error of the linear moment is
  // ~1e-4 of the deflection; the check is 0.3 %.
  PlateSpec s;
  s.length = 1.0;
  s.width = 0.05;
  s.thickness = 0.01;
  s.elements_x = 40;
  s.elements_y = 2;
  s.material = {2.1e11, 0.0, 7850.0};
  s.clamped = {PlateEdge::XMin};
  s.triangles = true;
  const Model m = build_rectangular_plate(s);
  const AssembledSystem sys = assemble(m, MassKind::Consistent);
  const double p = 10.0;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(sys.dofs.num_free());
  const auto& tip = m.node_sets.at("x_max");
  for (std::size_t i = 0; i < tip.size(); ++i) {
    Vector6 load = Vector6::Zero();
    load[2] = p * ((i == 0 || i + 1 == tip.size()) ? 0.25 : 0.5);
    f += nodal_load(sys.dofs, tip[i], load);
  }
  const Eigen::VectorXd u = sys.dofs.expand(solve_static(sys, f));
  double w = 0;
  for (int n : tip) w += u[6 * n + 2] / static_cast<double>(tip.size());
  const double beam = p / (3 * s.material.youngs_modulus * s.width * std::pow(s.thickness, 3) / 12);
  std::printf("triangle strip tip deflection %.6e m, beam theory %.6e m, error %+.3e\n", w, beam, w / beam - 1);
  EXPECT_NEAR(w / beam, 1.0, 3e-3);

}

TEST(FemPlateTriangles, InPlaneBendingConverges) {
  // The strip of the test above loaded along y at the tip bends in its plane (Allman membrane).
  // Beam theory with the width as depth: delta = P L^3 / (3 E I_z) + P L / (k G A), I_z = h b^3 / 12,
  // k = 5/6 (L / b = 20: shear adds 0.3 %, and the clamp's local effects are of the same order).
  // Allman's field is not exact in linearly varying bending (the tangential displacement along
  // the diagonals stays linear), so it converges from the stiff side: the error must fall by at
  // least 2.5 per halving of the cells (4 for an O(h^2) field) and be under 2 % with 8 cells across.
  const auto tip = [](int ny) {
    PlateSpec s;
    s.length = 1.0;
    s.width = 0.05;
    s.thickness = 0.01;
    s.elements_x = 20 * ny;
    s.elements_y = ny;
    s.material = {2.1e11, 0.0, 7850.0};
    s.clamped = {PlateEdge::XMin};
    s.triangles = true;
    const Model m = build_rectangular_plate(s);
    const AssembledSystem sys = assemble(m, MassKind::Consistent);
    const auto& edge = m.node_sets.at("x_max");
    Eigen::VectorXd f = Eigen::VectorXd::Zero(sys.dofs.num_free());
    for (std::size_t i = 0; i < edge.size(); ++i) {
      Vector6 load = Vector6::Zero();
      load[1] = 10.0 * ((i == 0 || i + 1 == edge.size()) ? 0.5 : 1.0) / static_cast<double>(ny);
      f += nodal_load(sys.dofs, edge[i], load);
    }
    const Eigen::VectorXd u = sys.dofs.expand(solve_static(sys, f));
    double v = 0;
    for (int n : edge) v += u[6 * n + 1] / static_cast<double>(edge.size());
    const double e = s.material.youngs_modulus, g = s.material.shear_modulus();
    const double beam = 10.0 / (3 * e * s.thickness * std::pow(s.width, 3) / 12) + 10.0 / (5.0 / 6.0 * g * s.width * s.thickness);
    return v / beam - 1;
  };
  const double e2 = tip(2), e4 = tip(4), e8 = tip(8);
  std::printf("in-plane tip deflection error, 2 / 4 / 8 cells across: %+.3f / %+.3f / %+.3f %%\n", 100 * e2, 100 * e4, 100 * e8);
  EXPECT_LT(e2, 0.0);  // stiff side
  EXPECT_GT(std::abs(e2) / std::abs(e4), 2.5);
  EXPECT_GT(std::abs(e4) / std::abs(e8), 2.5);
  EXPECT_LT(std::abs(e8), 0.02);
}

// The quickstart plate twisted about its axis by `twist` (rad) over its length: node (x, y, 0)
// goes to (x, c + (y - c) cos t, (y - c) sin t), t = twist x / L, c the mid-width. Quads become
// warped (each by ~ twist / elements_x), triangles stay flat facets.
Model twisted(int nx, int ny, bool triangles, double twist) {
  Model m = build_rectangular_plate(quickstart_plate(nx, ny, triangles));
  for (Vector3& p : m.nodes) {
    const double t = twist * p.x() / 0.2, y = p.y() - 0.03;
    p = Vector3(p.x(), 0.03 + y * std::cos(t), y * std::sin(t));
  }
  return m;
}

TEST(FemPlateTriangles, TwistedStripWarpedQuadsConverge) {
  // 60 degrees of pre-twist over 200 mm: the quads are warped (up to ~3 degrees each at 20 x 6),
  // the triangles are flat facets of the same nodes. Reference: CalculiX 2.20, S8R elements on
  // an 80 x 24 mesh of the same twisted surface (the deck generated from the same mapping,
  // *FREQUENCY); its 40 x 12 mesh gives 64.168, 282.418, 669.274, 952.653 Hz, within 0.15 %, and
  // its flat 40 x 12 plate agrees with our converged flat plate to 0.3 % (S8R's own
  // discretisation and shell-theory differences at this thickness). Checks: the quad frequencies converge under refinement
  // (successive changes shrink by at least 2; the h^2 rate gives 4), and at 80 x 24 quads and
  // triangles are within 1 % of CalculiX.
  constexpr double kCalculix[4] = {64.084, 281.964, 668.941, 951.331};
  ModalOptions o;
  o.count = 4;
  const double twist = M_PI / 3;
  const ModalModel q1 = solve_modes(twisted(20, 6, false, twist), o), q2 = solve_modes(twisted(40, 12, false, twist), o);
  const ModalModel q3 = solve_modes(twisted(80, 24, false, twist), o);
  const ModalModel t3 = solve_modes(twisted(80, 24, true, twist), o);
  for (int k = 0; k < 4; ++k) {
    const double d12 = std::abs(q1.omega[k] / q2.omega[k] - 1), d23 = std::abs(q2.omega[k] / q3.omega[k] - 1);
    const double fq = q3.omega[k] / (2 * M_PI), ft = t3.omega[k] / (2 * M_PI);
    std::printf("twisted strip mode %d: quads %.3f / %.3f / %.3f Hz, triangles %.3f Hz (80 x 24), CalculiX %.3f Hz: "
                "quads %+.3f %%, triangles %+.3f %%\n",
                k + 1, q1.omega[k] / (2 * M_PI), q2.omega[k] / (2 * M_PI), fq, ft, kCalculix[k], 100 * (fq / kCalculix[k] - 1),
                100 * (ft / kCalculix[k] - 1));
    EXPECT_LT(d23, 0.5 * d12) << "mode " << k + 1;
    EXPECT_LT(std::abs(fq / kCalculix[k] - 1), 0.01) << "mode " << k + 1;
    EXPECT_LT(std::abs(ft / kCalculix[k] - 1), 0.01) << "mode " << k + 1;
  }
}

}  // namespace
