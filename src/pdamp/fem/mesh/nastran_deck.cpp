#include "pdamp/fem/mesh/nastran_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pdamp/core/error.hpp"

namespace pdamp::fem::mesh::nastran {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxIncludeDepth = 16;

char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

std::string upper_trimmed(std::string_view s) {
  const std::size_t dollar = s.find('$');
  if (dollar != std::string_view::npos) s = s.substr(0, dollar);
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  std::string out;
  out.reserve(e - b);
  for (std::size_t i = b; i < e; ++i) out.push_back(upper(s[i]));
  return out;
}

bool starts_with_ci(std::string_view s, std::string_view word) {
  if (s.size() < word.size()) return false;
  for (std::size_t i = 0; i < word.size(); ++i)
    if (upper(s[i]) != word[i]) return false;
  return true;
}

bool read_whole_file(const fs::path& path, std::string& out) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = std::move(ss).str();
  return !in.bad();
}

// Cards pdamp cannot model: refused at the card, with the reason.
const char* refusal(const std::string& name) {
  static const std::map<std::string, const char*> kRefused = {
      {"CQUAD8", "eight-node quadrilateral shells are not supported (allowed shells: CQUAD4, CTRIA3; mesh with linear elements)"},
      {"CTRIA6", "six-node triangular shells are not supported (allowed shells: CQUAD4, CTRIA3; mesh with linear elements)"},
      {"CQUADR", "CQUADR shells are not supported (allowed shells: CQUAD4, CTRIA3)"},
      {"CTRIAR", "CTRIAR shells are not supported (allowed shells: CQUAD4, CTRIA3)"},
      {"CQUAD", "nine-node CQUAD shells are not supported (allowed shells: CQUAD4, CTRIA3)"},
      {"CSHEAR", "shear panels are not supported (allowed shells: CQUAD4, CTRIA3)"},
      {"CHEXA", "solid elements are not supported (pdamp models shells, beams, rods, springs and masses)"},
      {"CTETRA", "solid elements are not supported (pdamp models shells, beams, rods, springs and masses)"},
      {"CPENTA", "solid elements are not supported (pdamp models shells, beams, rods, springs and masses)"},
      {"CPYRAM", "solid elements are not supported (pdamp models shells, beams, rods, springs and masses)"},
      {"CQUADX", "axisymmetric elements are not supported"},
      {"CTRIAX", "axisymmetric elements are not supported"},
      {"CTRIAX6", "axisymmetric elements are not supported"},
      {"CPLSTN3", "plane-strain elements are not supported"},
      {"CPLSTN4", "plane-strain elements are not supported"},
      {"CPLSTS3", "plane-stress elements are not supported"},
      {"CPLSTS4", "plane-stress elements are not supported"},
      {"CTUBE", "CTUBE is not supported (allowed: CROD with PROD, or CBAR with PBARL TUBE)"},
      {"CBEND", "curved beams are not supported (allowed: CBAR, CBEAM)"},
      {"CBUSH", "bush elements are not supported (allowed springs: CELAS1, CELAS2)"},
      {"CBUSH1D", "bush elements are not supported (allowed springs: CELAS1, CELAS2)"},
      {"CGAP", "gap elements are not supported"},
      {"CWELD", "connector elements are not supported (allowed: RBE2, RBE3)"},
      {"CFAST", "connector elements are not supported (allowed: RBE2, RBE3)"},
      {"CSEAM", "connector elements are not supported (allowed: RBE2, RBE3)"},
      {"CELAS3", "scalar-point springs are not supported (allowed springs: CELAS1, CELAS2 on GRIDs)"},
      {"CELAS4", "scalar-point springs are not supported (allowed springs: CELAS1, CELAS2 on GRIDs)"},
      {"CMASS1", "scalar masses are not supported (allowed masses: CONM2)"},
      {"CMASS2", "scalar masses are not supported (allowed masses: CONM2)"},
      {"CMASS3", "scalar masses are not supported (allowed masses: CONM2)"},
      {"CMASS4", "scalar masses are not supported (allowed masses: CONM2)"},
      {"CONM1", "6 x 6 mass matrices are not supported (allowed masses: CONM2)"},
      {"RBAR", "RBAR is not supported (allowed rigid elements: RBE2, RBE3)"},
      {"RBAR1", "RBAR1 is not supported (allowed rigid elements: RBE2, RBE3)"},
      {"RBE1", "RBE1 is not supported (allowed rigid elements: RBE2, RBE3)"},
      {"RROD", "RROD is not supported (allowed rigid elements: RBE2, RBE3)"},
      {"RTRPLT", "RTRPLT is not supported (allowed rigid elements: RBE2, RBE3)"},
      {"RSPLINE", "RSPLINE is not supported (allowed rigid elements: RBE2, RBE3)"},
      {"RSSCON", "RSSCON is not supported (allowed rigid elements: RBE2, RBE3)"},
      {"MPC", "multipoint constraints are not supported (allowed: SPC, SPC1, RBE2, RBE3)"},
      {"MPCADD", "multipoint constraints are not supported (allowed: SPC, SPC1, RBE2, RBE3)"},
      {"GENEL", "general elements are not supported"},
  };
  const auto it = kRefused.find(name);
  return it == kRefused.end() ? nullptr : it->second;
}

bool is_ignored_property(const std::string& n) {
  static const char* const kProps[] = {"PCOMP",   "PCOMPG", "PSOLID", "PBEAML", "PBUSH",   "PBUSH1D", "PSHEAR",
                                       "PTUBE",   "PDAMP",  "PMASS",  "PVISC",  "PGAP",    "PBEND",   "PLPLANE",
                                       "PPLANE",  "PBRSECT", "PBMSECT", "PBCOMP", "PWELD", "PFAST",   "PSHLN1",
                                       "PSHLN2",  "PLSOLID", "PELAST", "PBEAM3", "PSHEAR"};
  return std::find(std::begin(kProps), std::end(kProps), n) != std::end(kProps);
}

class DeckReader {
 public:
  Deck deck;

  void read_main(std::string_view text, const std::string& name, const fs::path* dir);

 private:
  void read_bulk(std::string_view text, int file, int first_line, const fs::path* dir, int depth);
  void include(const Card& card, int file, const fs::path* dir, int depth);
  void add(const CardView& c);
  void add_ignored(const CardView& c);
  void control(std::string_view text, int file);
  void check_wtmass(const CardView& c);
  void unique(std::unordered_map<long long, Origin>& ids, long long id, const CardView& c, int k, const char* field,
              const char* what, const char* card);

  bool ended_ = false;
  std::unordered_map<long long, Origin> grid_ids_, element_ids_, property_ids_, material_ids_, coord_ids_;
};

void DeckReader::unique(std::unordered_map<long long, Origin>& ids, long long id, const CardView& c, int k,
                        const char* field, const char* what, const char* card) {
  const auto [it, inserted] = ids.try_emplace(id, c.origin(card));
  if (!inserted)
    c.fail(k, field,
           fmt::format("{} {} is already used by the {} at {}:{} (allowed: unique {}s)", what, id, it->second.card,
                       deck.file(it->second), it->second.line, what));
}

void DeckReader::check_wtmass(const CardView& c) {
  if (c.word(0) != "WTMASS") return;
  const double w = c.real(1, "V1", "a real");
  if (w != 1.0)
    c.fail(1, "WTMASS",
           fmt::format("{:g}: masses scaled by WTMASS are not supported (allowed: 1.0, with masses and densities in the "
                       "deck's mass unit: kg for SI, t for mm-t-s)",
                       w));
}

void DeckReader::add_ignored(const CardView& c) {
  const std::string& n = c.card().name;
  ++deck.ignored_counts[n];
  if (n == "PARAM") check_wtmass(c);
  long long id = 0;
  if (!parse_integer(c.text(0), id)) return;
  if (is_ignored_property(n)) deck.ignored_properties.try_emplace(id, IgnoredCard{n, c.origin("")});
  else if (n.rfind("MAT", 0) == 0) deck.ignored_materials.try_emplace(id, IgnoredCard{n, c.origin("")});
  else if (n.rfind("CORD", 0) == 0) deck.ignored_coords.try_emplace(id, IgnoredCard{n, c.origin("")});
}

void DeckReader::add(const CardView& c) {
  const std::string& n = c.card().name;
  const auto count = [&] { ++deck.read_counts[n]; };
  if (n == "GRID") {
    GridRec g = parse_grid(c);
    unique(grid_ids_, g.id, c, 0, "ID", "GRID id", "GRID");
    deck.grids.push_back(g);
  } else if (n == "CQUAD4" || n == "CTRIA3") {
    const bool quad = n == "CQUAD4";
    ShellRec e = parse_shell(c, quad ? 4 : 3, quad ? "CQUAD4" : "CTRIA3");
    unique(element_ids_, e.eid, c, 0, "EID", "element id", e.at.card);
    deck.shells.push_back(e);
  } else if (n == "CBAR" || n == "CBEAM") {
    const bool beam = n == "CBEAM";
    BarRec e = parse_bar(c, beam, beam ? "CBEAM" : "CBAR");
    unique(element_ids_, e.eid, c, 0, "EID", "element id", e.at.card);
    deck.bars.push_back(e);
  } else if (n == "CROD" || n == "CONROD") {
    RodRec e = n == "CROD" ? parse_rod(c) : parse_conrod(c);
    unique(element_ids_, e.eid, c, 0, "EID", "element id", e.at.card);
    deck.rods.push_back(e);
  } else if (n == "CELAS1" || n == "CELAS2") {
    const bool inline_k = n == "CELAS2";
    ElasRec e = parse_celas(c, inline_k, inline_k ? "CELAS2" : "CELAS1");
    unique(element_ids_, e.eid, c, 0, "EID", "element id", e.at.card);
    deck.springs.push_back(e);
  } else if (n == "CONM2") {
    Conm2Rec m = parse_conm2(c);
    unique(element_ids_, m.eid, c, 0, "EID", "element id", "CONM2");
    deck.masses.push_back(m);
  } else if (n == "RBE2") {
    Rbe2Rec r = parse_rbe2(c);
    unique(element_ids_, r.eid, c, 0, "EID", "element id", "RBE2");
    deck.rbe2.push_back(std::move(r));
  } else if (n == "RBE3") {
    Rbe3Rec r = parse_rbe3(c);
    unique(element_ids_, r.eid, c, 0, "EID", "element id", "RBE3");
    deck.rbe3.push_back(std::move(r));
  } else if (n == "PSHELL") {
    PshellRec p = parse_pshell(c);
    unique(property_ids_, p.pid, c, 0, "PID", "property id", "PSHELL");
    deck.pshells.push_back(p);
  } else if (n == "PBAR" || n == "PBARL" || n == "PBEAM" || n == "PROD") {
    LinePropRec p = n == "PBAR" ? parse_pbar(c) : n == "PBARL" ? parse_pbarl(c) : n == "PBEAM" ? parse_pbeam(c) : parse_prod(c);
    unique(property_ids_, p.pid, c, 0, "PID", "property id", p.at.card);
    deck.line_props.push_back(std::move(p));
  } else if (n == "PELAS") {
    const std::vector<PelasRec> ps = parse_pelas(c);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      unique(property_ids_, ps[i].pid, c, static_cast<int>(4 * i), "PID", "property id", "PELAS");
      deck.pelas.push_back(ps[i]);
    }
  } else if (n == "MAT1") {
    Mat1Rec m = parse_mat1(c);
    unique(material_ids_, m.mid, c, 0, "MID", "MAT1 id", "MAT1");
    deck.mat1.push_back(m);
  } else if (n == "SPC" || n == "SPC1") {
    const std::vector<SpcRec> s = n == "SPC" ? parse_spc(c) : parse_spc1(c);
    deck.spcs.insert(deck.spcs.end(), s.begin(), s.end());
  } else if (n == "SPCADD") {
    deck.spcadds.push_back(parse_spcadd(c));
  } else if (n == "CORD2R" || n == "CORD2C" || n == "CORD2S") {
    const char type = n[5];
    CordRec s = parse_cord2(c, type, type == 'R' ? "CORD2R" : type == 'C' ? "CORD2C" : "CORD2S");
    unique(coord_ids_, s.id, c, 0, "CID", "coordinate system id", s.at.card);
    deck.cords.push_back(s);
  } else if (n == "GRDSET") {
    if (deck.grdset.present)
      c.fail_card(fmt::format("a second GRDSET (the first at {}:{}; allowed: one)", deck.file(deck.grdset.at), deck.grdset.at.line));
    deck.grdset = parse_grdset(c);
  } else if (n == "BAROR" || n == "BEAMOR") {
    OrientRec& o = n == "BAROR" ? deck.baror : deck.beamor;
    if (o.present) c.fail_card(fmt::format("a second {} (the first at {}:{}; allowed: one)", n, deck.file(o.at), o.at.line));
    o = parse_orient(c, n == "BAROR" ? "BAROR" : "BEAMOR");
  } else {
    if (const char* why = refusal(n)) c.fail_card(why);
    add_ignored(c);
    return;
  }
  count();
}

void DeckReader::include(const Card& card, int file, const fs::path* dir, int depth) {
  const std::string& from = deck.files[static_cast<std::size_t>(file)];
  if (dir == nullptr)
    throw InputError(fmt::format("{}:{}: INCLUDE '{}': not available for a deck read from text (read the deck from its "
                                 "file, so that included files are found next to it)",
                                 from, card.line, card.text));
  if (depth >= kMaxIncludeDepth)
    throw InputError(fmt::format("{}:{}: INCLUDE '{}': more than {} nested levels (an INCLUDE cycle?)", from, card.line,
                                 card.text, kMaxIncludeDepth));
  fs::path p(card.text);
  if (p.is_relative()) p = *dir / p;
  std::string text;
  if (!read_whole_file(p, text))
    throw InputError(fmt::format("{}:{}: INCLUDE '{}': cannot read {}", from, card.line, card.text, p.string()));
  deck.files.push_back(p.lexically_normal().string());
  const int index = static_cast<int>(deck.files.size()) - 1;
  const fs::path sub_dir = p.parent_path();
  read_bulk(text, index, 1, &sub_dir, depth + 1);
}

void DeckReader::read_bulk(std::string_view text, int file, int first_line, const fs::path* dir, int depth) {
  CardSplitter split(text, deck.files[static_cast<std::size_t>(file)], first_line);
  Card card;
  while (!ended_ && split.next(card)) {
    if (card.name == "ENDDATA") {
      ended_ = true;
      break;
    }
    if (card.name == "INCLUDE") {
      include(card, file, dir, depth);
      continue;
    }
    add(CardView(card, deck.files[static_cast<std::size_t>(file)], file));
  }
}

// Executive and case control: only `SPC = n` and PARAM, WTMASS matter.
void DeckReader::control(std::string_view text, int file) {
  const std::string& name = deck.files[static_cast<std::size_t>(file)];
  bool case_control = false;
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view raw = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++number;
    const std::string line = upper_trimmed(raw);
    if (line.rfind("CEND", 0) == 0) {
      case_control = true;
      continue;
    }
    if (line.rfind("PARAM", 0) == 0 && line.find("WTMASS") != std::string::npos) {
      Card card;
      std::string_view statement = raw;
      while (!statement.empty() && (statement[0] == ' ' || statement[0] == '\t')) statement.remove_prefix(1);
      CardSplitter split(statement, name, number);
      if (split.next(card)) check_wtmass(CardView(card, name, file));
      continue;
    }
    if (!case_control || line.rfind("SPC", 0) != 0) continue;
    std::size_t i = 3;
    while (i < line.size() && line[i] == ' ') ++i;
    if (i >= line.size() || line[i] != '=') continue;  // SPCFORCES and the like
    ++i;
    while (i < line.size() && line[i] == ' ') ++i;
    long long sid = 0;
    if (!parse_integer(std::string_view(line).substr(i), sid) || sid <= 0)
      throw InputError(fmt::format("{}:{}: case control '{}': allowed: SPC = <set id > 0>", name, number, line));
    if (deck.spc_selected != 0 && deck.spc_selected != sid)
      throw InputError(fmt::format("{}:{}: case control SPC = {}: a second constraint set (SPC = {} at line {}); pdamp "
                                   "applies one set to the whole model (allowed: one SPC set for all subcases)",
                                   name, number, sid, deck.spc_selected, deck.spc_selected_line));
    deck.spc_selected = sid;
    deck.spc_selected_line = number;
  }
  deck.has_case_control = case_control;
}

void DeckReader::read_main(std::string_view text, const std::string& name, const fs::path* dir) {
  deck.files.push_back(name);
  // Find BEGIN BULK; before it, executive and case control.
  std::size_t pos = 0;
  int number = 0;
  int cend_line = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::size_t next = nl == std::string_view::npos ? text.size() : nl + 1;
    ++number;
    std::size_t b = pos;
    while (b < next && (text[b] == ' ' || text[b] == '\t')) ++b;
    const std::string_view from_b = text.substr(b, next - b);
    if (starts_with_ci(from_b, "CEND") && cend_line == 0) cend_line = number;
    if (starts_with_ci(from_b, "BEGIN")) {
      const std::string line = upper_trimmed(text.substr(pos, next - pos));
      std::string_view rest = std::string_view(line).substr(5);
      while (!rest.empty() && rest[0] == ' ') rest.remove_prefix(1);
      if (rest.rfind("BULK", 0) != 0)
        throw InputError(fmt::format("{}:{}: '{}': not supported (allowed: BEGIN BULK; superelement and auxiliary "
                                     "model sections are not read)",
                                     name, number, line));
      control(text.substr(0, pos), 0);
      read_bulk(text.substr(next), 0, number + 1, dir, 0);
      return;
    }
    pos = next;
  }
  if (cend_line != 0)
    throw InputError(fmt::format("{}:{}: CEND (end of executive control) but no BEGIN BULK follows (allowed: a full deck "
                                 "with BEGIN BULK, or bulk data alone)",
                                 name, cend_line));
  read_bulk(text, 0, 1, dir, 0);
}

}  // namespace

Deck read_deck_file(const std::string& path) {
  std::string text;
  if (!read_whole_file(path, text)) throw InputError(fmt::format("{}: cannot read the file", path));
  DeckReader r;
  const fs::path dir = fs::path(path).parent_path();
  r.read_main(text, path, &dir);
  return std::move(r.deck);
}

Deck read_deck_text(std::string_view text, const std::string& name) {
  DeckReader r;
  r.read_main(text, name, nullptr);
  return std::move(r.deck);
}

}  // namespace pdamp::fem::mesh::nastran
