// The Gmsh .msh 4.1 reader on small meshes written by the gmsh program (tests/data/gmsh/*.geo say
// how): what it reads, that ASCII and binary of the same mesh read identically, how physical
// groups become node sets and sections, and the one-line errors for what it does not read.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <iterator>
#include <string>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/mesh/gmsh_reader.hpp"
#include "pdamp/fem/mesh/group_sections.hpp"
#include "pdamp/fem/modal_solver.hpp"

namespace {

using namespace pdamp;
using namespace pdamp::fem;
using namespace pdamp::fem::mesh;

std::string data(const std::string& name) { return std::string(PDAMP_SOURCE_DIR) + "/tests/data/gmsh/" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

std::string error_of(const std::string& bytes) {
  try {
    (void)read_gmsh_buffer(bytes, "m.msh", UnitSystem::SI);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

GroupProperties shell_group(const std::string& name, double thickness) {
  GroupProperties g;
  g.name = name;
  g.origin = "case.toml:9: structure.mesh.group[0]";
  g.thickness = thickness;
  return g;
}

TEST(GmshReader, ReadsNodesElementsAndPhysicalGroups) {
  const GmshMesh g = read_gmsh_file(data("strip.msh"), UnitSystem::MmTonneSecond);
  const Model& m = g.mesh.model;
  // 5 x 3 transfinite grid: 15 nodes, 8 quadrangles; lines on the three physical curves
  // (4 + 2 + 2); the tip point is no structural element.
  EXPECT_EQ(m.num_nodes(), 15);
  EXPECT_EQ(m.shells.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 0u);
  EXPECT_EQ(m.beams.size(), 8u);
  ASSERT_EQ(g.shell_entities.size(), 1u);
  EXPECT_EQ(g.shell_entities[0].groups, std::vector<std::string>{"skin"});
  EXPECT_EQ(g.beam_entities.size(), 3u);
  // mm -> m on reading: the far corner is at (0.2, 0.06, 0).
  double xmax = 0, ymax = 0;
  for (const auto& x : m.nodes) xmax = std::max(xmax, x.x()), ymax = std::max(ymax, x.y());
  EXPECT_DOUBLE_EQ(xmax, 0.2);
  EXPECT_DOUBLE_EQ(ymax, 0.06);
  EXPECT_EQ(m.node_sets.at("skin").size(), 15u);
  EXPECT_EQ(m.node_sets.at("root").size(), 3u);
  EXPECT_EQ(m.node_sets.at("stiffener").size(), 5u);
  ASSERT_EQ(m.node_sets.at("tip").size(), 1u);
  EXPECT_DOUBLE_EQ(m.nodes[static_cast<std::size_t>(m.node_sets.at("tip")[0])].x(), 0.2);
  EXPECT_EQ(m.node_sets.at("physical1d7").size(), 3u);  // the unnamed physical curve 7
  EXPECT_EQ(m.node_sets.at("all").size(), 15u);
  for (int n : m.node_sets.at("root")) EXPECT_NEAR(m.nodes[static_cast<std::size_t>(n)].x(), 0.0, 1e-15);
  ASSERT_EQ(m.node_labels.size(), 15u);
  EXPECT_EQ(m.node_labels.front(), 1);
  EXPECT_EQ(g.mesh.report.format, MeshFormat::Gmsh);
  EXPECT_EQ(g.mesh.report.units, UnitSystem::MmTonneSecond);
  EXPECT_EQ(g.mesh.report.card_counts.at("quadrangle (4-node)"), 8);
}

TEST(GmshReader, AsciiAndBinaryReadIdentically) {
  const GmshMesh a = read_gmsh_file(data("strip.msh"), UnitSystem::SI);
  const GmshMesh b = read_gmsh_file(data("strip_bin.msh"), UnitSystem::SI);
  const Model &ma = a.mesh.model, &mb = b.mesh.model;
  ASSERT_EQ(ma.num_nodes(), mb.num_nodes());
  // Gmsh writes ASCII coordinates with 16 significant digits and a double needs 17 to round-trip:
  // the two may differ in the last bit, 2.3e-16 relative to the 200 mm extent at most.
  for (int n = 0; n < ma.num_nodes(); ++n)
    EXPECT_LT((ma.nodes[static_cast<std::size_t>(n)] - mb.nodes[static_cast<std::size_t>(n)]).norm(), 1e-15 * 200);
  EXPECT_EQ(ma.node_labels, mb.node_labels);
  ASSERT_EQ(ma.shells.size(), mb.shells.size());
  for (std::size_t e = 0; e < ma.shells.size(); ++e) EXPECT_EQ(ma.shells[e].nodes, mb.shells[e].nodes);
  ASSERT_EQ(ma.beams.size(), mb.beams.size());
  for (std::size_t e = 0; e < ma.beams.size(); ++e) EXPECT_EQ(ma.beams[e].nodes, mb.beams[e].nodes);
  EXPECT_EQ(ma.node_sets, mb.node_sets);
  EXPECT_EQ(b.mesh.report.card_counts.count("binary"), 1u);
}

TEST(GmshReader, ReadsTriangles) {
  const GmshMesh g = read_gmsh_file(data("tri.msh"), UnitSystem::MmTonneSecond);
  EXPECT_GT(g.mesh.model.triangles.size(), 4u);
  EXPECT_EQ(g.mesh.model.shells.size(), 0u);
  EXPECT_EQ(g.mesh.model.node_sets.at("left").size(), 3u);  // edge of 50 mm at size 25 mm
}

// Sections from the case file: the skin gets its thickness, the stiffener its beam section, the
// root and the unnamed curve keep only their nodes.
TEST(GmshReader, GroupsGiveSectionsAndDropNodeOnlyLines) {
  std::vector<GroupProperties> groups{shell_group("skin", 0.003)};
  GroupProperties st;
  st.name = "stiffener";
  st.origin = "case.toml:12: structure.mesh.group[1]";
  st.material.density = 2700;
  BeamSection b;
  b.area = 1e-4;
  b.iy = b.iz = 1e-9;
  b.torsion = 2e-9;
  st.beam = b;
  groups.push_back(st);
  const ImportedMesh m = apply_group_properties(read_gmsh_file(data("strip.msh"), UnitSystem::MmTonneSecond), groups);
  EXPECT_EQ(m.model.beams.size(), 4u);
  ASSERT_EQ(m.model.beam_sections.size(), 1u);
  EXPECT_EQ(m.model.materials.size(), 2u);
  EXPECT_DOUBLE_EQ(m.model.materials[static_cast<std::size_t>(m.model.beam_sections[0].material)].density, 2700.0);
  EXPECT_DOUBLE_EQ(m.model.shell_sections[0].thickness, 0.003);
  EXPECT_EQ(m.model.node_sets.at("root").size(), 3u);
  bool warned = false;
  for (const auto& w : m.report.warnings) warned = warned || w.find("4 line element(s)") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(GmshReader, GroupErrorsNameTheGroupAndTheEntity) {
  const auto err = [](const std::vector<GroupProperties>& groups) {
    try {
      (void)apply_group_properties(read_gmsh_file(data("strip.msh"), UnitSystem::MmTonneSecond), groups);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = err({});
  EXPECT_NE(e.find("surface 1 (physical group skin) has shell elements but no thickness"), std::string::npos) << e;
  e = err({shell_group("skin", 0.003), shell_group("skn", 0.003)});
  EXPECT_NE(e.find("case.toml:9: structure.mesh.group[0]: "), std::string::npos) << e;
  EXPECT_NE(e.find("no physical group 'skn'"), std::string::npos) << e;
  EXPECT_NE(e.find("skin | stiffener | tip"), std::string::npos) << e;
  e = err({shell_group("skin", 0.003), shell_group("root", 0.003)});
  EXPECT_NE(e.find("group 'root' gives a thickness but holds no triangle or quadrangle"), std::string::npos) << e;
}

// The same 20 x 6 grid as the built-in plate: the same modes (only the node numbering differs).
TEST(GmshReader, PlateMeshGivesTheBuiltInPlatesModes) {
  ImportedMesh m = apply_group_properties(read_gmsh_file(data("plate_20x6.msh"), UnitSystem::MmTonneSecond),
                                          {shell_group("plate", 0.003)});
  m.model.clamp("root");
  PlateSpec spec;
  spec.clamped = {PlateEdge::XMin};
  const Model builtin = build_rectangular_plate(spec);
  ModalOptions o;
  o.count = 8;
  const ModalModel a = solve_modes(m.model, o), b = solve_modes(builtin, o);
  ASSERT_EQ(a.num_modes(), 8);
  // Same elements on the same grid up to gmsh's coordinates (written to 16 digits, ~1e-13 mm
  // off the exact grid): eigenvalues agree to the solver's convergence, far below 1e-8.
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(a.omega[k] / b.omega[k], 1.0, 1e-8) << "mode " << k + 1;
}

TEST(GmshReader, RefusesWhatItDoesNotRead) {
  std::string e = error_of(slurp(data("tri_v22.msh")));
  EXPECT_NE(e.find("m.msh:2: $MeshFormat: format version 2.2 is not read; only 4.1"), std::string::npos) << e;
  e = error_of(slurp(data("tri_order2.msh")));
  EXPECT_NE(e.find("$Elements: element type 8 (3-node second-order line) is not supported"), std::string::npos) << e;
  e = error_of("");
  EXPECT_NE(e.find("no $MeshFormat"), std::string::npos) << e;
  e = error_of("hello\n");
  EXPECT_NE(e.find("m.msh:1: expected a section header"), std::string::npos) << e;
}

TEST(GmshReader, MalformedAsciiNamesTheLine) {
  const std::string good = slurp(data("strip.msh"));
  // Element 8 (on the root line) refers to node 99.
  std::string e = error_of(replace(good, "\n1 4 1 2\n8 4 12 \n", "\n1 4 1 2\n8 4 99 \n"));
  const auto line_of = [&](const std::string& text, const std::string& what) {
    return 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find(what)), '\n');
  };
  EXPECT_NE(e.find(fmt::format("m.msh:{}: $Elements: element 8 refers to node 99", line_of(good, "\n8 4 12") + 1)),
            std::string::npos) << e;
  e = error_of(replace(good, "200 60 0\n", "200 6O 0\n"));
  EXPECT_NE(e.find("$Nodes: a coordinate of node 3 must be a number, found '6O'"), std::string::npos) << e;
  e = error_of(good.substr(0, good.find("$EndElements") - 10));
  EXPECT_NE(e.find("$Elements: the file ends where"), std::string::npos) << e;
  e = error_of(replace(good, "$EndNodes", "$EndNode"));
  EXPECT_NE(e.find("$Nodes: expected $EndNodes, found '$EndNode'"), std::string::npos) << e;
  e = error_of(replace(good, "\n1 4 1 2\n8 4 12 \n", "\n1 4 1 2\n8 4 4 \n"));
  EXPECT_NE(e.find("element 8 uses node 4 twice"), std::string::npos) << e;
}

TEST(GmshReader, MalformedBinaryNamesTheByte) {
  const std::string good = slurp(data("strip_bin.msh"));
  const std::string e = error_of(good.substr(0, good.find("$EndNodes") - 20));
  EXPECT_NE(e.find("m.msh: byte "), std::string::npos) << e;
  EXPECT_NE(e.find("$Nodes: the file ends where a coordinate of node"), std::string::npos) << e;
}

}  // namespace
