// Result files: VTK XML for ParaView, atomic writes, CSV tables, JSON.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/json.hpp"
#include "pdamp/io/table.hpp"
#include "pdamp/io/vtk.hpp"

namespace pdamp::io {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(Vtk, ParticlesCarryIdRadiusVelocitySpinAndForce) {
  dem::Particles p;
  p.add({0, 0, 0}, 0.001, 7800);
  p.add({0.003, 0, 0}, 0.002, 7800);
  p.velocity[1] = {1, 2, 3};
  const std::string xml = particles_vtp(p);
  EXPECT_NE(xml.find("<Piece NumberOfPoints=\"2\" NumberOfVerts=\"2\""), std::string::npos);
  for (const char* name : {"\"id\"", "\"radius\"", "\"velocity\"", "\"angular_velocity\"", "\"force\""})
    EXPECT_EQ(count(xml, std::string("Name=") + name), 1) << name;
  EXPECT_NE(xml.find("\n1 2 3\n"), std::string::npos);
  EXPECT_EQ(count(xml, "<DataArray"), count(xml, "</DataArray>"));
}

TEST(Vtk, CavityWallsAtTheirPose) {
  dem::RigidPose pose;
  pose.center = {1, 0, 0};
  const std::string box = cavity_vtp(dem::CavityGeometry::box({0.02, 0.02, 0.02}), pose);
  EXPECT_NE(box.find("NumberOfPoints=\"8\""), std::string::npos);
  EXPECT_NE(box.find("NumberOfPolys=\"6\""), std::string::npos);
  EXPECT_NE(box.find("0.99 -0.01 -0.01"), std::string::npos);  // a corner, moved with the pose
  const std::string cyl = cavity_vtp(dem::CavityGeometry::cylinder(0.01, 0.02), pose);
  EXPECT_NE(cyl.find("NumberOfPolys=\"50\""), std::string::npos);  // 48 side quads + 2 caps
  PvdCollection pvd;
  pvd.add(0.5, "a.vtp", 1);
  EXPECT_NE(pvd.xml().find("<DataSet timestep=\"0.5\" part=\"1\" file=\"a.vtp\"/>"), std::string::npos);
}

TEST(AtomicFile, WritesWholeFileAndLeavesNoTemporary) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "pdamp_atomic";
  std::filesystem::remove_all(dir);
  write_file_atomic(dir / "sub" / "x.csv", "a,b\n1,2\n");
  EXPECT_EQ(read_text_file(dir / "sub" / "x.csv"), "a,b\n1,2\n");
  write_file_atomic(dir / "sub" / "x.csv", "replaced\n");
  EXPECT_EQ(read_text_file(dir / "sub" / "x.csv"), "replaced\n");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "sub")) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(Table, RoundTripsNumbersAndChecksRowWidth) {
  Table t({"x_m", "y_N"});
  t.add_row({Table::number(0.1), Table::number(1.0 / 3.0)});
  EXPECT_EQ(t.csv(), "x_m,y_N\n0.1,0.3333333333333333\n");  // shortest text that reads back exactly
  EXPECT_EQ(std::stod(Table::number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_THROW(t.add_row({"1"}), std::logic_error);
}

TEST(Json, NestedObjectsArraysAndEscapes) {
  JsonWriter j;
  j.begin_object().value("name", "a\"b").begin_array("v").value("", 1.5).value("", 2.0).end_array();
  j.value("nan", std::nan("")).end_object();
  EXPECT_EQ(j.str(), "{\n  \"name\": \"a\\\"b\",\n  \"v\": [\n    1.5,\n    2\n  ],\n  \"nan\": null\n}\n");
}

}  // namespace
}  // namespace pdamp::io
