// One deck with every card the Nastran reader handles, written in small-field, large-field and
// free-field format (and with the formats mixed card by card, explicit and implicit
// continuations alternating): all must give exactly the same model, since the format is only
// layout. A deck read the same way twice gives the same model too (no hidden state).
#include <gtest/gtest.h>

#include "unit/nastran_test_decks.hpp"

namespace {

using namespace pdamp::test;
using pdamp::fem::mesh::ImportedMesh;

std::vector<TestCard> every_card() {
  std::vector<TestCard> c = {
      {"MAT1", {"1", "210000.", "", "0.3", "7.85-9"}},
      {"PSHELL", {"1", "1", "2.0", "1", "", "1"}},
      {"PBAR", {"2", "1", "10.0", "8.0", "6.0", "5.0"}},
      {"PBARL", {"3", "1", "", "BAR", "", "", "", "", "2.0", "4.0"}},
      {"PBEAM", {"4", "1", "12.0", "9.0", "7.0", "", "6.0"}},
      {"PROD", {"5", "1", "3.0", "1.5"}},
      {"PELAS", {"6", "1000.0", "", "", "7", "20.0"}},
      {"CORD2R", {"10", "0", "100.", "0.", "0.", "100.", "0.", "1.", "101.", "1.", "0."}},
      {"CORD2C", {"11", "10", "0.", "0.", "0.", "0.", "0.", "1.", "1.", "0.", "0."}},
  };
  // A 4 x 3 node plate (ids 1..12, 10 mm spacing), quads and triangles.
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i)
      c.push_back({"GRID", {std::to_string(4 * j + i + 1), "", std::to_string(10 * i) + ".", std::to_string(10 * j) + ".",
                            "0.", j == 0 && i == 2 ? "10" : ""}});
  const auto id = [](int i, int j) { return std::to_string(4 * j + i + 1); };
  int eid = 1;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      if (i == 1)
        for (auto tri : {std::vector<std::string>{id(i, j), id(i + 1, j), id(i + 1, j + 1)},
                         std::vector<std::string>{id(i, j), id(i + 1, j + 1), id(i, j + 1)}})
          c.push_back({"CTRIA3", {std::to_string(eid++), "1", tri[0], tri[1], tri[2]}});
      else
        c.push_back({"CQUAD4", {std::to_string(eid++), "1", id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  // Beam nodes in frames: 20, 21 in CORD2R 10, 22 in CORD2C 11 (chained on 10), G0 node 23.
  c.push_back({"GRID", {"20", "10", "0.", "0.", "0."}});
  c.push_back({"GRID", {"21", "10", "10.", "0.", "0."}});
  c.push_back({"GRID", {"22", "11", "20.", "30.", "5."}});
  c.push_back({"GRID", {"23", "", "110.", "0.", "50."}});
  c.push_back({"CBAR", {"101", "2", "20", "21", "0.", "0.", "1."}});
  c.push_back({"CBEAM", {"102", "4", "21", "22", "23"}});
  c.push_back({"CBAR", {"103", "3", "4", "20", "0.", "0.", "1.", "", "", "", "0.", "0.", "0."}});
  c.push_back({"CROD", {"104", "5", "8", "20"}});
  c.push_back({"CELAS1", {"201", "6", "12", "3"}});
  c.push_back({"CELAS2", {"202", "500.", "9", "1", "10", "1"}});
  c.push_back({"CELAS1", {"203", "7", "22", "4", "", ""}});
  c.push_back({"CONM2", {"301", "22", "0", "0.01", "1.0", "0.", "0.", "", "1.0", "0.1", "2.0", "0.", "0.", "3.0"}});
  c.push_back({"SPC", {"1", "1", "123456", "", "2", "123456"}});
  c.push_back({"SPC1", {"1", "123456", "5", "THRU", "9"}});
  c.push_back({"SPC1", {"2", "3", "3"}});
  c.push_back({"RBE2", {"401", "12", "123456", "11"}});
  c.push_back({"RBE3", {"402", "", "8", "123", "1.0", "123", "7", "6", "2.5", "123", "10"}});
  c.push_back({"EIGRL", {"1", "", "", "10"}});
  return c;
}

TEST(NastranFormats, SmallLargeFreeAndMixedReadIdentically) {
  const std::vector<TestCard> cards = every_card();
  const ImportedMesh small = read_text(write_deck(cards, DeckFormat::Small));
  // The deck is not trivial: everything is there.
  EXPECT_EQ(small.model.num_nodes(), 16);
  EXPECT_EQ(small.model.shells.size(), 4u);
  EXPECT_EQ(small.model.triangles.size(), 4u);
  EXPECT_EQ(small.model.beams.size(), 4u);
  EXPECT_EQ(small.model.dof_springs.size(), 3u);
  EXPECT_EQ(small.model.point_masses.size(), 1u);
  EXPECT_EQ(small.model.rigid_links.size(), 1u);
  EXPECT_EQ(small.model.interpolation_links.size(), 1u);
  EXPECT_EQ(small.model.node_sets.at("spc1"), (std::vector<int>{0, 1, 4, 5, 6, 7, 8}));
  EXPECT_EQ(small.report.ignored_counts.at("EIGRL"), 1);
  for (DeckFormat f : {DeckFormat::Large, DeckFormat::Free, DeckFormat::Mixed}) {
    SCOPED_TRACE(static_cast<int>(f));
    const std::string text = write_deck(cards, f);
    const ImportedMesh other = read_text(text);
    expect_same_model(small.model, other.model);
    EXPECT_EQ(small.report.card_counts, other.report.card_counts);
    EXPECT_EQ(small.report.warnings, other.report.warnings);
  }
  expect_same_model(small.model, read_text(write_deck(cards, DeckFormat::Small)).model);
}

TEST(NastranFormats, CaseControlAndExecutiveAreSkipped) {
  // The same bulk data behind executive and case control gives the same model; with SPC = 2 the
  // case control selects set 2 alone (set 1's nodes are free, both sets are still node sets).
  const std::vector<TestCard> cards = every_card();
  const ImportedMesh bare = read_text(write_deck(cards, DeckFormat::Small));
  const ImportedMesh full = read_text(write_deck(
      cards, DeckFormat::Small, "ID PLATE\nSOL 103\nCEND\nTITLE = TEST\nSPCFORCES = ALL\nSUBCASE 1\n  SPC = 2\nBEGIN BULK\n"));
  EXPECT_EQ(bare.model.nodes, full.model.nodes);
  EXPECT_EQ(bare.model.node_sets, full.model.node_sets);
  EXPECT_TRUE(bare.model.fixed[0]);   // GRID 1: SPC set 1
  EXPECT_FALSE(full.model.fixed[0]);  // only set 2 applied
  EXPECT_TRUE(full.model.fixed[6 * 2 + 2]);  // GRID 3, component 3 (its CD frame's z is global z)
  // Bulk data without case control applies every set, and says so.
  bool said = false;
  for (const auto& w : bare.report.warnings) said = said || w.find("SPC sets 1, 2 are all applied") != std::string::npos;
  EXPECT_TRUE(said);
}

}  // namespace
