// Placing a cavity on a finite-element structure (fem/placement.hpp): a box on a surface (its
// footprint over the structure, touching it without entering the material), a bore in the
// material (the wall it leaves), and the mass a bore takes out. Geometry on the built-in plate
// and beam, on a tilted beam and on a triangle mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/locate.hpp"
#include "pdamp/fem/placement.hpp"

namespace pdamp::fem {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The quickstart's plate: 200 x 60 x 3 mm, spanning x 0..0.2, y 0..0.06, mid-surface z = 0.
Model plate(double thickness = 0.003) {
  PlateSpec s;
  s.thickness = thickness;
  return build_rectangular_plate(s);
}

// A rectangular strip beam (width b along local y, height h along local z = `up`).
Model strip(double b, double h, const Vector3& direction = Vector3::UnitX(), const Vector3& up = Vector3::UnitZ()) {
  BeamSpec s;
  s.direction = direction;
  s.length = 0.3;
  s.elements = 12;
  s.section.area = b * h;
  s.section.iy = b * h * h * h / 12;
  s.section.iz = h * b * b * b / 12;
  s.section.torsion = 0.3 * b * h * h * h;  // any J > 0: geometry does not read it
  s.section.orientation = up;
  return build_straight_beam(s);
}

CavityBody box(const Vector3& centre, const Vector3& size, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  CavityBody b;
  b.center = centre;
  b.half = 0.5 * size;
  b.rotation = r;
  return b;
}

// A cylinder of diameter d and length l along the unit axis a (rolled arbitrarily: it is round).
CavityBody cylinder(const Vector3& centre, double d, double l, const Vector3& a) {
  CavityBody b;
  b.shape = CavityBody::Shape::Cylinder;
  b.center = centre;
  b.half = {0.5 * d, 0.5 * d, 0.5 * l};
  b.rotation = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), a.normalized()).toRotationMatrix();
  return b;
}

// Distances below are geometry (sums of half sizes, exact in the construction) computed in
// floating point: 1e-12 m is round-off. Areas come from the midpoint rule on a grid whose cells
// tile the footprint: exact for a box aligned with the grid up to round-off.
constexpr double kExact = 1e-12;

TEST(CavityPlacement, BoxSeatedOnThePlateIsOverTheStructureAndTouchesIt) {
  const Model m = plate();
  // 16 mm cube on the upper surface, centre 8 + 1.5 mm above the mid-surface, well inside.
  const SurfaceMount s = measure_surface_mount(m, box({0.19, 0.03, 0.0095}, {0.016, 0.016, 0.016}));
  EXPECT_NEAR(s.normal.z(), 1.0, kExact);
  EXPECT_NEAR(s.footprint_area, 0.016 * 0.016, 1e-6 * 0.016 * 0.016);
  EXPECT_EQ(s.area_over_nothing, 0.0);
  EXPECT_EQ(s.overhang, 0.0);
  EXPECT_NEAR(s.gap, 0.0, kExact);
  EXPECT_NEAR(s.penetration, 0.0, kExact);
  EXPECT_FALSE(s.centre_in_material);
}

TEST(CavityPlacement, BoxCentredOnThePlateEdgeHangsHalfOverNothing) {
  // The same cube centred on the edge y = 0: 8 mm of it beyond the edge, half its area.
  const SurfaceMount s = measure_surface_mount(plate(), box({0.19, 0.0, 0.0095}, {0.016, 0.016, 0.016}));
  EXPECT_NEAR(s.overhang, 0.008, 1e-9);
  EXPECT_NEAR(s.edge_point.y(), 0.0, kExact);
  // The plate's edge falls between two rows of the grid's cells: the share exactly.
  EXPECT_NEAR(s.area_over_nothing / s.footprint_area, 0.5, 1e-9);
}

TEST(CavityPlacement, BoxSunkIntoOrFloatingAboveThePlate) {
  const Model m = plate();
  const SurfaceMount sunk = measure_surface_mount(m, box({0.1, 0.03, 0.009}, {0.016, 0.016, 0.016}));
  EXPECT_NEAR(sunk.penetration, 0.0005, kExact);
  EXPECT_NEAR(sunk.gap, -0.0005, kExact);
  const SurfaceMount floating = measure_surface_mount(m, box({0.1, 0.03, 0.011}, {0.016, 0.016, 0.016}));
  EXPECT_NEAR(floating.gap, 0.0015, kExact);
  EXPECT_EQ(floating.penetration, 0.0);
  // Under the plate: the normal turns, the same seat works.
  const SurfaceMount below = measure_surface_mount(m, box({0.1, 0.03, -0.0095}, {0.016, 0.016, 0.016}));
  EXPECT_NEAR(below.normal.z(), -1.0, kExact);
  EXPECT_NEAR(below.gap, 0.0, kExact);
}

TEST(CavityPlacement, BoxOnAStripSeesTheSectionNotItsWidth) {
  // A 10 mm cube on a 20 x 5 mm strip: its centre 7.5 mm above the axis is outside the material
  // (2.5 mm of half height), though within half the width; it sits on the upper face.
  const Model m = strip(0.02, 0.005);
  EXPECT_FALSE(in_material(m, {0.28, 0, 0.0075}));
  EXPECT_TRUE(in_material(m, {0.28, 0.009, 0.002}));
  const SurfaceMount s = measure_surface_mount(m, box({0.28, 0, 0.0075}, {0.01, 0.01, 0.01}));
  EXPECT_NEAR(s.half_thickness, 0.0025, kExact);
  EXPECT_NEAR(s.gap, 0.0, kExact);
  EXPECT_EQ(s.overhang, 0.0);
  // 8 mm off the axis across the width: 3 mm over the side face y = -0.01.
  const SurfaceMount off = measure_surface_mount(m, box({0.28, -0.008, 0.0075}, {0.01, 0.01, 0.01}));
  EXPECT_NEAR(off.overhang, 0.003, 1e-9);
  EXPECT_NEAR(off.edge_point.y(), -0.01, kExact);
}

TEST(CavityPlacement, TiltedBoxTouchesAlongItsLowestEdge) {
  // A cube rolled 30 degrees about x: its lowest edge lies h (cos 30 + sin 30) below the centre.
  const double a = 30.0 * kPi / 180.0, h = 0.008;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(a, Vector3::UnitX()).toRotationMatrix();
  const double seat = 0.0015 + h * (std::cos(a) + std::sin(a));
  const Model m = plate();
  const SurfaceMount s = measure_surface_mount(m, box({0.1, 0.03, seat}, {0.016, 0.016, 0.016}, r));
  EXPECT_NEAR(s.gap, 0.0, kExact);
  EXPECT_NEAR(s.penetration, 0.0, kExact);
  EXPECT_EQ(s.overhang, 0.0);
  // Its shadow (16 mm x 16 (cos 30 + sin 30) mm) reaches 10.93 mm from the centre across y:
  // 2.93 mm beyond the edge when the centre is 8 mm from it.
  const SurfaceMount off = measure_surface_mount(m, box({0.1, 0.008, seat}, {0.016, 0.016, 0.016}, r));
  EXPECT_NEAR(off.overhang, h * (std::cos(a) + std::sin(a)) - 0.008, 1e-9);
}

TEST(CavityPlacement, CylinderStandingOnATiltedBeam) {
  // A strip 20 x 5 mm along (1, 1, 1)/sqrt(3), its height along the part of z across it. A
  // canister of 10 mm diameter standing on its upper face sits; one of 24 mm overhangs both
  // sides by 2 mm.
  const Vector3 dir = Vector3(1, 1, 1).normalized();
  const Vector3 up = (Vector3::UnitZ() - Vector3::UnitZ().dot(dir) * dir).normalized();
  const Model m = strip(0.02, 0.005, dir, up);
  const Vector3 mid = 0.15 * dir;
  const SurfaceMount s = measure_surface_mount(m, cylinder(mid + (0.0025 + 0.005) * up, 0.010, 0.010, up));
  EXPECT_NEAR((s.normal - up).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.gap, 0.0, kExact);
  EXPECT_NEAR(s.penetration, 0.0, kExact);
  EXPECT_EQ(s.overhang, 0.0);
  // The grid's nodes sample the disc's edge; its area to the grid's resolution (a 40 x 40 grid
  // on the disc: about 1 %).
  EXPECT_NEAR(s.footprint_area, kPi * 0.005 * 0.005, 0.02 * kPi * 0.005 * 0.005);
  // The outline is sampled in 320 directions: the overhang to R (1 - cos(pi / 320)) = 0.6 um.
  const SurfaceMount wide = measure_surface_mount(m, cylinder(mid + (0.0025 + 0.005) * up, 0.024, 0.010, up));
  EXPECT_NEAR(wide.overhang, 0.002, 1e-6);
}

TEST(CavityPlacement, BoreAlongThePlateLeavesItsWall) {
  // 1.5 mm bore along x on the mid-plane of a 3 mm plate: 0.75 mm of material above and below.
  const BoreFit f = measure_bore_fit(plate(), cylinder({0.1, 0.03, 0.0}, 0.0015, 0.01, Vector3::UnitX()));
  EXPECT_NEAR(f.clearance, 0.00075, kExact);
  // Near the edge y = 0 (centre 2 mm from it): the side wall, 1.25 mm, is thicker than the top.
  const BoreFit e = measure_bore_fit(plate(), cylinder({0.1, 0.002, 0.0}, 0.0015, 0.01, Vector3::UnitX()));
  EXPECT_NEAR(e.clearance, 0.00075, kExact);
  // 1 mm from the edge: only 0.25 mm of side wall.
  const BoreFit thin = measure_bore_fit(plate(), cylinder({0.1, 0.001, 0.0}, 0.0015, 0.01, Vector3::UnitX()));
  EXPECT_NEAR(thin.clearance, 0.00025, kExact);
  EXPECT_NEAR(thin.boundary.y(), 0.0, kExact);
}

TEST(CavityPlacement, EightMillimetreBoreInATwoMillimetreStripBreaksOut) {
  // Along the strip's axis: radius 4 mm against 1 mm of half height: out by 3 mm.
  const BoreFit beam = measure_bore_fit(strip(0.02, 0.002), cylinder({0.15, 0, 0}, 0.008, 0.02, Vector3::UnitX()));
  EXPECT_NEAR(beam.clearance, -0.003, kExact);
  // The same in a 2 mm plate.
  const BoreFit shell = measure_bore_fit(plate(0.002), cylinder({0.1, 0.03, 0}, 0.008, 0.02, Vector3::UnitX()));
  EXPECT_NEAR(shell.clearance, -0.003, kExact);
}

TEST(CavityPlacement, BoreThroughTheThicknessAndTilted) {
  // Axis along the normal: a 4 mm hole 2 mm deep in a 3 mm plate leaves 0.5 mm above and below.
  const BoreFit through = measure_bore_fit(plate(), cylinder({0.1, 0.03, 0}, 0.004, 0.002, Vector3::UnitZ()));
  EXPECT_NEAR(through.clearance, 0.0005, kExact);
  // Tilted 45 degrees in x-z in a 10 mm plate: a 2 x 4 mm cylinder reaches
  // (r + L/2) / sqrt(2) = 2.12 mm above the mid-plane at its rims: 2.88 mm of wall. The rim is
  // sampled every 2 pi / 52 around: the highest point to r (1 - cos(pi / 52)) = 1.8 um.
  const BoreFit tilted = measure_bore_fit(plate(0.01), cylinder({0.1, 0.03, 0}, 0.002, 0.004, Vector3(1, 0, 1)));
  EXPECT_NEAR(tilted.clearance, 0.005 - (0.001 + 0.002) / std::sqrt(2.0), 2e-6);
  // Along a tilted strip (20 x 6 mm along (1, 1, 1)): a 4 mm bore leaves 1 mm to the faces
  // (to r (1 - cos(pi / 52)) = 3.6 um, as above).
  const Vector3 dir = Vector3(1, 1, 1).normalized();
  const Vector3 up = (Vector3::UnitZ() - Vector3::UnitZ().dot(dir) * dir).normalized();
  const BoreFit beam = measure_bore_fit(strip(0.02, 0.006, dir, up), cylinder(0.15 * dir, 0.004, 0.02, dir));
  EXPECT_NEAR(beam.clearance, 0.001, 4e-6);
  EXPECT_GE(beam.clearance, 0.001 - 1e-12);  // sampling can only miss the thinnest point
  // Within 5 mm of the beam's free end (x = 0.3): the end face is the thinnest wall.
  const BoreFit end = measure_bore_fit(strip(0.02, 0.006, dir, up), cylinder(0.2895 * dir, 0.004, 0.02, dir));
  EXPECT_NEAR(end.clearance, 0.3 - 0.2995, 1e-9);
}

TEST(CavityPlacement, BoreTakesItsMassOutAndKeepsTheMassMatrixPositive) {
  // A 4 mm bore, 1 mm deep, on the mid-plane of the 3 mm plate (placed across an element
  // corner so that it cuts four elements): the model loses rho V, all of it (every grid point
  // of the bore lies in some element), to round-off.
  Model m = plate();
  const double before = total_mass(m);
  const CavityBody b = cylinder({0.1, 0.03, 0.0}, 0.004, 0.001, Vector3::UnitZ());
  const BoreRemoval r = remove_bore_material(m, b, false);
  const double expect = 7850.0 * kPi * 0.002 * 0.002 * 0.001;
  EXPECT_NEAR(r.mass, expect, 1e-12 * expect);
  EXPECT_NEAR(before - total_mass(m), expect, 1e-9 * expect);
  EXPECT_EQ(r.elements, 4);
  EXPECT_GT(r.least_solid_fraction, 0.0);
  m.validate();
  // The cut elements' stiffness is kept unless asked.
  for (const auto& mat : m.materials) EXPECT_EQ(mat.youngs_modulus, 2.1e11);
  Model s = plate();
  const BoreRemoval rs = remove_bore_material(s, b, true);
  EXPECT_TRUE(rs.stiffness);
  int scaled = 0;
  for (const auto& mat : s.materials) scaled += mat.youngs_modulus < 2.1e11;
  EXPECT_EQ(scaled, 4);
}

TEST(CavityPlacement, TriangleMeshIsLocatedAndCarriesACavity) {
  // The plate's quads split into triangles: located, a cube seated on it, and its edge found.
  const Model q = plate();
  Model t = q;
  t.shells.clear();
  for (const auto& e : q.shells) {
    t.triangles.push_back({{e.nodes[0], e.nodes[1], e.nodes[2]}, e.section});
    t.triangles.push_back({{e.nodes[0], e.nodes[2], e.nodes[3]}, e.section});
  }
  const Location loc = locate(t, {0.1234, 0.0321, 0.001});
  EXPECT_EQ(loc.kind, Location::Kind::Triangle);
  EXPECT_NEAR((loc.foot - Vector3(0.1234, 0.0321, 0)).norm(), 0.0, kExact);
  double wsum = 0;
  for (double w : loc.weights) wsum += w;
  EXPECT_NEAR(wsum, 1.0, 1e-12);
  EXPECT_TRUE(loc.inside());
  const SurfaceMount s = measure_surface_mount(t, box({0.19, 0.03, 0.0095}, {0.016, 0.016, 0.016}));
  EXPECT_NEAR(s.gap, 0.0, kExact);
  EXPECT_EQ(s.overhang, 0.0);
  const SurfaceMount edge = measure_surface_mount(t, box({0.19, 0.0, 0.0095}, {0.016, 0.016, 0.016}));
  EXPECT_NEAR(edge.overhang, 0.008, 1e-9);
  const BoreFit f = measure_bore_fit(t, cylinder({0.1, 0.001, 0.0}, 0.0015, 0.01, Vector3::UnitX()));
  EXPECT_NEAR(f.clearance, 0.00025, kExact);
}

}  // namespace
}  // namespace pdamp::fem
