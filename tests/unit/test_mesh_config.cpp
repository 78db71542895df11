// [structure] kind = "mesh": the case file's keys reach the reader and the model (file relative
// to the case file, format from the extension, units, group properties, clamps by node set and
// sphere), and each kind of bad input is one InputError line naming the file and the key.
#include <gtest/gtest.h>

#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/fem/from_config.hpp"
#include "pdamp/fem/modal_solver.hpp"

namespace {

using namespace pdamp;

// The case file lives in tests/unit/ (only its folder matters): the mesh is found relative to it.
const std::string kCase = std::string(PDAMP_SOURCE_DIR) + "/tests/unit/case.toml";

const char* kMesh = R"([structure]
kind = "mesh"
modes = { count = 4 }

[structure.mesh]
file = "../data/gmsh/strip.msh"
units = "mm-t-s"

[[structure.mesh.group]]
name = "skin"
thickness = 0.003
material = { density = 2700.0, youngs_modulus = 7.0e10 }

[[structure.clamp]]
node_set = "root"
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    const auto c = config::read_structure_text(text, kCase);
    const auto s = fem::build_structure(c.structure);
    (void)fem::solve_modes(s.model, s.options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshConfig, ReadsTheMeshRelativeToTheCaseFile) {
  const auto c = config::read_structure_text(kMesh, kCase);
  ASSERT_EQ(c.structure.kind, config::StructureKind::Mesh);
  const auto& m = c.structure.fe.mesh;
  EXPECT_EQ(m.format, config::MeshConfig::Format::Gmsh);  // from .msh
  EXPECT_EQ(m.units, config::MeshConfig::Units::MmTonneSecond);
  EXPECT_EQ(m.path, std::string(PDAMP_SOURCE_DIR) + "/tests/data/gmsh/strip.msh");
  const auto s = fem::build_structure(c.structure);
  EXPECT_EQ(s.model.num_nodes(), 15);
  EXPECT_EQ(s.model.shells.size(), 8u);
  EXPECT_TRUE(s.model.beams.empty());  // no group gives the curves a beam section
  // Aluminium strip 0.2 x 0.06 x 0.003 m: 0.0972 kg. The material not given (nu) is the
  // [structure.material] default.
  ASSERT_EQ(s.model.materials.size(), 1u);
  EXPECT_DOUBLE_EQ(s.model.materials[0].poisson_ratio, 0.3);
  EXPECT_NEAR(fem::total_mass(s.model), 2700.0 * 0.2 * 0.06 * 0.003, 1e-12);
  EXPECT_NE(s.source.find("gmsh, units mm-t-s, converted to SI"), std::string::npos) << s.source;
  ASSERT_EQ(s.summary.size(), 2u);
  EXPECT_NE(s.summary[0].find("total mass 0.0972 kg, centre of gravity (0.1, 0.03, 0) m"), std::string::npos) << s.summary[0];
  EXPECT_NE(s.summary[1].find("size 0.2 x 0.06 x 0 m"), std::string::npos) << s.summary[1];
  // The clamp fixed the three root nodes.
  int fixed = 0;
  for (bool f : s.model.fixed) fixed += f;
  EXPECT_EQ(fixed, 18);
  const auto modes = fem::solve_modes(s.model, s.options);
  EXPECT_EQ(modes.rigid_modes, 0);
}

// The same mesh read as metres is 1e9 times heavier: what `pdamp check` shows at once.
TEST(MeshConfig, UnitsScaleTheModel) {
  const auto si = fem::build_structure(config::read_structure_text(replace(kMesh, "\"mm-t-s\"", "\"SI\""), kCase).structure);
  EXPECT_NEAR(fem::total_mass(si.model), 2700.0 * 200 * 60 * 0.003, 1e-3);
}

TEST(MeshConfig, ClampBySphere) {
  const std::string text = replace(kMesh, "node_set = \"root\"", "sphere_center = [0.2, 0.06, 0.0]\nsphere_radius = 0.001");
  const auto s = fem::build_structure(config::read_structure_text(text, kCase).structure);
  int fixed = 0;
  for (bool f : s.model.fixed) fixed += f;
  EXPECT_EQ(fixed, 6);  // the corner node only
  EXPECT_NE(error_of(replace(text, "sphere_radius = 0.001", "")).find("a sphere needs both"), std::string::npos);
}

TEST(MeshConfig, BadInputNamesFileAndKey) {
  std::string e = error_of(replace(kMesh, "strip.msh", "strip.stl"));
  EXPECT_NE(e.find("case.toml:6: structure.mesh.file: the extension '.stl' names no format"), std::string::npos) << e;
  e = error_of(replace(kMesh, "strip.msh", "missing.msh"));
  EXPECT_NE(e.find("case.toml:6: structure.mesh.file: "), std::string::npos) << e;
  EXPECT_NE(e.find("missing.msh: cannot open the Gmsh mesh file"), std::string::npos) << e;
  e = error_of(replace(kMesh, "units = \"mm-t-s\"", "units = \"mm\""));
  EXPECT_NE(e.find("structure.mesh.units"), std::string::npos) << e;
  EXPECT_NE(e.find("SI | mm-t-s"), std::string::npos) << e;
  e = error_of(replace(kMesh, "thickness = 0.003\n", ""));
  EXPECT_NE(e.find("case.toml:10: structure.mesh.group[0].name: a group gives a `thickness`"), std::string::npos) << e;
  e = error_of(replace(kMesh, "name = \"skin\"", "name = \"skin\"\nwidth = 0.01"));
  EXPECT_NE(e.find("structure.mesh.group[0].width: belongs to a beam section"), std::string::npos) << e;
  e = error_of(replace(kMesh, "name = \"skin\"", "name = \"stiffener\""));
  EXPECT_NE(e.find("surface 1 (physical group skin) has shell elements but no thickness"), std::string::npos) << e;
  e = error_of(replace(kMesh, "node_set = \"root\"", "node_set = \"rot\""));
  EXPECT_NE(e.find("no node set 'rot'; allowed: all | physical1d7 | root | skin | stiffener | tip"), std::string::npos) << e;
  e = error_of(replace(kMesh, "kind = \"mesh\"", "kind = \"plate\""));
  EXPECT_NE(e.find("structure.mesh: is read only when kind = \"mesh\""), std::string::npos) << e;
}

// A triangle mesh (Gmsh) assembles: its mass is rho t A whatever the triangulation, and once
// clamped along one edge it has no rigid-body mode.
TEST(MeshConfig, TriangleMeshBuildsAndSolves) {
  std::string text = replace(kMesh, "strip.msh", "tri.msh");
  text = replace(text, "name = \"skin\"", "name = \"plate\"");
  text = replace(text, "node_set = \"root\"", "node_set = \"left\"");
  const auto s = fem::build_structure(config::read_structure_text(text, kCase).structure);
  EXPECT_GT(s.model.triangles.size(), 4u);
  EXPECT_TRUE(s.model.shells.empty());
  EXPECT_NEAR(fem::total_mass(s.model), 2700.0 * 0.1 * 0.05 * 0.003, 1e-12);
  const auto modes = fem::solve_modes(s.model, s.options);
  EXPECT_EQ(modes.rigid_modes, 0);
  EXPECT_GT(modes.omega[0], 0.0);
  EXPECT_NE(s.quality.find("triangular shells"), std::string::npos) << s.quality;
}

// A beam group: the stiffener's lines become beams with the group's rectangle.
TEST(MeshConfig, BeamGroup) {
  const std::string text = std::string(kMesh) +
                           "[[structure.mesh.group]]\nname = \"stiffener\"\nsection = \"rectangle\"\nwidth = 0.004\n"
                           "height = 0.008\norientation = [0, 0, 1]\n";
  const auto s = fem::build_structure(config::read_structure_text(text, kCase).structure);
  ASSERT_EQ(s.model.beams.size(), 4u);
  ASSERT_EQ(s.model.beam_sections.size(), 1u);
  EXPECT_NEAR(s.model.beam_sections[0].area, 0.004 * 0.008, 1e-15);
  // The stiffener takes [structure.material] (steel): 7850 * 0.2 * 32e-6 kg on top of the skin.
  EXPECT_NEAR(fem::total_mass(s.model), 2700.0 * 0.2 * 0.06 * 0.003 + 7850.0 * 0.2 * 0.004 * 0.008, 1e-9);
}

}  // namespace
