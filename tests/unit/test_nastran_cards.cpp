// What the Nastran reader makes of each card: positions through chained CORD2R/CORD2C/CORD2S
// frames, displacement frames (CD) on constraints and springs, PBARL section values, the CBAR
// plane convention (I1 in the plane of the orientation vector), CONM2 mass and centre, MAT1's
// third constant, rigid and interpolation elements, units, INCLUDE, ENDDATA and cards not read.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <unistd.h>

#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/modal_solver.hpp"
#include "unit/nastran_test_decks.hpp"

namespace {

using namespace pdamp::test;
using namespace pdamp::fem;
using pdamp::fem::mesh::ImportedMesh;
using pdamp::fem::mesh::UnitSystem;

constexpr double kPi = std::numbers::pi;

// Node position by GRID id.
Vector3 at(const ImportedMesh& m, long long id) {
  for (std::size_t i = 0; i < m.model.node_labels.size(); ++i)
    if (m.model.node_labels[i] == id) return m.model.nodes[i];
  ADD_FAILURE() << "no GRID " << id;
  return Vector3::Zero();
}

int index_of(const ImportedMesh& m, long long id) {
  for (std::size_t i = 0; i < m.model.node_labels.size(); ++i)
    if (m.model.node_labels[i] == id) return static_cast<int>(i);
  return -1;
}

// A 2-node steel bar along x (GRIDs 1, 2) to hang other cards on.
const std::string kBar =
    "MAT1,1,2.1+11,,0.3,7850.\n"
    "PBAR,1,1,1.-4,2.-9,1.-9,3.-9\n"
    "GRID,1,,0.,0.,0.\n"
    "GRID,2,,1.,0.,0.\n"
    "CBAR,1,1,1,2,0.,1.,0.\n";

TEST(NastranCoords, ChainedRectangularCylindricalSpherical) {
  // CORD2R 1: origin (1, 2, 3), z = global z, x = global y (so y = -global x).
  // CORD2C 2 on 1: the same axes and origin. CORD2S 3 on basic. CORD2R 4 on the cylindrical 2.
  const std::string deck = kBar +
                           "CORD2R,1,0,1.,2.,3.,1.,2.,4.\n,1.,3.,3.\n"
                           "CORD2C,2,1,0.,0.,0.,0.,0.,1.\n,1.,0.,0.\n"
                           "CORD2S,3,0,0.,0.,0.,0.,0.,1.\n,1.,0.,0.\n"
                           "CORD2R,4,2,1.,0.,0.,1.,0.,1.\n,1.,90.,0.\n"
                           "GRID,11,1,1.,0.,0.\nGRID,12,1,0.,1.,0.\n"
                           "GRID,13,2,2.,90.,1.\n"
                           "GRID,14,3,1.,90.,0.\nGRID,15,3,2.,0.,0.\nGRID,16,3,1.,90.,90.\n"
                           "GRID,17,4,0.,0.,2.\n"
                           "CBAR,2,1,11,12,0.,0.,1.\nCBAR,3,1,13,14,0.,0.,1.\nCBAR,4,1,15,16,1.,0.,0.\nCBAR,5,1,17,1,0.,0.,1.\n";
  const ImportedMesh m = read_text(deck);
  const double tol = 1e-12;  // a few rounding steps of unit-size coordinates
  EXPECT_LT((at(m, 11) - Vector3(1, 3, 3)).norm(), tol);
  EXPECT_LT((at(m, 12) - Vector3(0, 2, 3)).norm(), tol);
  EXPECT_LT((at(m, 13) - Vector3(-1, 2, 4)).norm(), tol);  // r = 2 along CORD2C's y = -global x
  EXPECT_LT((at(m, 14) - Vector3(1, 0, 0)).norm(), tol);
  EXPECT_LT((at(m, 15) - Vector3(0, 0, 2)).norm(), tol);
  EXPECT_LT((at(m, 16) - Vector3(0, 1, 0)).norm(), tol);
  // CORD2R 4: origin at r = 1, theta = 0 of system 2 (= (1, 3, 3) in basic), z along 2's z.
  EXPECT_LT((at(m, 17) - Vector3(1, 3, 5)).norm(), tol);
}

TEST(NastranCoords, LengthsScaledAnglesNot) {
  const std::string deck = kBar + "CORD2C,2,0,0.,0.,0.,0.,0.,1.\n,1.,0.,0.\nGRID,13,2,2.,90.,1.\nCBAR,3,1,13,1,1.,0.,0.\n";
  const ImportedMesh si = read_text(deck);
  const ImportedMesh mm = read_text(deck, UnitSystem::MmTonneSecond);
  EXPECT_LT((at(si, 13) - Vector3(0, 2, 1)).norm(), 1e-12);
  EXPECT_LT((at(mm, 13) - Vector3(0, 2e-3, 1e-3)).norm(), 1e-15);
}

TEST(NastranCoords, ErrorsAtTheCard) {
  const std::string cycle = read_error(kBar + "CORD2R,1,2,0.,0.,0.,0.,0.,1.\n,1.,0.,0.\nCORD2R,2,1,0.,0.,0.,0.,0.,1.\n,1.,0.,0.\n");
  EXPECT_NE(cycle.find("a cycle of RID references"), std::string::npos) << cycle;
  const std::string flat = read_error(kBar + "CORD2R,1,0,0.,0.,0.,0.,0.,1.\n,0.,0.,5.\n");
  EXPECT_EQ(flat.rfind("deck.bdf:6: CORD2R: coordinate system 1: the points A, B, C define no frame", 0), 0u) << flat;
  const std::string cp = read_error(kBar + "GRID,3,7,0.,0.,0.\n");
  EXPECT_EQ(cp.rfind("deck.bdf:6: GRID field 3 (CP): coordinate system 7 is not defined", 0), 0u) << cp;
  const std::string cord1 = read_error(kBar + "CORD1R,7,1,2,3\nGRID,3,7,0.,0.,0.\n");
  EXPECT_NE(cord1.find("coordinate system 7 is a CORD1R (deck.bdf:6)"), std::string::npos) << cord1;
}

TEST(NastranDisplacementFrames, ComponentsMappedToGlobalAxes) {
  // CORD2R 1 is turned 90 degrees about z: local x = global y, local y = -global x. GRID 2 uses it.
  const std::string frame = "CORD2R,1,0,0.,0.,0.,0.,0.,1.\n,0.,1.,0.\n";
  std::string deck = kBar + frame;
  deck.replace(deck.find("GRID,2,,1.,0.,0."), 16, "GRID,2,,1.,0.,0.,1");
  const ImportedMesh m = read_text(deck + "SPC1,1,1,2\nCELAS2,7,100.,2,2\nCELAS2,8,100.,2,4,1,5\n");
  const int n = index_of(m, 2);
  EXPECT_FALSE(m.model.fixed[static_cast<std::size_t>(6 * n + 0)]);
  EXPECT_TRUE(m.model.fixed[static_cast<std::size_t>(6 * n + 1)]);  // local 1 = global y
  ASSERT_EQ(m.model.dof_springs.size(), 2u);
  EXPECT_EQ(m.model.dof_springs[0].dof_a, 6 * n + 0);  // local 2 = -global x: a grounded spring, sign free
  EXPECT_EQ(m.model.dof_springs[0].dof_b, -1);
  // Local rx of GRID 2 is global ry, the same direction as GRID 1's ry: k (u_a - u_b) holds.
  EXPECT_EQ(m.model.dof_springs[1].dof_a, 6 * n + 4);
  EXPECT_EQ(m.model.dof_springs[1].dof_b, 6 * index_of(m, 1) + 4);
  // Local ry of GRID 2 is -global rx: against GRID 1's rx the spring would act on u_a + u_b.
  EXPECT_NE(read_error(deck + "CELAS2,9,100.,2,5,1,4\n").find("opposite global directions"), std::string::npos);
  // A 45-degree frame: a single component is along no global axis: refused; 123 is fine.
  std::string deck45 = kBar + "CORD2R,1,0,0.,0.,0.,0.,0.,1.\n,1.,1.,0.\n";
  deck45.replace(deck45.find("GRID,2,,1.,0.,0."), 16, "GRID,2,,1.,0.,0.,1");
  const std::string e = read_error(deck45 + "SPC1,1,1,2\n");
  EXPECT_EQ(e.rfind("deck.bdf:8: SPC1 field 3 (C): component 1 of GRID 2 is along (0.7071, 0.7071, 0)", 0), 0u) << e;
  const ImportedMesh ok = read_text(deck45 + "SPC1,1,123,2\n");
  EXPECT_TRUE(ok.model.fixed[static_cast<std::size_t>(6 * index_of(ok, 2) + 1)]);
  const std::string spring = read_error(deck45 + "CELAS2,7,100.,2,1\n");
  EXPECT_NE(spring.find("CELAS2 field 5 (C1): component 1 of GRID 2"), std::string::npos) << spring;
  // A cylindrical CD on the axis: the frame is undefined, single components refused.
  std::string axis = kBar + "CORD2C,1,0,0.,0.,0.,1.,0.,0.\n,0.,0.,1.\n";
  axis.replace(axis.find("GRID,2,,1.,0.,0."), 16, "GRID,2,,1.,0.,0.,1");
  EXPECT_NE(read_error(axis + "SPC1,1,3,2\n").find("lies on the axis of its displacement frame CD = 1"), std::string::npos);
  EXPECT_EQ(read_error(axis + "SPC1,1,123456,2\n"), "");
}

TEST(NastranSections, PbarlBarRodTube) {
  // BAR: DIM1 = 2 along z, DIM2 = 4 along y; I1 (about z) = d1 d2^3 / 12; J from Roark's
  // rectangle formula. ROD r = 1, TUBE 2 / 1: closed forms.
  const std::string deck = kBar +
                           "PBARL,11,1,,BAR\n,2.,4.\nPBARL,12,1,,ROD\n,1.\nPBARL,13,1,,TUBE\n,2.,1.\n"
                           "CBAR,11,11,1,2,0.,1.,0.\nCBAR,12,12,1,2,0.,1.,0.\nCBAR,13,13,1,2,0.,1.,0.\n";
  const ImportedMesh m = read_text(deck);
  ASSERT_EQ(m.model.beams.size(), 4u);
  const auto sec = [&](int e) { return m.model.beam_sections[static_cast<std::size_t>(m.model.beams[static_cast<std::size_t>(e)].section)]; };
  const double rel = 1e-14;
  EXPECT_NEAR(sec(1).area, 8.0, rel * 8);
  EXPECT_NEAR(sec(1).iz, 2.0 * 64 / 12, rel * 11);
  EXPECT_NEAR(sec(1).iy, 4.0 * 8 / 12, rel * 3);
  EXPECT_NEAR(sec(1).torsion, 4.0 * 8 * (1.0 / 3 - 0.21 * 0.5 * (1 - 1.0 / 192)), rel * 8);
  EXPECT_NEAR(sec(2).area, kPi, rel * 4);
  EXPECT_NEAR(sec(2).iy, kPi / 4, rel);
  EXPECT_NEAR(sec(2).iz, kPi / 4, rel);
  EXPECT_NEAR(sec(2).torsion, kPi / 2, rel * 2);
  EXPECT_NEAR(sec(3).area, 3 * kPi, rel * 10);
  EXPECT_NEAR(sec(3).iy, 15 * kPi / 4, rel * 12);
  EXPECT_NEAR(sec(3).torsion, 15 * kPi / 2, rel * 24);
  EXPECT_EQ(sec(1).theory, BeamTheory::EulerBernoulli);
  EXPECT_NE(read_error(kBar + "PBARL,11,1,,I\n,2.,4.,1.,1.,1.,1.\n").find("PBARL field 5 (TYPE): 'I' is not supported"),
            std::string::npos);
}

TEST(NastranSections, CbarPlaneOneIsTheOrientationPlane) {
  // Cantilever CBAR along x, v = global y: plane 1 is x-y, so a tip force along y bends it with
  // I1 (tip deflection F L^3 / (3 E I1)) and one along z with I2. I1 = 2 I2 here, so swapping the
  // planes would be a factor 2 off; the assembled stiffness is solved exactly for the end load.
  const ImportedMesh m = read_text(kBar + "SPC1,1,123456,1\n");
  const AssembledSystem sys = assemble(m.model, MassKind::Consistent);
  const Eigen::MatrixXd k(sys.stiffness);
  const int n2 = index_of(m, 2);
  const double e = 2.1e11, i1 = 2e-9, i2 = 1e-9, l = 1.0;
  for (int c : {1, 2}) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(m.model.num_dofs());
    f[6 * n2 + c] = 1.0;
    const Eigen::VectorXd u = sys.dofs.expand(k.ldlt().solve(sys.dofs.restrict(f)));
    const double expected = l * l * l / (3 * e * (c == 1 ? i1 : i2));
    EXPECT_NEAR(u[6 * n2 + c], expected, 1e-9 * expected) << "component " << c;
  }
}

TEST(NastranSections, PbeamConstantAndTapered) {
  const std::string beam = "MAT1,1,2.1+11,,0.3,7850.\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nCBEAM,1,1,1,2,0.,1.,0.\n";
  // Constant section with an end-B station repeating A, and K1 = K2 = 0 (no shear flexibility).
  const ImportedMesh m = read_text(beam + "PBEAM,1,1,1.-4,2.-9,1.-9,,3.-9\n,,,,,,,,\n,YESA,1.,1.-4\n,0.,0.\n");
  EXPECT_EQ(m.model.beam_sections[0].theory, BeamTheory::EulerBernoulli);
  // Default K1 = K2 = 1: Timoshenko with shear factor 1.
  const ImportedMesh t = read_text(beam + "PBEAM,1,1,1.-4,2.-9,1.-9,,3.-9\n");
  EXPECT_EQ(t.model.beam_sections[0].theory, BeamTheory::Timoshenko);
  EXPECT_EQ(t.model.beam_sections[0].shear_factor_y, 1.0);
  const std::string tapered = read_error(beam + "PBEAM,1,1,1.-4,2.-9,1.-9,,3.-9\n,,,,,,,,\n,YESA,1.,2.-4\n");
  EXPECT_NE(tapered.find("PBEAM field 4 of continuation 2 (A): 0.0002 differs from end A's 0.0001: tapered"),
            std::string::npos)
      << tapered;
}

TEST(NastranMasses, Conm2TotalMassAndCentre) {
  // A 1 m steel bar (A = 1e-4 m^2: 0.785 kg, centre at x = 0.5) and two CONM2: 2 kg offset by
  // (0, 0, 0.1) from GRID 2, and 1 kg whose centre is given in basic (CID = -1) at (0.25, 0.2, 0).
  const ImportedMesh m = read_text(kBar + "CONM2,10,2,,2.,0.,0.,0.1\nCONM2,11,1,-1,1.,0.25,0.2,0.\n");
  const double bar = 7850.0 * 1e-4 * 1.0;
  EXPECT_NEAR(total_mass(m.model), bar + 3.0, 1e-12);
  const Vector3 c = mass_centre(m.model, MassKind::Consistent);
  const Vector3 expected = (bar * Vector3(0.5, 0, 0) + 2.0 * Vector3(1, 0, 0.1) + 1.0 * Vector3(0.25, 0.2, 0)) / (bar + 3);
  EXPECT_LT((c - expected).norm(), 1e-12);
  EXPECT_LT((m.model.point_masses[1].position - Vector3(0.25, 0.2, 0)).norm(), 1e-15);
}

TEST(NastranMasses, Conm2InertiaInItsFrame) {
  // CID 1 is turned 90 degrees about z (local x = global y). I11 = 1 about local x is about
  // global y; I21 = 0.25 is the product of inertia: J = [I11 -I21; -I21 I22] in local axes.
  const std::string deck = kBar + "CORD2R,1,0,0.,0.,0.,0.,0.,1.\n,0.,1.,0.\nCONM2,10,2,1,2.\n,1.,0.25,3.,0.,0.,5.\n";
  const ImportedMesh m = read_text(deck);
  const Eigen::Matrix3d j = m.model.point_masses[0].inertia.block<3, 3>(3, 3);
  Eigen::Matrix3d expected;
  // global x = -local y, global y = local x: J_xx = I22, J_yy = I11, J_xy = -(-I21) = +0.25.
  expected << 3.0, 0.25, 0, 0.25, 1.0, 0, 0, 0, 5.0;
  EXPECT_LT((j - expected).norm(), 1e-15);
  EXPECT_NE(read_error(kBar + "CONM2,10,2,,2.\n,1.,2.,1.\n").find("negative principal moment"), std::string::npos);
}

TEST(NastranMaterials, Mat1ThirdConstantAsNastran) {
  const auto nu_of = [](const std::string& mat) {
    std::string deck = kBar;
    deck.replace(0, deck.find('\n'), mat);
    return read_text(deck).model.materials[0];
  };
  EXPECT_NEAR(nu_of("MAT1,1,2.1+11,,0.3,7850.").poisson_ratio, 0.3, 1e-15);
  EXPECT_NEAR(nu_of("MAT1,1,2.1+11,8.+10,,7850.").poisson_ratio, 2.1e11 / (2 * 8e10) - 1, 1e-15);
  const Material g_nu = nu_of("MAT1,1,,8.+10,0.3,7850.");
  EXPECT_NEAR(g_nu.youngs_modulus, 2 * 1.3 * 8e10, 1e-3);
  EXPECT_NEAR(nu_of("MAT1,1,2.1+11,8.0769+10,0.3,7850.").youngs_modulus, 2.1e11, 0);  // consistent to 1e-5
  std::string only_e = kBar;
  only_e.replace(0, only_e.find('\n'), "MAT1,1,2.1+11,,,7850.");
  EXPECT_NE(read_error(only_e).find("MAT1 field 4 (G): blank: give two of E, G, NU"), std::string::npos);
  std::string bad_g = kBar;
  bad_g.replace(0, bad_g.find('\n'), "MAT1,1,2.1+11,7.+10,0.3,7850.");
  EXPECT_NE(read_error(bad_g).find("differs from E / (2 (1 + NU))"), std::string::npos);
}

TEST(NastranRigid, Rbe2AndRbe3Filled) {
  const std::string deck = kBar + "GRID,3,,1.,1.,0.\nGRID,4,,1.,-1.,0.\nRBE2,5,2,123,3,4\nRBE3,6,,2,123456,1.0,123,3,2.0\n,12,4\n";
  const ImportedMesh m = read_text(deck);
  ASSERT_EQ(m.model.rigid_links.size(), 1u);
  const RigidLink& r = m.model.rigid_links[0];
  EXPECT_EQ(r.independent, index_of(m, 2));
  EXPECT_EQ(r.dependent, (std::vector<int>{index_of(m, 3), index_of(m, 4)}));
  EXPECT_EQ(r.components, 0x7u);
  ASSERT_EQ(m.model.interpolation_links.size(), 1u);
  const InterpolationLink& l = m.model.interpolation_links[0];
  EXPECT_EQ(l.reference, index_of(m, 2));
  EXPECT_EQ(l.reference_components, 0x3Fu);
  EXPECT_EQ(l.nodes, (std::vector<int>{index_of(m, 3), index_of(m, 4)}));
  EXPECT_EQ(l.weights, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(l.node_components, (std::vector<ComponentMask>{0x7u, 0x3u}));
  EXPECT_NE(read_error(kBar + "RBE3,6,,2,123,1,123,1\n").find("RBE3 field 6 (WT1): '1' is not a real"), std::string::npos);
  EXPECT_NE(read_error(kBar + "RBE3,6,,2,123,1.,123,1\n,UM,1,123\n").find("RBE3 field 2 of continuation 1 (UM)"),
            std::string::npos);
}

TEST(NastranUnits, MmTonneSecondConverted) {
  // The same spring, mass and material in mm-t-s: N/mm -> 1e3 N/m, N mm/rad -> 1e-3 N m/rad,
  // t -> 1e3 kg, t mm^2 -> 1e-3 kg m^2, MPa -> 1e6 Pa, t/mm^3 -> 1e12 kg/m^3, mm -> 1e-3 m.
  const std::string deck =
      "MAT1,1,210000.,,0.3,7.85-9\nPBAR,1,1,100.,2000.,1000.,3000.\nGRID,1,,0.,0.,0.\nGRID,2,,1000.,0.,0.\n"
      "CBAR,1,1,1,2,0.,1.,0.\nCELAS2,2,5.,2,3\nCELAS2,3,7.,2,4\nCONM2,4,2,,0.002\n,1.,,2.,,,3.\n";
  const ImportedMesh m = read_text(deck, UnitSystem::MmTonneSecond);
  EXPECT_EQ(m.report.units, UnitSystem::MmTonneSecond);
  EXPECT_NEAR(m.model.nodes[1].x(), 1.0, 1e-15);
  EXPECT_NEAR(m.model.materials[0].youngs_modulus, 2.1e11, 1e-3);
  EXPECT_NEAR(m.model.materials[0].density, 7850.0, 1e-9);
  EXPECT_NEAR(m.model.beam_sections[0].area, 1e-4, 1e-19);
  EXPECT_NEAR(m.model.beam_sections[0].iz, 2e-9, 1e-24);
  EXPECT_NEAR(m.model.dof_springs[0].stiffness, 5e3, 1e-9);
  EXPECT_NEAR(m.model.dof_springs[1].stiffness, 7e-3, 1e-15);
  EXPECT_NEAR(m.model.point_masses[0].inertia(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(m.model.point_masses[0].inertia(3, 3), 1e-3, 1e-15);
}

TEST(NastranDeck, IncludeRelativeToTheIncludingFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("pdamp_nastran_include_" + std::to_string(::getpid()));
  fs::create_directories(dir / "parts" / "more");
  const auto write = [](const fs::path& p, const std::string& s) { std::ofstream(p) << s; };
  write(dir / "main.bdf", "SOL 103\nCEND\nBEGIN BULK\nINCLUDE 'parts/props.bdf'\nGRID,1,,0.,0.,0.\nENDDATA\nGRID,9,,bad\n");
  write(dir / "parts" / "props.bdf", "MAT1,1,2.1+11,,0.3,7850.\nPBAR,1,1,1.-4,2.-9,1.-9,3.-9\nINCLUDE 'more/\n  nodes.bdf'\n");
  write(dir / "parts" / "more" / "nodes.bdf", "GRID,2,,1.,0.,0.\nCBAR,1,1,1,2,0.,1.,0.\n");
  const ImportedMesh m = pdamp::fem::mesh::read_nastran_file((dir / "main.bdf").string(), UnitSystem::SI);
  EXPECT_EQ(m.model.num_nodes(), 2);  // GRID 9 after ENDDATA is not read
  EXPECT_EQ(m.model.beams.size(), 1u);
  // An error in an included file names that file and its line.
  write(dir / "parts" / "more" / "nodes.bdf", "GRID,2,,1.,0.,0.\nCBAR,1,1,1,3,0.,1.,0.\n");
  std::string e;
  try {
    pdamp::fem::mesh::read_nastran_file((dir / "main.bdf").string(), UnitSystem::SI);
  } catch (const pdamp::InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("parts/more/nodes.bdf:2: CBAR field 5 (GB): GRID 3 is not defined"), std::string::npos) << e;
  write(dir / "main.bdf", "INCLUDE 'nowhere.bdf'\n");
  try {
    pdamp::fem::mesh::read_nastran_file((dir / "main.bdf").string(), UnitSystem::SI);
  } catch (const pdamp::InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("main.bdf:1: INCLUDE 'nowhere.bdf': cannot read"), std::string::npos) << e;
  fs::remove_all(dir);
  // A deck given as text reads no file.
  EXPECT_EQ(read_error("INCLUDE 'x.bdf'\n").rfind("deck.bdf:1: INCLUDE 'x.bdf': not available for a deck read from text", 0), 0u);
}

TEST(NastranDeck, CardsNotReadAreListedOnce) {
  const ImportedMesh m = read_text(kBar + "FORCE,1,2,,1.,0.,0.,1.\nFORCE,1,2,,1.,0.,1.,0.\nEIGRL,1,,,5\nGIRD,3\n"
                                          "PARAM,COUPMASS,1\nGRID,50,,5.,5.,5.\n");
  EXPECT_EQ(m.report.ignored_counts.at("FORCE"), 2);
  EXPECT_EQ(m.report.ignored_counts.at("GIRD"), 1);
  int lines = 0;
  for (const std::string& w : m.report.warnings) {
    if (w.find("cards not read") != std::string::npos) {
      ++lines;
      EXPECT_NE(w.find("EIGRL 1, FORCE 2, GIRD 1, PARAM 1"), std::string::npos) << w;
    }
    if (w.find("GRID is on no element") != std::string::npos) EXPECT_NE(w.find("ids 50"), std::string::npos);
  }
  EXPECT_EQ(lines, 1);
  EXPECT_EQ(m.report.card_counts.at("GRID"), 3);
  EXPECT_EQ(m.model.node_sets.at("all").size(), 3u);
  EXPECT_NE(read_error(kBar + "PARAM,WTMASS,0.00259\n").find("PARAM field 3 (WTMASS): 0.00259"), std::string::npos);
}

}  // namespace
