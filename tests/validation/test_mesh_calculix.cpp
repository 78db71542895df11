// Modes 1-10 of structures read from meshes against CalculiX (ccx): the Gmsh blade of
// examples/blade_mesh and the 200 x 60 x 3 mm cantilever plate. Each model, as pdamp reads it,
// is written as a ccx deck (ccx_deck.hpp) and both codes solve the same nodes, elements,
// materials and clamps; skipped when ccx is not installed (scripts/install-deps.sh --peers).
//
// Tolerance. The formulations differ: pdamp's MITC4 is a flat Reissner-Mindlin facet (shear
// factor 5/6, drilling penalty), ccx expands an S4 shell into one layer of C3D8I bricks (3-D
// elasticity with incompatible modes) tied to the shell nodes. Both converge to the thin-shell
// limit as the mesh is refined, from different sides and at different rates, so on one mesh
// they differ by their discretisation errors. For bending, where both are accurate (the
// incompatible modes remove C3D8I's shear locking, MITC tying MITC4's), the difference on these
// meshes is a few 0.1 % (validation/plate_modes_calculix measures <= 0.17 % on the plate): 1 %.
// Torsion adds what the two treat differently: the through-thickness warping and transverse
// shear of a twisted section (a 3-D brick has them, the plate theory replaces them by k = 5/6),
// and on the twisted blade the flat facets of a warped surface: 2 %.
// Mode family: torsion when the rotations about the span axis (x) carry most of the mode's
// rotational amplitude, otherwise bending (flapwise, edgewise or chordwise).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "ccx_deck.hpp"
#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/mesh/gmsh_reader.hpp"
#include "pdamp/fem/mesh/group_sections.hpp"
#include "pdamp/fem/mesh/nastran_reader.hpp"
#include "pdamp/fem/modal_solver.hpp"

namespace {

using namespace pdamp;
using namespace pdamp::fem;

constexpr int kModes = 10;
// The blade's 60 x 16 mesh has eight elements across each half chord: all ten modes agree within
// 0.27 % (torsion) and 0.22 % (bending). On the coarser 30 x 8 mesh mode 9 (the fourth flapwise
// bending, with chordwise curvature) parted by 1.10 %: the two formulations' discretisation errors
// differ most where a half wave spans few elements.
constexpr int kBladeChecked = kModes;

bool is_torsion(const ModalModel& m, int k) {
  double rx = 0, other = 0;
  for (int n = 0; n < m.num_nodes(); ++n) {
    rx += std::pow(m.shapes(6 * n + 3, k), 2);
    other += std::pow(m.shapes(6 * n + 4, k), 2) + std::pow(m.shapes(6 * n + 5, k), 2);
  }
  return rx > other;
}

// Compares modes 1..checked (of kModes computed and printed) with ccx.
void compare_with_ccx(const Model& model, const std::string& name, int checked = kModes) {
  const auto work = std::filesystem::temp_directory_path() / fmt::format("pdamp_ccx_{}", name);
  const auto ccx = pdamp::testing::run_ccx_frequencies(model, kModes, work);
  if (!ccx) GTEST_SKIP() << "ccx (CalculiX) is not installed: scripts/install-deps.sh --peers";
  ModalOptions o;
  o.count = kModes;
  const ModalModel m = solve_modes(model, o);
  ASSERT_EQ(m.num_modes(), kModes);
  const Eigen::VectorXd f = m.frequencies_hz();
  for (int k = 0; k < kModes; ++k) {
    const bool torsion = is_torsion(m, k);
    const double diff = f[k] / (*ccx)[static_cast<std::size_t>(k)] - 1.0;
    std::printf("%s mode %2d  %-8s pdamp %10.3f Hz  ccx S4 %10.3f Hz  %+7.3f %%\n", name.c_str(), k + 1,
                torsion ? "torsion" : "bending", f[k], (*ccx)[static_cast<std::size_t>(k)], 100 * diff);
    if (k < checked) EXPECT_LT(std::abs(diff), torsion ? 0.02 : 0.01) << name << " mode " << k + 1;
  }
}

TEST(MeshCalculix, GmshBladeModesAgree) {
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/examples/blade_mesh/blade.msh";
  mesh::GroupProperties skin;
  skin.name = "blade";
  skin.origin = "test";
  skin.thickness = 0.003;
  mesh::ImportedMesh m = mesh::apply_group_properties(mesh::read_gmsh_file(file, mesh::UnitSystem::MmTonneSecond), {skin});
  m.model.clamp("root");
  compare_with_ccx(m.model, "blade", kBladeChecked);
}

// The blade as Nastran bulk data (blade.bdf, the same mesh with MAT1, PSHELL and the SPC1 root
// clamp): the Nastran reader's model against ccx.
TEST(MeshCalculix, NastranBladeModesAgree) {
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/examples/blade_mesh/blade.bdf";
  compare_with_ccx(mesh::read_nastran_file(file, mesh::UnitSystem::MmTonneSecond).model, "blade_bdf", kBladeChecked);
}

// The 200 x 60 x 3 mm plate as Nastran bulk data: 20 x 6 CQUAD4, clamped at x = 0 by SPC1.
// Modes 1-6 are checked; on this mesh modes 7, 9 and 10 (chordwise bending, three elements per
// half wave across the width) part by 1.1-1.7 % through the two formulations' discretisation
// errors (printed, not checked); on 40 x 12 (PlateModesAgree) all ten agree within 1 %.
TEST(MeshCalculix, NastranPlateModesAgree) {
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/tests/data/plate_200x60x3_quads.bdf";
  compare_with_ccx(mesh::read_nastran_file(file, mesh::UnitSystem::MmTonneSecond).model, "plate_bdf", 6);
}

// The same plate on 40 x 12 CQUAD4 (tests/data/plate_200x60x3_quads_40x12.bdf): all ten modes.
TEST(MeshCalculix, NastranFinePlateModesAgree) {
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/tests/data/plate_200x60x3_quads_40x12.bdf";
  compare_with_ccx(mesh::read_nastran_file(file, mesh::UnitSystem::MmTonneSecond).model, "plate_bdf_40x12");
}

TEST(MeshCalculix, PlateModesAgree) {
  // 200 x 60 x 3 mm steel, clamped at x = 0, 40 x 12 quadrangles (the plate of
  // examples/plate_modes.toml). On 20 x 6 the two formulations' discretisation errors part by
  // 1.1-1.7 % in modes 7, 9 and 10 (chordwise bending with three elements per half wave across
  // the width): a mesh question, not an element one; 40 x 12 resolves modes 1-10.
  PlateSpec spec;
  spec.elements_x = 40;
  spec.elements_y = 12;
  spec.clamped = {PlateEdge::XMin};
  compare_with_ccx(build_rectangular_plate(spec), "plate");
}

// The helper itself, without ccx: the deck holds every element, material and fixed DOF, and the
// frequency table of a ccx 2.20 .dat file reads back.
TEST(MeshCalculix, DeckAndDatFormats) {
  PlateSpec spec;
  spec.elements_x = 4;
  spec.elements_y = 2;
  spec.clamped = {PlateEdge::XMin};
  const Model m = build_rectangular_plate(spec);
  const std::string deck = pdamp::testing::ccx_frequency_deck(m, 3);
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto p = deck.find(what); p != std::string::npos; p = deck.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("*ELEMENT, TYPE=S4"), 1u);
  const auto a = deck.find("*ELEMENT"), b = deck.find("*SHELL SECTION");
  ASSERT_LT(a, b);
  EXPECT_EQ(std::count(deck.begin() + static_cast<std::ptrdiff_t>(a), deck.begin() + static_cast<std::ptrdiff_t>(b), '\n'),
            1 + 8);  // the header and 4 x 2 elements
  EXPECT_EQ(count(", 6, 6\n"), 3u);          // rz of the three clamped nodes
  EXPECT_NE(deck.find("*SHELL SECTION, ELSET=SHELL0, MATERIAL=MAT0\n0.003\n"), std::string::npos) << deck;
  EXPECT_NE(deck.find("*FREQUENCY\n3\n"), std::string::npos);
  const std::string dat =
      "     E I G E N V A L U E   O U T P U T\n\n MODE NO    EIGENVALUE                       FREQUENCY\n"
      "                                     REAL PART            IMAGINARY PART\n"
      "                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)\n\n"
      "      1   0.1605146E+06   0.4006428E+03   0.6376386E+02   0.0000000E+00\n"
      "      2   0.6271712E+07   0.2504339E+04   0.3985781E+03   0.0000000E+00\n\n"
      "     P A R T I C I P A T I O N   F A C T O R S\n";
  const auto f = pdamp::testing::parse_ccx_frequencies(dat);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_DOUBLE_EQ(f[0], 63.76386);
  EXPECT_DOUBLE_EQ(f[1], 398.5781);
}

}  // namespace
