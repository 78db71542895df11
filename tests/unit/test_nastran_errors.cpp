// Every malformed or unsupported input gives one InputError line naming the file, the line, the
// card (and the field where there is one), never a crash, a silent default or a partial model.
#include <gtest/gtest.h>

#include "unit/nastran_test_decks.hpp"

namespace {

using namespace pdamp::test;

// A valid small deck: a 10 mm steel square plate of one CQUAD4 (lines 1-7).
const std::string kPlate =
    "MAT1,1,2.1+11,,0.3,7850.\n"        // 1
    "PSHELL,2,1,0.001,1,,1\n"            // 2
    "GRID,1,,0.,0.,0.\n"                 // 3
    "GRID,2,,0.01,0.,0.\n"               // 4
    "GRID,3,,0.01,0.01,0.\n"             // 5
    "GRID,4,,0.,0.01,0.\n"               // 6
    "CQUAD4,10,2,1,2,3,4\n";             // 7

// The error of reading `deck` starts with `head` (file:line: CARD ...), holds `detail`, and is
// one line.
void expect_error(const std::string& deck, const std::string& head, const std::string& detail) {
  const std::string e = read_error(deck);
  EXPECT_EQ(e.rfind(head, 0), 0u) << "got: " << e;
  EXPECT_NE(e.find(detail), std::string::npos) << "got: " << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "got: " << e;
}

TEST(NastranErrors, TheValidDeckReads) { EXPECT_EQ(read_error(kPlate), ""); }

TEST(NastranErrors, UnsupportedCardsWhereTheyMatter) {
  expect_error(kPlate + "CQUAD8,11,2,1,2,3,4\n", "deck.bdf:8: CQUAD8: ", "not supported");
  expect_error(kPlate + "CTRIA6,11,2,1,2,3\n", "deck.bdf:8: CTRIA6: ", "not supported");
  expect_error(kPlate + "CHEXA,11,2,1,2,3,4\n", "deck.bdf:8: CHEXA: ", "solid elements");
  expect_error(kPlate + "MPC,1,1,3,1.,2,3,-1.\n", "deck.bdf:8: MPC: ", "multipoint constraints");
  // An unread property referenced by a read element.
  std::string pcomp = kPlate;
  pcomp.replace(pcomp.find("CQUAD4,10,2"), 11, "CQUAD4,10,5");
  expect_error(pcomp + "PCOMP,5,,,,,,,\n,1,0.001,0.\n", "deck.bdf:7: CQUAD4 field 3 (PID): ",
               "property 5 is a PCOMP (deck.bdf:8), which pdamp does not read");
  expect_error(kPlate + "CBAR,11,2,1,2,0.,0.,1.\n", "deck.bdf:8: CBAR field 3 (PID): ", "property 2 is a PSHELL");
}

TEST(NastranErrors, MissingPropertyAndMaterial) {
  std::string no_prop = kPlate;
  no_prop.replace(no_prop.find("CQUAD4,10,2"), 11, "CQUAD4,10,9");
  expect_error(no_prop, "deck.bdf:7: CQUAD4 field 3 (PID): ", "property 9 is not defined");
  std::string no_mat = kPlate;
  no_mat.replace(no_mat.find("PSHELL,2,1"), 10, "PSHELL,2,4");
  expect_error(no_mat, "deck.bdf:2: PSHELL field 3 (MID1): ", "material 4 is not defined");
  std::string mat8 = no_mat + "MAT8,4,1.+11,1.+10,0.3,5.+9\n";
  expect_error(mat8, "deck.bdf:2: PSHELL field 3 (MID1): ", "material 4 is a MAT8 (deck.bdf:8)");
  std::string no_rho = kPlate;
  no_rho.replace(0, no_rho.find('\n'), "MAT1,1,2.1+11,,0.3");
  expect_error(no_rho, "deck.bdf:1: MAT1 field 6 (RHO): ", "carries no mass but the PSHELL at deck.bdf:2 uses it");
  std::string other_mid2 = kPlate + "MAT1,3,7.+10,,0.33,2700.\n";
  other_mid2.replace(other_mid2.find("PSHELL,2,1,0.001,1"), 18, "PSHELL,2,1,0.001,3");
  expect_error(other_mid2, "deck.bdf:2: PSHELL field 5 (MID2): ", "differs from MID1 = 1");
}

TEST(NastranErrors, ZeroAreaAndZeroLength) {
  std::string flat = kPlate;
  flat.replace(flat.find("GRID,4,,0.,0.01,0."), 18, "GRID,4,,0.03,0.");
  flat.replace(flat.find("GRID,3,,0.01,0.01,0."), 20, "GRID,3,,0.02,0.");
  // Nodes 1 (0, 0), 2 (0.01, 0), 3 (0.02, 0), 4 (0.03, 0): all on one line.
  expect_error(flat, "deck.bdf:7: CQUAD4: ", "element 10 has zero area");
  expect_error(kPlate + "GRID,5,,0.,0.,0.\nCBAR,11,12,1,5,0.,0.,1.\nPBAR,12,1,1.-4,1.-9,1.-9,1.-9\n", "deck.bdf:9: CBAR: ",
               "element 11 has zero length");
  expect_error(kPlate + "CQUAD4,11,2,1,2,2,4\n", "deck.bdf:8: CQUAD4 field 6 (G3): ", "GRID 2 appears twice");
}

TEST(NastranErrors, NodeOnNoElement) {
  // A CONM2 on a node nothing holds would be a free-floating mass: an error. A bare GRID: a warning.
  expect_error(kPlate + "GRID,5,,1.,1.,1.\nCONM2,20,5,,1.\n", "deck.bdf:9: CONM2 field 3 (G): ",
               "GRID 5 is on no element, spring or rigid element");
  const auto m = read_text(kPlate + "GRID,5,,1.,1.,1.\n");
  bool warned = false;
  for (const std::string& w : m.report.warnings) warned = warned || w.find("(ids 5)") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(NastranErrors, MissingContinuation) {
  expect_error(kPlate + "CORD2R,1,0,0.,0.,0.,0.,0.,1.\n", "deck.bdf:8: CORD2R field 2 of continuation 1 (C1): ",
               "missing: the card needs continuation line 1");
  expect_error(kPlate + "CORD2R  1               0.      0.      0.      0.      0.      1.      +C1\n",
               "deck.bdf:8: CORD2R: field 10 holds the continuation mark '+C1'", "missing continuation");
}

TEST(NastranErrors, BadNumbers) {
  std::string bad_e = kPlate;
  bad_e.replace(0, bad_e.find('\n'), "MAT1,1,2.1E+,,0.3,7850.");
  expect_error(bad_e, "deck.bdf:1: MAT1 field 3 (E): ", "'2.1E+': bad exponent");
  expect_error(kPlate + "GRID,5,,1.-,0.,0.\n", "deck.bdf:8: GRID field 4 (X1): ", "bad exponent");
  expect_error(kPlate + "GRID,5,,1-3,0.,0.\n", "deck.bdf:8: GRID field 4 (X1): ", "decimal point");
  expect_error(kPlate + "GRID,5.0,,1.,0.,0.\n", "deck.bdf:8: GRID field 2 (ID): ", "'5.0' is not an integer");
  expect_error(kPlate + "GRID,-5,,1.,0.,0.\n", "deck.bdf:8: GRID field 2 (ID): ", "-5 (allowed: GRID id > 0");
  expect_error(kPlate + "SPC1,1,127,1\n", "deck.bdf:8: SPC1 field 3 (C): ", "'127' is not a component list");
}

TEST(NastranErrors, MissingNode) {
  expect_error(kPlate + "CQUAD4,11,2,1,2,3,99\n", "deck.bdf:8: CQUAD4 field 7 (G4): ", "GRID 99 is not defined");
  expect_error(kPlate + "SPC1,1,123,77\n", "deck.bdf:8: SPC1 field 4 (G): ", "GRID 77 is not defined");
  expect_error(kPlate + "RBE2,20,1,123,55\n", "deck.bdf:8: RBE2 field 5 (GM): ", "GRID 55 is not defined");
}

TEST(NastranErrors, DuplicateIds) {
  expect_error(kPlate + "GRID,2,,1.,1.,1.\n", "deck.bdf:8: GRID field 2 (ID): ",
               "GRID id 2 is already used by the GRID at deck.bdf:4");
  expect_error(kPlate + "CBAR,10,2,1,2,0.,0.,1.\n", "deck.bdf:8: CBAR field 2 (EID): ",
               "element id 10 is already used by the CQUAD4 at deck.bdf:7");
  expect_error(kPlate + "PBAR,2,1,1.-4,1.-9,1.-9,1.-9\n", "deck.bdf:8: PBAR field 2 (PID): ",
               "property id 2 is already used by the PSHELL at deck.bdf:2");
  expect_error(kPlate + "MAT1,1,2.1+11,,0.3,7850.\n", "deck.bdf:8: MAT1 field 2 (MID): ", "MAT1 id 1 is already used");
}

TEST(NastranErrors, RefusedOptions) {
  expect_error(kPlate + "SPC,1,1,3,0.5\n", "deck.bdf:8: SPC field 5 (D1): ", "enforced displacement");
  expect_error(kPlate + "CQUAD4,11,2,1,2,3,4,,0.5\n", "deck.bdf:8: CQUAD4 field 9 (ZOFFS): ", "shell offsets");
  expect_error(kPlate + "PBAR,3,1,1.-4,1.-9,1.-9,1.-9\nCBAR,11,3,1,3,0.,0.,1.,,\n,,,0.,0.,0.01\n",
               "deck.bdf:10: CBAR field 6 of continuation 1 (W3A): ", "end offsets");
  expect_error(kPlate + "PBAR,3,1,1.-4,1.-9,1.-9,1.-9\nCBAR,11,3,1,2,1.,0.,0.\n", "deck.bdf:9: CBAR field 6 (X1/G0): ",
               "parallel to the element axis");
  expect_error(kPlate + "PBAR,3,1,1.-4,1.-9,1.-9,1.-9\nCBAR,11,3,1,2\n", "deck.bdf:9: CBAR field 6 (X1/G0): ",
               "no BAROR gives a default");
  expect_error(kPlate + "CBAR,11,2,1,2,0,0,1\n", "deck.bdf:8: CBAR field 6 (X1/G0): ", "is an integer (a G0 node)");
  expect_error(kPlate + "GRID,5,,1.,1.,1.,,,2\n", "deck.bdf:8: GRID field 9 (SEID): ", "superelements");
  expect_error(kPlate + "PBAR,3,1,1.-4,0.,1.-9,1.-9\n", "deck.bdf:8: PBAR field 5 (I1): ", "is a CROD");
  std::string offsets = kPlate;
  offsets.replace(offsets.find("PSHELL,2,1,0.001,1,,1"), 21, "PSHELL,2,1,0.001,1,,1,,0.5");
  expect_error(offsets, "deck.bdf:2: PSHELL field 9 (NSM): ", "non-structural mass");
  std::string membrane = kPlate;
  membrane.replace(membrane.find("PSHELL,2,1,0.001,1,,1"), 21, "PSHELL,2,1,0.001");
  expect_error(membrane, "deck.bdf:2: PSHELL field 5 (MID2): ", "membrane-only");
  expect_error(kPlate + "PARAM,WTMASS,0.00259\n", "deck.bdf:8: PARAM field 3 (WTMASS): ", "not supported");
  expect_error("SOL 103\nCEND\nGRID,1,,0.,0.,0.\n", "deck.bdf:2: CEND", "no BEGIN BULK");
  expect_error("SOL 103\nCEND\nSPC = 1\nSUBCASE 2\nSPC = 2\nBEGIN BULK\n" + kPlate, "deck.bdf:5: case control SPC = 2",
               "a second constraint set");
  expect_error("CEND\nSPC = 3\nBEGIN BULK\n" + kPlate, "deck.bdf:2: case control SPC = 3", "no SPC, SPC1 or SPCADD set 3");
}

}  // namespace
