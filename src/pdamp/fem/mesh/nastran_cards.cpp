#include "pdamp/fem/mesh/nastran_cards.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "pdamp/core/error.hpp"

namespace pdamp::fem::mesh::nastran {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Refuses anything past data field `last` (a card longer than it can be).
void no_fields_after(const CardView& c, int last) {
  const int n = c.used();
  if (n > last + 1) c.fail(n - 1, "-", fmt::format("'{}': the card has no field here", c.text(n - 1)));
}

// A required section value > 0, with a hint in the error.
double positive(const CardView& c, int k, const char* name, std::string_view hint = {}) {
  if (c.blank(k)) c.fail(k, name, fmt::format("blank (allowed: a real > 0{})", hint));
  const double v = c.real(k, name, "a real > 0");
  if (!(v > 0)) c.fail(k, name, fmt::format("{:g} (allowed: > 0{})", v, hint));
  return v;
}

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

// X1/G0 X2 X3 OFFT of CBAR, CBEAM, BAROR and BEAMOR (data fields 4..7).
void parse_orientation(const CardView& c, Orientation& how, Vector3& v, Ref& g0, bool& basic, bool& offt_blank,
                       bool offt_may_be_real) {
  const FieldKind k1 = c.kind(4);
  if (k1 == FieldKind::Blank) {
    if (!c.blank(5) || !c.blank(6))
      c.fail(4, "X1/G0", "blank while X2 or X3 is given (allowed: X1 X2 X3 as reals, or G0 alone)");
    how = Orientation::Default;
  } else if (k1 == FieldKind::Integer) {
    if (!c.blank(5) || !c.blank(6))
      c.fail(4, "X1/G0",
             fmt::format("'{}' is an integer (a G0 node) while X2 or X3 is given (allowed: the vector X1 X2 X3 as "
                         "reals, e.g. 0. 0. 1., or a G0 node alone)",
                         c.text(4)));
    how = Orientation::Node;
    g0 = c.ref(4, "G0", "GRID id");
  } else {
    how = Orientation::Vector;
    v = Vector3(c.real(4, "X1", "a real"), c.real_or(5, "X2", 0.0, "a real"), c.real_or(6, "X3", 0.0, "a real"));
    if (!(v.norm() > 0)) c.fail(4, "X1", "the orientation vector is zero (allowed: a vector not parallel to the element)");
  }
  offt_blank = c.blank(7);
  basic = false;
  if (!offt_blank) {
    if (offt_may_be_real && c.kind(7) == FieldKind::Real) {  // CBEAM: BIT (p-elements), no effect here
      offt_blank = true;
      return;
    }
    const std::string offt = c.word(7);
    static const char* const kAllowed[] = {"GGG", "BGG", "GGO", "BGO", "GOG", "BOG", "GOO", "BOO"};
    if (std::find(std::begin(kAllowed), std::end(kAllowed), offt) == std::end(kAllowed))
      c.fail(7, "OFFT", fmt::format("'{}' (allowed: GGG, BGG, GGO, BGO, GOG, BOG, GOO, BOO)", c.text(7)));
    basic = offt[0] == 'B';
  }
}

}  // namespace

GridRec parse_grid(const CardView& c) {
  GridRec g;
  g.id = c.ref(0, "ID", "GRID id").id;
  g.cp_blank = c.blank(1);
  g.cp = {c.integer_or(1, "CP", 0, "a coordinate system id >= 0"), 1, c.line(1)};
  if (g.cp.id < 0) c.fail(1, "CP", fmt::format("{} (allowed: a coordinate system id >= 0)", g.cp.id));
  g.x = Vector3(c.real_or(2, "X1", 0.0, "a real"), c.real_or(3, "X2", 0.0, "a real"), c.real_or(4, "X3", 0.0, "a real"));
  g.cd_blank = c.blank(5);
  if (!c.blank(5)) {
    const long long cd = c.integer(5, "CD", "a coordinate system id >= 0");
    if (cd == -1) c.fail(5, "CD", "-1 (a fluid grid point): not supported (allowed: a coordinate system id >= 0)");
    g.cd = cd == 0 ? Ref{0, 5, c.line(5)} : c.ref(5, "CD", "coordinate system id");
  }
  g.ps_blank = c.blank(6);
  g.ps = c.components(6, "PS", true);
  if (!c.blank(7) && c.integer(7, "SEID", "0") != 0)
    c.fail(7, "SEID", fmt::format("{}: superelements are not supported (allowed: 0 or blank)", c.text(7)));
  no_fields_after(c, 7);
  g.at = c.origin("GRID");
  return g;
}

GrdsetRec parse_grdset(const CardView& c) {
  GrdsetRec g;
  g.present = true;
  for (int k : {0, 2, 3, 4}) c.require_blank(k, "-", "GRDSET sets CP, CD, PS and SEID only");
  g.cp = {c.integer_or(1, "CP", 0, "a coordinate system id >= 0"), 1, c.line(1)};
  g.cd = {c.integer_or(5, "CD", 0, "a coordinate system id >= 0"), 5, c.line(5)};
  if (g.cp.id < 0 || g.cd.id < 0) c.fail(g.cp.id < 0 ? 1 : 5, g.cp.id < 0 ? "CP" : "CD", "negative (allowed: >= 0)");
  g.ps = c.components(6, "PS", true);
  if (!c.blank(7) && c.integer(7, "SEID", "0") != 0)
    c.fail(7, "SEID", "superelements are not supported (allowed: 0 or blank)");
  g.at = c.origin("GRDSET");
  return g;
}

CordRec parse_cord2(const CardView& c, char type, const char* name) {
  CordRec s;
  s.type = type;
  s.id = c.ref(0, "CID", "coordinate system id").id;
  s.rid = {c.integer_or(1, "RID", 0, "a coordinate system id >= 0"), 1, c.line(1)};
  if (s.rid.id < 0) c.fail(1, "RID", "negative (allowed: >= 0)");
  static const char* const kNames[] = {"A1", "A2", "A3", "B1", "B2", "B3", "C1", "C2", "C3"};
  double v[9];
  for (int i = 0; i < 9; ++i) v[i] = c.real(2 + i, kNames[i], "a real");
  s.a = Vector3(v[0], v[1], v[2]);
  s.b = Vector3(v[3], v[4], v[5]);
  s.c = Vector3(v[6], v[7], v[8]);
  no_fields_after(c, 10);
  s.at = c.origin(name);
  return s;
}

ShellRec parse_shell(const CardView& c, int nodes, const char* name) {
  ShellRec e;
  e.nodes = nodes;
  e.eid = c.ref(0, "EID", "element id").id;
  e.pid = c.ref_or(1, "PID", e.eid, "property id");
  static const char* const kG[] = {"G1", "G2", "G3", "G4"};
  for (int i = 0; i < nodes; ++i) {
    e.g[static_cast<std::size_t>(i)] = c.ref(2 + i, kG[i], "GRID id");
    for (int j = 0; j < i; ++j)
      if (e.g[static_cast<std::size_t>(j)].id == e.g[static_cast<std::size_t>(i)].id)
        c.fail(2 + i, kG[i],
               fmt::format("GRID {} appears twice in the element (allowed: {} distinct nodes{})", e.g[static_cast<std::size_t>(i)].id,
                           nodes, nodes == 4 ? "; write a degenerate quadrilateral as a CTRIA3" : ""));
  }
  const int theta = 2 + nodes, zoffs = theta + 1;
  if (!c.blank(theta) && c.kind(theta) != FieldKind::Integer) c.real(theta, "THETA", "a real angle or an integer MCID");
  c.require_zero(zoffs, "ZOFFS", "shell offsets; allowed: 0 or blank (move the nodes to the mid-surface)");
  if (nodes == 3) c.require_blank(7, "-", "blank field");
  c.require_blank(8, "-", "blank field");
  c.require_blank(9, "-", "blank field");
  e.tflag = static_cast<int>(c.integer_or(10, "TFLAG", 0, "0 or 1"));
  if (e.tflag != 0 && e.tflag != 1) c.fail(10, "TFLAG", fmt::format("{} (allowed: 0, 1 or blank)", e.tflag));
  static const char* const kT[] = {"T1", "T2", "T3", "T4"};
  for (int i = 0; i < nodes; ++i) {
    const int k = 11 + i;
    e.t[static_cast<std::size_t>(i)] = c.blank(k) ? kNaN : c.real(k, kT[i], "a real > 0");
    if (!c.blank(k)) {
      e.thickness_given = true;
      if (!(e.t[static_cast<std::size_t>(i)] > 0)) c.fail(k, kT[i], fmt::format("{:g} (allowed: > 0)", e.t[static_cast<std::size_t>(i)]));
    }
  }
  no_fields_after(c, 10 + nodes);
  e.at = c.origin(name);
  return e;
}

BarRec parse_bar(const CardView& c, bool beam, const char* name) {
  BarRec e;
  e.eid = c.ref(0, "EID", "element id").id;
  e.pid_blank = c.blank(1);
  e.pid = c.ref_or(1, "PID", e.eid, "property id");
  e.ga = c.ref(2, "GA", "GRID id");
  e.gb = c.ref(3, "GB", "GRID id");
  if (e.ga.id == e.gb.id) c.fail(3, "GB", fmt::format("GRID {} is also GA (allowed: two distinct nodes)", e.gb.id));
  parse_orientation(c, e.orientation, e.v, e.g0, e.vector_in_basic, e.offt_blank, beam);
  if (e.orientation == Orientation::Node && (e.g0.id == e.ga.id || e.g0.id == e.gb.id))
    c.fail(4, "G0", fmt::format("GRID {} is an end of the element (allowed: a third node off its axis)", e.g0.id));
  const char* pin_why = "pin flags (released DOFs at the ends); allowed: blank";
  c.require_blank(8, "PA", pin_why);
  c.require_blank(9, "PB", pin_why);
  static const char* const kW[] = {"W1A", "W2A", "W3A", "W1B", "W2B", "W3B"};
  for (int i = 0; i < 6; ++i)
    c.require_zero(10 + i, kW[i], "end offsets; allowed: 0 or blank (put the nodes on the beam's axis, or join them with an RBE2)");
  if (beam) {
    c.require_blank(16, "SA", "warping scalar points; allowed: blank");
    c.require_blank(17, "SB", "warping scalar points; allowed: blank");
  }
  no_fields_after(c, beam ? 17 : 15);
  e.at = c.origin(name);
  return e;
}

OrientRec parse_orient(const CardView& c, const char* name) {
  OrientRec o;
  o.present = true;
  c.require_blank(0, "-", "blank field");
  o.pid = c.ref_or(1, "PID", 0, "property id");
  c.require_blank(2, "-", "blank field");
  c.require_blank(3, "-", "blank field");
  parse_orientation(c, o.orientation, o.v, o.g0, o.vector_in_basic, o.offt_blank, name[1] == 'E');
  no_fields_after(c, 7);
  o.at = c.origin(name);
  return o;
}

RodRec parse_rod(const CardView& c) {
  RodRec e;
  e.eid = c.ref(0, "EID", "element id").id;
  e.pid = c.ref_or(1, "PID", e.eid, "property id");
  e.g1 = c.ref(2, "G1", "GRID id");
  e.g2 = c.ref(3, "G2", "GRID id");
  if (e.g1.id == e.g2.id) c.fail(3, "G2", fmt::format("GRID {} is also G1 (allowed: two distinct nodes)", e.g2.id));
  no_fields_after(c, 3);
  e.at = c.origin("CROD");
  return e;
}

RodRec parse_conrod(const CardView& c) {
  RodRec e;
  e.inline_section = true;
  e.eid = c.ref(0, "EID", "element id").id;
  e.g1 = c.ref(1, "G1", "GRID id");
  e.g2 = c.ref(2, "G2", "GRID id");
  if (e.g1.id == e.g2.id) c.fail(2, "G2", fmt::format("GRID {} is also G1 (allowed: two distinct nodes)", e.g2.id));
  e.mid = c.ref(3, "MID", "material id");
  e.area = positive(c, 4, "A");
  e.torsion = c.real_or(5, "J", 0.0, "a real >= 0");
  if (!(e.torsion >= 0)) c.fail(5, "J", fmt::format("{:g} (allowed: >= 0)", e.torsion));
  c.require_zero(7, "NSM", "non-structural mass; allowed: 0 or blank (model it as CONM2 masses)");
  no_fields_after(c, 7);
  e.at = c.origin("CONROD");
  return e;
}

ElasRec parse_celas(const CardView& c, bool inline_k, const char* name) {
  ElasRec e;
  e.inline_k = inline_k;
  e.eid = c.ref(0, "EID", "element id").id;
  if (inline_k) {
    e.k = c.real(1, "K", "a real >= 0");
    if (!(e.k >= 0)) c.fail(1, "K", fmt::format("{:g} (allowed: >= 0; a negative spring makes the structure unstable)", e.k));
  } else {
    e.pid = c.ref_or(1, "PID", e.eid, "PELAS id");
  }
  const auto side = [&](int kg, int kc, const char* gname, const char* cname, Ref& g, Ref& comp) {
    const long long gid = c.integer_or(kg, gname, 0, "a GRID id > 0, or blank/0 for the ground");
    if (gid < 0) c.fail(kg, gname, fmt::format("{} (allowed: a GRID id > 0, or blank/0 for the ground)", gid));
    g = {gid, kg, c.line(kg)};
    if (gid == 0) {
      if (!c.blank(kc) && c.integer(kc, cname, "0 or blank") != 0)
        c.fail(kc, cname, "a component without a node (allowed: blank when the node is blank)");
      comp = {0, kc, c.line(kc)};
      return;
    }
    const long long comp_value = c.integer(kc, cname, "one component 1-6");
    if (comp_value < 1 || comp_value > 6)
      c.fail(kc, cname,
             fmt::format("{} (allowed: one component 1-6; scalar points (component 0) are not supported)", c.text(kc)));
    comp = {comp_value, kc, c.line(kc)};
  };
  side(2, 3, "G1", "C1", e.g1, e.c1);
  side(4, 5, "G2", "C2", e.g2, e.c2);
  if (e.g1.id == 0 && e.g2.id == 0) c.fail(2, "G1", "both ends on the ground (allowed: at least one GRID)");
  if (e.g1.id == e.g2.id && e.c1.id == e.c2.id)
    c.fail(5, "C2", fmt::format("the spring joins component {} of GRID {} to itself", e.c1.id, e.g1.id));
  if (inline_k) {
    e.damping = !c.blank(6) && c.real(6, "GE", "a real") != 0.0;
    if (!c.blank(7)) c.real(7, "S", "a real");
    no_fields_after(c, 7);
  } else {
    no_fields_after(c, 5);
  }
  e.at = c.origin(name);
  return e;
}

Conm2Rec parse_conm2(const CardView& c) {
  Conm2Rec m;
  m.eid = c.ref(0, "EID", "element id").id;
  m.g = c.ref(1, "G", "GRID id");
  m.cid = {c.integer_or(2, "CID", 0, "a coordinate system id >= 0, or -1"), 2, c.line(2)};
  if (m.cid.id < -1) c.fail(2, "CID", fmt::format("{} (allowed: -1, 0 or a coordinate system id)", m.cid.id));
  m.m = c.real(3, "M", "a real >= 0");
  if (!(m.m >= 0)) c.fail(3, "M", fmt::format("{:g} (allowed: >= 0)", m.m));
  m.x = Vector3(c.real_or(4, "X1", 0.0, "a real"), c.real_or(5, "X2", 0.0, "a real"), c.real_or(6, "X3", 0.0, "a real"));
  c.require_blank(7, "-", "blank field");
  static const char* const kI[] = {"I11", "I21", "I22", "I31", "I32", "I33"};
  for (int i = 0; i < 6; ++i) m.inertia[static_cast<std::size_t>(i)] = c.real_or(8 + i, kI[i], 0.0, "a real");
  const auto& in = m.inertia;
  Eigen::Matrix3d j;
  j << in[0], -in[1], -in[3], -in[1], in[2], -in[4], -in[3], -in[4], in[5];
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(j).eigenvalues();
  if (ev.minCoeff() < -1e-12 * std::max(1.0, ev.cwiseAbs().maxCoeff()))
    c.fail(8, "I11",
           fmt::format("the inertia tensor [I11 -I21 -I31; -I21 I22 -I32; -I31 -I32 I33] has a negative principal "
                       "moment {:g} (allowed: a positive semi-definite tensor)",
                       ev.minCoeff()));
  no_fields_after(c, 13);
  m.at = c.origin("CONM2");
  return m;
}

PshellRec parse_pshell(const CardView& c) {
  PshellRec p;
  p.pid = c.ref(0, "PID", "property id").id;
  p.mid1 = c.ref(1, "MID1", "material id");
  p.t_blank = c.blank(2);
  p.t = c.real_or(2, "T", 0.0, "a real > 0");
  if (!p.t_blank && !(p.t > 0)) c.fail(2, "T", fmt::format("{:g} (allowed: > 0)", p.t));
  p.mid2_blank = c.blank(3);
  if (!p.mid2_blank) {
    if (c.integer(3, "MID2", "a material id > 0") == -1)
      c.fail(3, "MID2", "-1 (plane strain): not supported (allowed: a MAT1 id, normally MID1)");
    p.mid2 = c.ref(3, "MID2", "material id");
  }
  p.bending_ratio = c.real_or(4, "12I/T**3", 1.0, "a real > 0");
  if (!same_value(p.bending_ratio, 1.0))
    c.fail(4, "12I/T**3",
           fmt::format("{:g}: a bending stiffness other than that of the solid section is not supported (allowed: 1.0 or "
                       "blank)",
                       p.bending_ratio));
  p.mid3_blank = c.blank(5);
  if (!p.mid3_blank) p.mid3 = c.ref(5, "MID3", "material id");
  p.shear_ratio_given = !c.blank(6);
  p.shear_ratio = c.real_or(6, "TS/T", 5.0 / 6.0, "a real > 0");
  if (std::abs(p.shear_ratio - 5.0 / 6.0) > 1e-4)
    c.fail(6, "TS/T", fmt::format("{:g}: pdamp's shells use the shear factor 5/6 (allowed: 0.833333 or blank)", p.shear_ratio));
  c.require_zero(7, "NSM", "non-structural mass; allowed: 0 or blank (model it as CONM2 masses or in the density)");
  if (!c.blank(8)) c.real(8, "Z1", "a real");
  if (!c.blank(9)) c.real(9, "Z2", "a real");
  c.require_blank(10, "MID4", "membrane-bending coupling; allowed: blank");
  no_fields_after(c, 10);
  p.at = c.origin("PSHELL");
  return p;
}

LinePropRec parse_pbar(const CardView& c) {
  LinePropRec p;
  p.pid = c.ref(0, "PID", "property id").id;
  p.mid = c.ref(1, "MID", "material id");
  p.area = positive(c, 2, "A");
  p.i1 = positive(c, 3, "I1", "; a bar without bending stiffness is a CROD");
  p.i2 = positive(c, 4, "I2", "; a bar without bending stiffness is a CROD");
  p.torsion = positive(c, 5, "J");
  c.require_zero(6, "NSM", "non-structural mass; allowed: 0 or blank (model it as CONM2 masses)");
  for (int k = 8; k < 16; ++k)
    if (!c.blank(k)) c.real(k, "C1..F2", "a real (stress recovery point)");
  const bool k1 = !c.blank(16), k2 = !c.blank(17);
  p.k1 = c.real_or(16, "K1", 0.0, "a real >= 0");
  p.k2 = c.real_or(17, "K2", 0.0, "a real >= 0");
  if (k1 != k2 || (k1 && ((p.k1 > 0) != (p.k2 > 0))))
    c.fail(k1 ? 17 : 16, k1 ? "K2" : "K1",
           "shear flexibility in one plane only is not supported (allowed: K1 and K2 both blank (no shear flexibility) "
           "or both > 0)");
  if (!(p.k1 >= 0 && p.k2 >= 0)) c.fail(16, "K1", "negative (allowed: >= 0)");
  p.shear = k1 && p.k1 > 0;
  c.require_zero(18, "I12", "product of inertia (unsymmetric section); allowed: 0 or blank");
  no_fields_after(c, 18);
  p.at = c.origin("PBAR");
  return p;
}

SectionValues pbarl_section(const std::string& type, const std::vector<double>& d) {
  const double pi = std::numbers::pi;
  SectionValues s;
  if (type == "BAR") {
    s.area = d[0] * d[1];
    s.i1 = d[0] * d[1] * d[1] * d[1] / 12;
    s.i2 = d[1] * d[0] * d[0] * d[0] / 12;
    const double a = std::max(d[0], d[1]), b = std::min(d[0], d[1]);
    s.torsion = a * b * b * b * (1.0 / 3.0 - 0.21 * (b / a) * (1 - std::pow(b / a, 4) / 12));
  } else if (type == "ROD") {
    s.area = pi * d[0] * d[0];
    s.i1 = s.i2 = pi * std::pow(d[0], 4) / 4;
    s.torsion = pi * std::pow(d[0], 4) / 2;
  } else if (type == "TUBE") {
    s.area = pi * (d[0] * d[0] - d[1] * d[1]);
    s.i1 = s.i2 = pi * (std::pow(d[0], 4) - std::pow(d[1], 4)) / 4;
    s.torsion = pi * (std::pow(d[0], 4) - std::pow(d[1], 4)) / 2;
  } else {
    throw InputError(fmt::format("PBARL section type '{}' is not supported (allowed: BAR, ROD, TUBE)", type));
  }
  return s;
}

LinePropRec parse_pbarl(const CardView& c) {
  LinePropRec p;
  p.pid = c.ref(0, "PID", "property id").id;
  p.mid = c.ref(1, "MID", "material id");
  const std::string group = c.word(2);
  if (!group.empty() && group != "MSCBML0")
    c.fail(2, "GROUP", fmt::format("'{}': user section libraries are not supported (allowed: MSCBML0 or blank)", c.text(2)));
  p.shape = c.word(3);
  int ndims = 0;
  if (p.shape == "BAR" || p.shape == "TUBE") ndims = 2;
  else if (p.shape == "ROD") ndims = 1;
  else
    c.fail(3, "TYPE",
           fmt::format("'{}' is not supported (allowed: BAR, ROD, TUBE; give other sections as PBAR with A, I1, I2, J)",
                       c.text(3)));
  for (int k = 4; k < 8; ++k) c.require_blank(k, "-", "blank field");
  std::vector<double> dims;
  static const char* const kDim[] = {"DIM1", "DIM2"};
  for (int i = 0; i < ndims; ++i) {
    const double v = c.real(8 + i, kDim[i], "a real > 0");
    if (!(v > 0) && !(p.shape == "TUBE" && i == 1 && v == 0))
      c.fail(8 + i, kDim[i], fmt::format("{:g} (allowed: > 0)", v));
    dims.push_back(v);
  }
  if (p.shape == "TUBE" && !(dims[1] < dims[0]))
    c.fail(9, "DIM2", fmt::format("inner radius {:g} >= outer radius {:g} (allowed: DIM2 < DIM1)", dims[1], dims[0]));
  c.require_zero(8 + ndims, "NSM", "non-structural mass; allowed: 0 or blank (model it as CONM2 masses)");
  no_fields_after(c, 8 + ndims);
  const SectionValues s = pbarl_section(p.shape, dims);
  p.area = s.area;
  p.i1 = s.i1;
  p.i2 = s.i2;
  p.torsion = s.torsion;
  p.at = c.origin("PBARL");
  return p;
}

LinePropRec parse_pbeam(const CardView& c) {
  LinePropRec p;
  p.pid = c.ref(0, "PID", "property id").id;
  p.mid = c.ref(1, "MID", "material id");
  p.area = positive(c, 2, "A(A)");
  p.i1 = positive(c, 3, "I1(A)", "; a beam without bending stiffness is a CROD");
  p.i2 = positive(c, 4, "I2(A)", "; a beam without bending stiffness is a CROD");
  p.torsion = positive(c, 6, "J(A)");
  c.require_zero(5, "I12(A)", "product of inertia (unsymmetric section); allowed: 0 or blank");
  c.require_zero(7, "NSM(A)", "non-structural mass; allowed: 0 or blank (model it as CONM2 masses)");
  const int rows = (c.used() + 7) / 8;
  int r = 1;
  // Row 1: stress recovery points of end A, unless it already opens a station (SO in its first field).
  if (r < rows && c.kind(8) != FieldKind::String) ++r;
  // Intermediate and end-B stations: a constant section only.
  const double end_a[] = {p.area, p.i1, p.i2, 0.0, p.torsion, 0.0};
  static const char* const kStation[] = {"A", "I1", "I2", "I12", "J", "NSM"};
  while (r < rows && c.kind(8 * r) == FieldKind::String) {
    const int k0 = 8 * r;
    const std::string so = c.word(k0);
    if (so != "YES" && so != "YESA" && so != "NO")
      c.fail(k0, "SO", fmt::format("'{}' (allowed: YES, YESA, NO)", c.text(k0)));
    c.real(k0 + 1, "X/XB", "a real in [0, 1]");
    for (int i = 0; i < 6; ++i) {
      const int k = k0 + 2 + i;
      if (c.blank(k)) continue;  // blank: the value of end A
      const double v = c.real(k, kStation[i], "a real");
      if (!same_value(v, end_a[i]))
        c.fail(k, kStation[i],
               fmt::format("{:g} differs from end A's {:g}: tapered beams are not supported (allowed: a constant "
                           "section; split the beam into elements with one PBEAM each)",
                           v, end_a[i]));
    }
    ++r;
    if (so == "YES") ++r;  // the station's stress recovery points
  }
  p.k1 = 1.0;
  p.k2 = 1.0;
  if (r < rows) {  // K1 K2 S1 S2 NSI(A) NSI(B) CW(A) CW(B)
    const int k0 = 8 * r;
    p.k1 = c.real_or(k0, "K1", 1.0, "a real >= 0");
    p.k2 = c.real_or(k0 + 1, "K2", 1.0, "a real >= 0");
    for (int k : {k0 + 2, k0 + 3}) if (!c.blank(k)) c.real(k, "S1/S2", "a real");
    c.require_zero(k0 + 4, "NSI(A)", "non-structural mass inertia; allowed: 0 or blank");
    c.require_zero(k0 + 5, "NSI(B)", "non-structural mass inertia; allowed: 0 or blank");
    for (int k : {k0 + 6, k0 + 7}) if (!c.blank(k)) c.real(k, "CW", "a real");
    ++r;
  }
  if (r < rows) {  // M1(A) M2(A) M1(B) M2(B) N1(A) N2(A) N1(B) N2(B)
    static const char* const kOff[] = {"M1(A)", "M2(A)", "M1(B)", "M2(B)", "N1(A)", "N2(A)", "N1(B)", "N2(B)"};
    for (int i = 0; i < 8; ++i)
      c.require_zero(8 * r + i, kOff[i], "centre of gravity or neutral axis offset; allowed: 0 or blank");
    ++r;
  }
  no_fields_after(c, 8 * r - 1);
  if (!(p.k1 >= 0 && p.k2 >= 0) || ((p.k1 > 0) != (p.k2 > 0)))
    c.fail(8 * (r - 1), "K1",
           fmt::format("K1 = {:g}, K2 = {:g}: shear flexibility in one plane only is not supported (allowed: both 0 "
                       "(no shear flexibility) or both > 0)",
                       p.k1, p.k2));
  p.shear = p.k1 > 0;
  p.at = c.origin("PBEAM");
  return p;
}

LinePropRec parse_prod(const CardView& c) {
  LinePropRec p;
  p.bar = false;
  p.pid = c.ref(0, "PID", "property id").id;
  p.mid = c.ref(1, "MID", "material id");
  p.area = positive(c, 2, "A");
  p.torsion = c.real_or(3, "J", 0.0, "a real >= 0");
  if (!(p.torsion >= 0)) c.fail(3, "J", fmt::format("{:g} (allowed: >= 0)", p.torsion));
  if (!c.blank(4)) c.real(4, "C", "a real");
  c.require_zero(5, "NSM", "non-structural mass; allowed: 0 or blank (model it as CONM2 masses)");
  no_fields_after(c, 5);
  p.at = c.origin("PROD");
  return p;
}

std::vector<PelasRec> parse_pelas(const CardView& c) {
  std::vector<PelasRec> out;
  for (int k0 : {0, 4}) {
    if (k0 == 4 && c.blank(4)) {
      for (int k = 5; k < 8; ++k) c.require_blank(k, "-", "no second PID");
      break;
    }
    PelasRec p;
    p.pid = c.ref(k0, "PID", "property id").id;
    p.k = c.real(k0 + 1, "K", "a real >= 0");
    if (!(p.k >= 0)) c.fail(k0 + 1, "K", fmt::format("{:g} (allowed: >= 0)", p.k));
    p.damping = !c.blank(k0 + 2) && c.real(k0 + 2, "GE", "a real") != 0.0;
    if (!c.blank(k0 + 3)) c.real(k0 + 3, "S", "a real");
    p.at = c.origin("PELAS");
    out.push_back(p);
  }
  no_fields_after(c, 7);
  return out;
}

Mat1Rec parse_mat1(const CardView& c) {
  Mat1Rec m;
  m.mid = c.ref(0, "MID", "material id").id;
  const bool has_e = !c.blank(1), has_g = !c.blank(2), has_nu = !c.blank(3);
  const double e = c.real_or(1, "E", 0.0, "a real > 0");
  const double g = c.real_or(2, "G", 0.0, "a real > 0");
  const double nu = c.real_or(3, "NU", 0.0, "a real in (-1, 0.5)");
  if (has_e && !(e > 0)) c.fail(1, "E", fmt::format("{:g} (allowed: > 0)", e));
  if (has_g && !(g > 0)) c.fail(2, "G", fmt::format("{:g} (allowed: > 0)", g));
  if (has_e + has_g + has_nu < 2)
    c.fail(has_e ? 2 : 1, has_e ? "G" : "E",
           "blank: give two of E, G, NU (the third follows from E = 2 (1 + NU) G; with one alone Nastran sets the "
           "others to 0)");
  if (has_e && has_nu) {
    m.e = e;
    m.nu = nu;
    if (has_g) {
      const double g_iso = e / (2 * (1 + nu));
      if (std::abs(g - g_iso) > 1e-3 * g_iso)
        c.fail(2, "G",
               fmt::format("{:g} differs from E / (2 (1 + NU)) = {:g} by {:.2g} %: pdamp's elements take one isotropic "
                           "material (allowed: G consistent with E and NU to 0.1 %, or blank)",
                           g, g_iso, 100 * std::abs(g - g_iso) / g_iso));
    }
  } else if (has_e && has_g) {
    m.e = e;
    m.nu = e / (2 * g) - 1;
  } else {
    m.nu = nu;
    m.e = 2 * (1 + nu) * g;
  }
  if (!(m.nu > -1 && m.nu < 0.5))
    c.fail(3, "NU", fmt::format("Poisson's ratio {:g}{} (allowed: -1 < NU < 0.5)", m.nu, has_nu ? "" : " from E and G"));
  m.g = m.e / (2 * (1 + m.nu));
  m.rho_blank = c.blank(4);
  m.rho = c.real_or(4, "RHO", 0.0, "a real > 0");
  if (!m.rho_blank && !(m.rho >= 0)) c.fail(4, "RHO", fmt::format("{:g} (allowed: > 0)", m.rho));
  if (!c.blank(5)) c.real(5, "A", "a real");
  if (!c.blank(6)) c.real(6, "TREF", "a real");
  m.damping = !c.blank(7) && c.real(7, "GE", "a real") != 0.0;
  for (int k = 8; k < 11; ++k)
    if (!c.blank(k)) c.real(k, "ST/SC/SS", "a real");
  if (!c.blank(11)) c.integer(11, "MCSID", "an integer");
  no_fields_after(c, 11);
  m.at = c.origin("MAT1");
  return m;
}

std::vector<SpcRec> parse_spc(const CardView& c) {
  std::vector<SpcRec> out;
  const long long sid = c.ref(0, "SID", "set id").id;
  for (int k0 : {1, 4}) {
    if (k0 == 4 && c.blank(4)) {
      c.require_blank(5, "C2", "no G2");
      c.require_blank(6, "D2", "no G2");
      break;
    }
    SpcRec s;
    s.sid = sid;
    s.g = c.ref(k0, k0 == 1 ? "G1" : "G2", "GRID id");
    s.c = c.components(k0 + 1, k0 == 1 ? "C1" : "C2", false);
    s.c_field = {0, k0 + 1, c.line(k0 + 1)};
    c.require_zero(k0 + 2, k0 == 1 ? "D1" : "D2",
                   "enforced displacement; allowed: 0 or blank (pdamp holds constrained DOFs at zero; drive the "
                   "structure with base excitation instead)");
    s.at = c.origin("SPC");
    out.push_back(s);
  }
  no_fields_after(c, 6);
  return out;
}

std::vector<SpcRec> parse_spc1(const CardView& c) {
  std::vector<SpcRec> out;
  const long long sid = c.ref(0, "SID", "set id").id;
  const ComponentMask comps = c.components(1, "C", false);
  const int n = c.used();
  for (int k = 2; k < n; ++k) {
    if (c.blank(k)) continue;
    if (c.kind(k) == FieldKind::String) {
      if (c.word(k) != "THRU") c.fail(k, "G", fmt::format("'{}' (allowed: GRID ids, or G1 THRU G2)", c.text(k)));
      if (out.empty() || out.back().range || out.back().g.k != k - 1)
        c.fail(k, "THRU", "THRU without a GRID id just before it (allowed: G1 THRU G2)");
      const Ref hi = c.ref(k + 1, "G2", "GRID id");
      if (hi.id < out.back().g.id)
        c.fail(k + 1, "G2", fmt::format("{} < {} (allowed: G1 THRU G2 with G2 >= G1)", hi.id, out.back().g.id));
      out.back().range = true;
      out.back().last = hi.id;
      ++k;
      continue;
    }
    SpcRec s;
    s.sid = sid;
    s.g = c.ref(k, "G", "GRID id");
    s.c = comps;
    s.c_field = {0, 1, c.line(1)};
    s.at = c.origin("SPC1");
    out.push_back(s);
  }
  if (out.empty()) c.fail(2, "G1", "blank: the card fixes no node (allowed: GRID ids, or G1 THRU G2)");
  return out;
}

SpcAddRec parse_spcadd(const CardView& c) {
  SpcAddRec s;
  s.sid = c.ref(0, "SID", "set id").id;
  for (int k = 1; k < c.used(); ++k)
    if (!c.blank(k)) s.sets.push_back(c.ref(k, "S", "SPC set id"));
  if (s.sets.empty()) c.fail(1, "S1", "blank (allowed: SPC set ids)");
  s.at = c.origin("SPCADD");
  return s;
}

Rbe2Rec parse_rbe2(const CardView& c) {
  Rbe2Rec r;
  r.eid = c.ref(0, "EID", "element id").id;
  r.gn = c.ref(1, "GN", "GRID id");
  r.cm = c.components(2, "CM", false);
  r.cm_field = {0, 2, c.line(2)};
  const int n = c.used();
  bool thermal = false;
  for (int k = 3; k < n; ++k) {
    if (c.blank(k)) continue;
    const FieldKind kind = c.kind(k);
    if (kind == FieldKind::Real || thermal) {  // ALPHA (and TREF): thermal expansion, no effect on dynamics
      c.real(k, "ALPHA", "a real");
      thermal = true;
      continue;
    }
    const Ref g = c.ref(k, "GM", "GRID id");
    if (g.id == r.gn.id) c.fail(k, "GM", fmt::format("GRID {} is also GN (allowed: dependent nodes other than GN)", g.id));
    r.gm.push_back(g);
  }
  if (r.gm.empty()) c.fail(3, "GM1", "blank: the element joins no dependent node (allowed: GRID ids)");
  r.at = c.origin("RBE2");
  return r;
}

Rbe3Rec parse_rbe3(const CardView& c) {
  Rbe3Rec r;
  r.eid = c.ref(0, "EID", "element id").id;
  c.require_blank(1, "-", "blank field");
  r.ref = c.ref(2, "REFGRID", "GRID id");
  r.refc = c.components(3, "REFC", false);
  r.refc_field = {0, 3, c.line(3)};
  const int n = c.used();
  int k = 4;
  const auto skip_blank = [&] {
    while (k < n && c.blank(k)) ++k;
  };
  skip_blank();
  while (k < n) {
    const FieldKind kind = c.kind(k);
    if (kind == FieldKind::String) {
      const std::string w = c.word(k);
      if (w == "UM")
        c.fail(k, "UM", "user-chosen dependent DOFs are not supported (allowed: the reference node's REFC as dependent)");
      if (w == "ALPHA" || w == "TREF") break;  // thermal expansion: no effect on dynamics
      c.fail(k, "WT", fmt::format("'{}' (allowed: a real weight, UM or ALPHA)", c.text(k)));
    }
    if (kind != FieldKind::Real)
      c.fail(k, r.groups.empty() ? "WT1" : "WTi",
             fmt::format("'{}' is not a real (allowed: a real weight such as 1.0; an integer here is read as a node "
                         "by Nastran's rules, so it must be written with a decimal point)",
                         c.text(k)));
    Rbe3Rec::Group grp;
    grp.weight = c.real(k, "WT", "a real > 0");
    if (!(grp.weight > 0)) c.fail(k, "WT", fmt::format("{:g} (allowed: > 0)", grp.weight));
    ++k;
    skip_blank();
    grp.c = c.components(k, "C", false);
    grp.c_field = {0, k, c.line(k)};
    ++k;
    skip_blank();
    while (k < n && c.kind(k) == FieldKind::Integer) {
      grp.nodes.push_back(c.ref(k, "G", "GRID id"));
      ++k;
      skip_blank();
    }
    if (grp.nodes.empty()) c.fail(k, "G", "no node after the weight and components (allowed: GRID ids)");
    r.groups.push_back(std::move(grp));
  }
  if (r.groups.empty()) c.fail(4, "WT1", "blank: the element has no independent nodes (allowed: WT1 C1 G1,1 ...)");
  r.at = c.origin("RBE3");
  return r;
}

}  // namespace pdamp::fem::mesh::nastran
