#pragma once
// Nastran input file -> the records of its bulk data (nastran_cards.hpp), with the files it
// includes, the cards it does not read counted, and the case control's constraint-set choice.
//
// Deck layout: executive control (up to CEND) and case control (up to BEGIN BULK) are skipped,
// except for the case control's `SPC = n` (the constraint set the analysis uses) and a
// `PARAM, WTMASS` anywhere. A file without BEGIN BULK is bulk data from its first line (what
// pre-processors write as a .bdf to be included). ENDDATA ends the reading; what follows it is
// ignored, as Nastran does.
// INCLUDE 'file': read in place, the path relative to the directory of the file holding the
// INCLUDE (absolute paths as they are), up to 16 levels deep. Text read with read_text() has no
// directory: an INCLUDE there is refused (InputError), so that a deck given as text never reads
// files.
// Cards: those with a parser in nastran_cards.hpp are read; elements, constraints and masses
// pdamp cannot model (CQUAD8, CTRIA6, solids, CBUSH, MPC, RBAR, CMASS, CONM1, ...) are refused
// at the card; anything else (loads, analysis requests, PARAMs, other properties and materials
// not referenced by a read element) is counted in `ignored_counts` and listed once in a warning.
// A reference to an ignored property, material or coordinate system is refused where it is made
// ("property 7 is a PCOMP (file:line), which pdamp does not read").
// Ids must be unique per kind (nodes, elements of all kinds, properties of all kinds, MAT1,
// coordinate systems); a duplicate is refused naming both places.
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "pdamp/fem/mesh/nastran_cards.hpp"

namespace pdamp::fem::mesh::nastran {

struct IgnoredCard {
  std::string card;
  Origin at;
};

struct Deck {
  std::vector<std::string> files;  // as named to the user (the main file as given)
  std::vector<GridRec> grids;
  GrdsetRec grdset;
  std::vector<CordRec> cords;
  std::vector<ShellRec> shells;  // CQUAD4 and CTRIA3, in file order
  std::vector<BarRec> bars;      // CBAR and CBEAM
  OrientRec baror, beamor;
  std::vector<RodRec> rods;      // CROD and CONROD
  std::vector<ElasRec> springs;  // CELAS1 and CELAS2
  std::vector<Conm2Rec> masses;
  std::vector<PshellRec> pshells;
  std::vector<LinePropRec> line_props;  // PBAR, PBARL, PBEAM, PROD
  std::vector<PelasRec> pelas;
  std::vector<Mat1Rec> mat1;
  std::vector<SpcRec> spcs;
  std::vector<SpcAddRec> spcadds;
  std::vector<Rbe2Rec> rbe2;
  std::vector<Rbe3Rec> rbe3;

  std::map<std::string, int> read_counts;
  std::map<std::string, int> ignored_counts;
  std::unordered_map<long long, IgnoredCard> ignored_properties, ignored_materials, ignored_coords;

  // Case control `SPC = n` (0: none given), and where.
  long long spc_selected = 0;
  int spc_selected_line = 0;
  bool has_case_control = false;

  const std::string& file(const Origin& o) const { return files[static_cast<std::size_t>(o.file)]; }
};

// Reads a deck from a file (INCLUDE resolved) or from text (INCLUDE refused).
Deck read_deck_file(const std::string& path);
Deck read_deck_text(std::string_view text, const std::string& name);

}  // namespace pdamp::fem::mesh::nastran
