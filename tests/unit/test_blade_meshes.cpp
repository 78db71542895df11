// The blade of examples/blade_mesh written twice from blade.geo, as Gmsh 4.1 (blade.msh) and as
// Nastran bulk data (blade.bdf, gmsh's GRID and CQUAD4 cards with properties and the SPC1 root
// clamp added by make_mesh.sh): both read to the same structure and the same modes.
#include <gtest/gtest.h>

#include <string>

#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/mesh/gmsh_reader.hpp"
#include "pdamp/fem/mesh/group_sections.hpp"
#include "pdamp/fem/mesh/nastran_reader.hpp"
#include "pdamp/fem/modal_solver.hpp"

namespace {

using namespace pdamp::fem;

TEST(BladeMeshes, GmshAndNastranFilesGiveTheSameBlade) {
  const std::string dir = std::string(PDAMP_SOURCE_DIR) + "/examples/blade_mesh/";
  mesh::GroupProperties skin;
  skin.name = "blade";
  skin.origin = "test";
  skin.thickness = 0.003;
  mesh::ImportedMesh g = mesh::apply_group_properties(mesh::read_gmsh_file(dir + "blade.msh", mesh::UnitSystem::MmTonneSecond), {skin});
  g.model.clamp("root");
  const mesh::ImportedMesh n = mesh::read_nastran_file(dir + "blade.bdf", mesh::UnitSystem::MmTonneSecond);
  ASSERT_EQ(n.model.num_nodes(), g.model.num_nodes());
  ASSERT_EQ(n.model.shells.size(), g.model.shells.size());
  int fixed_g = 0, fixed_n = 0;
  for (bool f : g.model.fixed) fixed_g += f;
  for (bool f : n.model.fixed) fixed_n += f;
  EXPECT_EQ(fixed_n, fixed_g);  // the SPC1 set is the physical curve "root"
  // gmsh writes GRID coordinates in 8 columns (6 significant digits): positions agree to about
  // 5e-6 relative, masses and frequencies to a few 1e-6; 1e-4 leaves room and still fails on any
  // wrong unit, thickness or clamp.
  EXPECT_NEAR(total_mass(n.model) / total_mass(g.model), 1.0, 1e-4);
  ModalOptions o;
  o.count = 6;
  const ModalModel a = solve_modes(g.model, o), b = solve_modes(n.model, o);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(b.omega[k] / a.omega[k], 1.0, 1e-4) << "mode " << k + 1;
}

}  // namespace
