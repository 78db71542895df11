// Overlapping dampers: GJK on the cavities' support maps against a point-sampling oracle (a point
// inside both cavities proves an overlap) and, for two boxes, the exact separating-axis test (15
// axes); cavities that only share a wall do not overlap. And a state that overflowed is reported
// as such, not as a particle that left its cavity.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/rng.hpp"
#include "pdamp/dem/cavity_overlap.hpp"
#include "pdamp/dem/particle_bed.hpp"

namespace pdamp::dem {
namespace {

DamperSetup cavity(bool box, const Vec3& size, const Vec3& center, const Vec3& axis, double roll) {
  DamperSetup s;
  s.geometry = box ? CavityGeometry::box(size) : CavityGeometry::cylinder(size.x, size.z);
  s.rest_center = center;
  s.rest_rotation = cavity_orientation(axis, roll);
  return s;
}

bool inside(const DamperSetup& s, const Vec3& x) {
  return s.geometry.contains(s.rest_rotation.transposed() * (x - s.rest_center));
}

// Separating-axis test of two boxes: disjoint when one of the 15 axes (3 + 3 face normals, 9 edge
// cross products) separates their projections.
bool boxes_overlap_sat(const DamperSetup& a, const DamperSetup& b) {
  Vec3 axes[15];
  int n = 0;
  for (int k = 0; k < 3; ++k) axes[n++] = a.rest_rotation.column(k);
  for (int k = 0; k < 3; ++k) axes[n++] = b.rest_rotation.column(k);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) axes[n++] = cross(a.rest_rotation.column(i), b.rest_rotation.column(j));
  for (const Vec3& l : axes) {
    if (norm(l) < 1e-9) continue;
    auto radius = [&](const DamperSetup& s) { return s.geometry.support(s.rest_rotation.transposed() * l); };
    if (std::abs(dot(b.rest_center - a.rest_center, l)) > radius(a) + radius(b)) return false;
  }
  return true;
}

TEST(CavityOverlap, IdenticalAndNestedCavitiesOverlap) {
  const auto a = cavity(true, {0.02, 0.02, 0.02}, {0, 0, 0}, {0, 0, 1}, 0.0);
  EXPECT_TRUE(cavities_overlap(a, a));
  EXPECT_TRUE(cavities_overlap(a, cavity(true, {0.005, 0.005, 0.005}, {0.001, 0, 0}, {1, 1, 0}, 0.3)));
  const auto c = cavity(false, {0.01, 0, 0.03}, {0, 0, 0}, {0, 1, 0}, 0.0);
  EXPECT_TRUE(cavities_overlap(c, c));
  EXPECT_TRUE(cavities_overlap(a, c));
}

TEST(CavityOverlap, SharedWallsAndGapsDoNotOverlap) {
  const auto a = cavity(true, {0.02, 0.02, 0.02}, {0, 0, 0}, {0, 0, 1}, 0.0);
  EXPECT_FALSE(cavities_overlap(a, cavity(true, {0.02, 0.02, 0.02}, {0.02, 0, 0}, {0, 0, 1}, 0.0)));    // face
  EXPECT_FALSE(cavities_overlap(a, cavity(true, {0.02, 0.02, 0.02}, {0.02, 0.02, 0.02}, {0, 0, 1}, 0.0)));  // corner
  EXPECT_TRUE(cavities_overlap(a, cavity(true, {0.02, 0.02, 0.02}, {0.0199, 0, 0}, {0, 0, 1}, 0.0)));  // 0.1 mm in
  // Two bores of 8 mm, 10 mm apart: 2 mm of material between them.
  const auto b1 = cavity(false, {0.008, 0, 0.03}, {0, 0, 0}, {1, 0, 0}, 0.0);
  EXPECT_FALSE(cavities_overlap(b1, cavity(false, {0.008, 0, 0.03}, {0, 0.01, 0}, {1, 0, 0}, 0.0)));
  EXPECT_TRUE(cavities_overlap(b1, cavity(false, {0.008, 0, 0.03}, {0, 0.0079, 0}, {1, 0, 0}, 0.0)));
  // Crossed bores through one point.
  EXPECT_TRUE(cavities_overlap(b1, cavity(false, {0.008, 0, 0.03}, {0, 0, 0}, {0, 1, 0}, 0.0)));
}

TEST(CavityOverlap, AgreesWithSamplingAndTheSeparatingAxisTest) {
  Rng rng(5);
  int overlapping = 0, sat_checked = 0;
  for (int k = 0; k < 1500; ++k) {
    auto random_cavity = [&] {
      const bool box = rng.uniform(0.0, 1.0) < 0.6;
      const Vec3 size{rng.uniform(0.005, 0.03), rng.uniform(0.005, 0.03), rng.uniform(0.005, 0.03)};
      const Vec3 center{rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02)};
      const Vec3 axis{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
      return cavity(box, size, center, norm(axis) > 0.1 ? axis : Vec3{0, 0, 1}, rng.uniform(-3.0, 3.0));
    };
    const DamperSetup a = random_cavity(), b = random_cavity();
    const bool gjk = cavities_overlap(a, b);
    EXPECT_EQ(gjk, cavities_overlap(b, a)) << k;
    overlapping += gjk;
    // A point inside both proves an overlap: GJK must have found it.
    bool common = false;
    const Vec3 h = a.geometry.half_extent();
    for (int s = 0; s < 3000 && !common; ++s) {
      const Vec3 local{rng.uniform(-h.x, h.x), rng.uniform(-h.y, h.y), rng.uniform(-h.z, h.z)};
      if (!a.geometry.contains(local)) continue;
      common = inside(b, a.rest_center + a.rest_rotation * local);
    }
    if (common) EXPECT_TRUE(gjk) << k;
    if (a.geometry.shape() == CavityShape::Box && b.geometry.shape() == CavityShape::Box) {
      EXPECT_EQ(gjk, boxes_overlap_sat(a, b)) << k;
      ++sat_checked;
    }
  }
  // The draws must give both answers often, or the comparison proves little.
  EXPECT_GT(overlapping, 300);
  EXPECT_LT(overlapping, 1200);
  EXPECT_GT(sat_checked, 400);
}

TEST(CavityOverlap, IdenticalDamperBlocksAreRefusedNamingTheSecond) {
  const std::string block = R"(
[[damper]]
cavity = { shape = "box", size = [0.02, 0.02, 0.02], center = [0, 0, 0] }
particles = { diameter = 0.002, count = 10 }
)";
  const auto c = config::read_case_text(
      "[structure]\nkind = \"prescribed\"\nmotion = { amplitude = 1e-4, frequency = 50.0 }\n" + block + block, "case.toml");
  Rng rng(1);
  std::vector<DamperSetup> s;
  for (std::size_t k = 0; k < c.dampers.size(); ++k) s.push_back(make_damper_setup(c.dampers[k], k, rng));
  try {
    require_separate_cavities(s, c.dampers);
    FAIL() << "identical dampers accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml:10: damper[1].cavity.center: the cavity of damper[1] overlaps that "
                                         "of damper[0]"),
              std::string::npos)
        << e.what();
  }
}

TEST(NonFiniteState, IsReportedAsAnOverflowNotALostParticle) {
  const CavityGeometry g = CavityGeometry::box({0.02, 0.02, 0.02});
  ParticleBed bed(g, RigidPose{}, BedContacts{}, {0, 0, -9.81});
  bed.particles().add({0, 0, 0}, 0.001, 7800.0);
  bed.prepare(bed.pose(), 1e-6);
  bed.particles().velocity[0] = {std::nan(""), 0, 0};
  try {
    bed.step(1e-6, bed.pose());
    FAIL() << "a NaN state went on";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("has a non-finite position at step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the state overflowed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pdamp::dem
