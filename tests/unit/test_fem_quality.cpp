// Element quality: the report's numbers for shapes whose values are known in closed form, the
// refusal of degenerate elements with the element named, and the MITC4 warping correction
// (rigid-body modes of a strongly warped quad).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/element_quality.hpp"
#include "pdamp/fem/shell_mitc4.hpp"

namespace {

using namespace pdamp::fem;

constexpr double kDeg = 180.0 / 3.14159265358979323846;

TEST(FemQuality, QuadMeasuresOfKnownShapes) {
  // Square: every measure at its ideal value.
  const ElementQuality sq = assess_quad({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(1, 1, 0), Vector3(0, 1, 0)});
  EXPECT_NEAR(sq.aspect_ratio, 1.0, 1e-12);
  EXPECT_NEAR(sq.warp_deg, 0.0, 1e-9);
  EXPECT_NEAR(sq.skew_deg, 0.0, 1e-9);
  EXPECT_NEAR(sq.scaled_jacobian, 1.0, 1e-12);
  // 2 x 1 rectangle: aspect 2, still no skew.
  const ElementQuality re = assess_quad({Vector3(0, 0, 0), Vector3(2, 0, 0), Vector3(2, 1, 0), Vector3(0, 1, 0)});
  EXPECT_NEAR(re.aspect_ratio, 2.0, 1e-12);
  EXPECT_NEAR(re.skew_deg, 0.0, 1e-9);
  // Unit rhombus with 60 degree corners: sides equal (aspect 1), scaled Jacobian sin 60, and
  // its mid-side lines (1, 0) and (1/2, sqrt(3)/2) meet at 60 degrees: skew 30.
  const double s3 = std::sqrt(3.0) / 2;
  const ElementQuality rh = assess_quad({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(1.5, s3, 0), Vector3(0.5, s3, 0)});
  EXPECT_NEAR(rh.aspect_ratio, 1.0, 1e-12);
  EXPECT_NEAR(rh.scaled_jacobian, s3, 1e-12);
  EXPECT_NEAR(rh.skew_deg, 30.0, 1e-9);
  // Unit square with node 2 lifted by z = 0.1: the normals of triangles (0,1,2) and (0,2,3) are
  // (0, -z, 1) and (-z, 0, 1), at acos(1 / (1 + z^2)) = 8.07 degrees; the other diagonal gives
  // acos(1 / sqrt(1 + 2 z^2)), slightly less.
  const ElementQuality wa = assess_quad({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(1, 1, 0.1), Vector3(0, 1, 0)});
  EXPECT_NEAR(wa.warp_deg, std::acos(1 / 1.01) * kDeg, 1e-9);
  EXPECT_FALSE(wa.degenerate);
}

TEST(FemQuality, TriangleMeasuresOfKnownShapes) {
  const double s3 = std::sqrt(3.0) / 2;
  const ElementQuality eq = assess_triangle({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0.5, s3, 0)});
  EXPECT_NEAR(eq.aspect_ratio, 1.0, 1e-12);
  EXPECT_NEAR(eq.min_angle_deg, 60.0, 1e-9);
  EXPECT_NEAR(eq.skew_deg, 0.0, 1e-9);
  // Right isosceles: aspect sqrt 2, minimum angle 45; at an acute vertex the median (-1, 1/2)
  // and the mid-line (0, 1) meet at atan(2) = 63.43 degrees: skew 26.57.
  const ElementQuality ri = assess_triangle({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)});
  EXPECT_NEAR(ri.aspect_ratio, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(ri.min_angle_deg, 45.0, 1e-9);
  EXPECT_NEAR(ri.skew_deg, 90.0 - std::atan(2.0) * kDeg, 1e-9);
}

Model small_model() {
  Model m;
  m.add_material({2.1e11, 0.3, 7850.0});
  m.shell_sections.push_back({0.01, 0});
  return m;
}

void expect_refused(const Model& m, const std::string& names) {
  try {
    m.validate();
    ADD_FAILURE() << "accepted: " << names;
  } catch (const pdamp::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(names), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

TEST(FemQuality, DegenerateElementsRefusedByName) {
  {
    Model m = small_model();  // triangle with collinear nodes
    for (double x : {0.0, 1.0, 2.0}) m.add_node(Vector3(x, 0, 0));
    m.triangles.push_back({{0, 1, 2}, 0});
    m.node_labels = {101, 102, 103};
    expect_refused(m, "triangular shell 0 (nodes 101, 102, 103) is degenerate: collinear");
  }
  {
    Model m = small_model();  // quad with a straight (180 degree) corner at node 1
    for (const Vector3& p : {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(2, 0, 0), Vector3(0, 1, 0)}) m.add_node(p);
    m.shells.push_back({{0, 1, 2, 3}, 0});
    expect_refused(m, "quadrilateral shell 0 (nodes 0, 1, 2, 3) is degenerate: non-positive Jacobian");
  }
  {
    Model m = small_model();  // quad numbered clockwise against its own normal: folded (bow tie)
    for (const Vector3& p : {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, 0)}) m.add_node(p);
    m.shells.push_back({{0, 1, 2, 3}, 0});
    expect_refused(m, "quadrilateral shell 0");
  }
  {
    Model m = small_model();  // zero-area quad (all nodes on a line)
    for (double x : {0.0, 1.0, 2.0, 3.0}) m.add_node(Vector3(x, 0, 0));
    m.shells.push_back({{0, 1, 2, 3}, 0});
    expect_refused(m, "zero area");
  }
  {
    Model m = small_model();  // zero-length beam between two coincident nodes
    m.beam_sections.push_back({1e-4, 1e-9, 1e-9, 2e-9});
    m.add_node(Vector3(0, 0, 0));
    m.add_node(Vector3(0, 0, 0));
    m.add_node(Vector3(1, 0, 0));
    m.beams.push_back({{1, 2}, 0});
    m.beams.push_back({{0, 1}, 0});
    expect_refused(m, "beam 1 (nodes 0, 1) is degenerate: zero length");
  }
  {
    // Control: a fine, slightly distorted mesh passes.
    Model m = small_model();
    for (const Vector3& p : {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(1.1, 0.9, 0.02), Vector3(0, 1, 0)}) m.add_node(p);
    m.shells.push_back({{0, 1, 2, 3}, 0});
    m.triangles.push_back({{0, 1, 3}, 0});
    EXPECT_NO_THROW(m.validate());
    const QualityReport r = assess_quality(m);
    EXPECT_EQ(r.quads, 1);
    EXPECT_EQ(r.triangles, 1);
    EXPECT_EQ(r.degenerate, 0);
    EXPECT_NEAR(r.worst_min_angle, 45.0, 1e-9);
    const std::string d = describe(m, r);
    EXPECT_NE(d.find("1 quadrilateral shells, 1 triangular shells, 0 beams"), std::string::npos) << d;
    EXPECT_NE(d.find("warp"), std::string::npos) << d;
  }
}

TEST(FemQuality, ReportCountsOverThresholds) {
  // Three quads of aspect 1, 4 and 8 in a row: one above the aspect threshold of 5.
  Model m = small_model();
  double x = 0;
  for (double w : {1.0, 4.0, 8.0}) {
    const int a = m.add_node(Vector3(x, 0, 0)), b = m.add_node(Vector3(x + w, 0, 0));
    const int c = m.add_node(Vector3(x + w, 1, 0)), d = m.add_node(Vector3(x, 1, 0));
    m.shells.push_back({{a, b, c, d}, 0});
    x += w;
  }
  const QualityReport r = assess_quality(m);
  EXPECT_EQ(r.over_aspect, 1);
  EXPECT_NEAR(r.worst_aspect, 8.0, 1e-12);
  EXPECT_EQ(r.at_aspect, 2);
  EXPECT_EQ(r.over_skew, 0);
}

TEST(FemQuality, WarpedQuadKeepsSixRigidBodyModes) {
  // Strong warp (node heights +-0.05 on a unit quad, ~11 degrees): the flat element on the mean
  // plane joined by rigid offsets (the warping correction) keeps rigid motions of the real nodes
  // strain-free. Without the offsets a rigid rotation about an in-plane axis would move the
  // projected nodes non-rigidly (by z_i theta), and the element would show fewer than six zero
  // eigenvalues. Same thresholds as the flat-element test: rigid modes at round-off (~1e-15 of
  // the largest), the smallest elastic one (bending) ~1e-3 of it.
  const std::array<Vector3, 4> x = {Vector3(0, 0, 0.05), Vector3(1, 0, -0.05), Vector3(1.1, 1, 0.05), Vector3(0, 0.9, -0.05)};
  EXPECT_GT(assess_quad(x).warp_deg, 5.0);
  const Matrix24 k = shell_stiffness(x, 0.1, {2.1e11, 0.3, 7850.0});
  Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Matrix24>(k).eigenvalues().cwiseAbs();
  std::sort(ev.data(), ev.data() + ev.size());
  for (int i = 0; i < 6; ++i) EXPECT_LT(ev[i], 1e-10 * ev[23]) << i;
  EXPECT_GT(ev[6], 1e-7 * ev[23]);
}

}  // namespace
