#include "pdamp/fem/mesh/nastran_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <unordered_map>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/attachments.hpp"
#include "pdamp/fem/mesh/nastran_coords.hpp"

namespace pdamp::fem::mesh::nastran {

namespace {

// Where a field is, for an error found while building.
struct At {
  const std::string& file;
  int line;
  std::string_view card;
  int k;
  std::string_view name;
  [[noreturn]] void fail(std::string_view what) const { fail_field(file, line, card, k, name, what); }
};

bool same(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

class Builder {
 public:
  Builder(const Deck& deck, UnitSystem units)
      : d_(deck), units_(units), s_(unit_scale(units)), cs_(deck.cords, deck.files, s_.length) {}
  ImportedMesh build();

 private:
  At at(const Origin& o, const Ref& r, std::string_view name) const { return {d_.file(o), r.line, o.card, r.k, name}; }
  void nodes();
  int node(const Origin& o, const Ref& r, std::string_view name) const;
  ComponentMask global_mask(int n, ComponentMask local, const At& where) const;
  int global_component(int n, int component, int& sign, const At& where) const;
  int material(const Origin& o, const Ref& mid, std::string_view field);
  const Mat1Rec& mat1(const Origin& o, const Ref& mid, std::string_view field) const;
  std::string property_kind(long long pid) const;
  [[noreturn]] void missing_property(const Origin& o, const Ref& pid, std::string_view field, std::string_view allowed) const;
  void shells();
  void bars();
  void rods();
  void springs();
  void masses();
  void links();
  void constraints();
  void connectivity();
  void ignored_warning();

  const Deck& d_;
  UnitSystem units_;
  UnitScale s_;
  CoordSystems cs_;
  ImportedMesh out_;
  Model& m_ = out_.model;
  std::unordered_map<long long, int> grid_;        // GRID id -> node
  std::vector<std::size_t> grid_rec_;              // node -> index in d_.grids
  std::vector<int> frame_of_;                      // node -> index in frames_ (-1: global)
  std::vector<std::optional<Eigen::Matrix3d>> frames_;
  std::unordered_map<long long, std::size_t> pshell_, line_prop_, pelas_, mat1_;
  std::unordered_map<long long, int> material_index_;
  std::vector<bool> connected_, orientation_node_;
  std::vector<long long> mid3_blank_;
  bool pbarl_used_ = false;
  std::set<std::string> damping_cards_;
};

void Builder::nodes() {
  if (d_.grids.empty()) throw InputError(fmt::format("{}: no GRID in the bulk data (allowed: a mesh with nodes)", d_.files[0]));
  std::vector<std::size_t> order(d_.grids.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d_.grids[a].id < d_.grids[b].id; });
  const std::size_t n = order.size();
  m_.nodes.resize(n);
  m_.node_labels.resize(n);
  m_.fixed.assign(kDofPerNode * n, false);
  frame_of_.assign(n, -1);
  grid_rec_ = order;
  grid_.reserve(n);
  const GrdsetRec& gs = d_.grdset;
  std::vector<ComponentMask> ps(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const GridRec& g = d_.grids[order[i]];
    const Ref cp = g.cp_blank && gs.present ? Ref{gs.cp.id, g.cp.k, g.cp.line} : g.cp;
    if (!cs_.has(cp.id)) {
      const auto ig = d_.ignored_coords.find(cp.id);
      if (ig != d_.ignored_coords.end())
        at(g.at, cp, "CP").fail(fmt::format("coordinate system {} is a {} ({}:{}), which pdamp does not read (allowed: "
                                            "CORD2R, CORD2C, CORD2S)",
                                            cp.id, ig->second.card, d_.file(ig->second.at), ig->second.at.line));
      at(g.at, cp, "CP").fail(fmt::format("coordinate system {} is not defined (allowed: 0 or a CORD2R/CORD2C/CORD2S id)", cp.id));
    }
    m_.nodes[i] = cs_.to_basic(cp.id, g.x);
    if (!m_.nodes[i].allFinite())
      fail_field(d_.file(g.at), g.at.line, "GRID", 2, "X1", "the position in SI units overflows a double");
    m_.node_labels[i] = g.id;
    grid_.emplace(g.id, static_cast<int>(i));
    const Ref cd = g.cd_blank && gs.present ? Ref{gs.cd.id, g.cd.k, g.cd.line} : g.cd;
    if (cd.id != 0) {
      if (!cs_.has(cd.id))
        at(g.at, cd, "CD").fail(fmt::format("coordinate system {} is not defined (allowed: 0 or a CORD2R/CORD2C/CORD2S id)", cd.id));
      frame_of_[i] = static_cast<int>(frames_.size());
      frames_.push_back(cs_.axes_at(cd.id, m_.nodes[i]));
    }
    ps[i] = g.ps_blank && gs.present ? gs.ps : g.ps;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (ps[i] == 0) continue;
    const GridRec& g = d_.grids[order[i]];
    const ComponentMask c = global_mask(static_cast<int>(i), ps[i], {d_.file(g.at), g.at.line, "GRID", 6, "PS"});
    for (int k = 0; k < kDofPerNode; ++k)
      if (c & (1u << k)) m_.fixed[kDofPerNode * i + static_cast<std::size_t>(k)] = true;
  }
  connected_.assign(n, false);
  orientation_node_.assign(n, false);
  auto& all = m_.node_sets["all"];
  all.resize(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<int>(i);
}

int Builder::node(const Origin& o, const Ref& r, std::string_view name) const {
  const auto it = grid_.find(r.id);
  if (it == grid_.end()) at(o, r, name).fail(fmt::format("GRID {} is not defined (allowed: the id of a GRID in the deck)", r.id));
  return it->second;
}

ComponentMask Builder::global_mask(int n, ComponentMask local, const At& where) const {
  const int f = frame_of_[static_cast<std::size_t>(n)];
  if (f < 0) return local;
  const std::optional<Eigen::Matrix3d>& r = frames_[static_cast<std::size_t>(f)];
  const GridRec& g = d_.grids[grid_rec_[static_cast<std::size_t>(n)]];
  const long long cd = g.cd_blank ? d_.grdset.cd.id : g.cd.id;
  ComponentMask out = 0;
  for (int group = 0; group < 2; ++group) {
    const ComponentMask sub = (local >> (3 * group)) & 7u;
    if (sub == 0) continue;
    if (sub == 7u) {
      out |= 7u << (3 * group);
      continue;
    }
    if (!r)
      where.fail(fmt::format("GRID {} lies on the axis of its displacement frame CD = {}, where the frame's directions "
                             "are undefined (allowed there: all of 123 or 456, or CD = 0)",
                             g.id, cd));
    for (int i = 0; i < 3; ++i) {
      if (!(sub & (1u << i))) continue;
      const Vector3 axis = r->row(i).transpose();
      Eigen::Index j = 0;
      if (axis.cwiseAbs().maxCoeff(&j) < 1 - 1e-9)
        where.fail(fmt::format("component {} of GRID {} is along ({:.4g}, {:.4g}, {:.4g}) in basic (its CD = {} frame), not a "
                               "global axis; pdamp's DOFs are global (allowed here: all of 123 or 456, components along "
                               "global axes, or CD = 0)",
                               3 * group + i + 1, g.id, axis.x() + 0.0, axis.y() + 0.0, axis.z() + 0.0, cd));
      out |= 1u << (3 * group + static_cast<int>(j));
    }
  }
  return out;
}

int Builder::global_component(int n, int component, int& sign, const At& where) const {
  sign = 1;
  const int f = frame_of_[static_cast<std::size_t>(n)];
  if (f < 0) return component;
  const ComponentMask c = global_mask(n, 1u << component, where);
  int g = 0;
  while (!(c & (1u << g))) ++g;
  const Eigen::Matrix3d& r = *frames_[static_cast<std::size_t>(f)];
  sign = r(component % 3, g % 3) > 0 ? 1 : -1;
  return g;
}

const Mat1Rec& Builder::mat1(const Origin& o, const Ref& mid, std::string_view field) const {
  const auto it = mat1_.find(mid.id);
  if (it != mat1_.end()) return d_.mat1[it->second];
  const auto ig = d_.ignored_materials.find(mid.id);
  if (ig != d_.ignored_materials.end())
    at(o, mid, field).fail(fmt::format("material {} is a {} ({}:{}), which pdamp does not read (allowed: a MAT1)", mid.id,
                                       ig->second.card, d_.file(ig->second.at), ig->second.at.line));
  at(o, mid, field).fail(fmt::format("material {} is not defined (allowed: the id of a MAT1)", mid.id));
}

int Builder::material(const Origin& o, const Ref& mid, std::string_view field) {
  const auto it = material_index_.find(mid.id);
  if (it != material_index_.end()) return it->second;
  const Mat1Rec& r = mat1(o, mid, field);
  if (r.rho_blank || !(r.rho > 0))
    fail_field(d_.file(r.at), r.at.line, "MAT1", 4, "RHO",
               fmt::format("{}: material {} carries no mass but the {} at {}:{} uses it (allowed: a density > 0)",
                           r.rho_blank ? "blank" : "0", r.mid, o.card, d_.file(o), o.line));
  if (r.damping) damping_cards_.insert("MAT1");
  const Material mat{r.e * s_.stress(), r.nu, r.rho * s_.density()};
  if (!std::isfinite(mat.youngs_modulus) || !std::isfinite(mat.density))
    fail_card(d_.file(r.at), r.at.line, "MAT1", fmt::format("material {}: E or RHO in SI units overflows a double", r.mid));
  const int index = m_.add_material(mat);
  material_index_.emplace(mid.id, index);
  return index;
}

std::string Builder::property_kind(long long pid) const {
  if (pshell_.count(pid)) return "PSHELL";
  if (const auto it = line_prop_.find(pid); it != line_prop_.end()) return d_.line_props[it->second].at.card;
  if (pelas_.count(pid)) return "PELAS";
  return {};
}

void Builder::missing_property(const Origin& o, const Ref& pid, std::string_view field, std::string_view allowed) const {
  const std::string kind = property_kind(pid.id);
  if (!kind.empty()) at(o, pid, field).fail(fmt::format("property {} is a {} (allowed: {})", pid.id, kind, allowed));
  const auto ig = d_.ignored_properties.find(pid.id);
  if (ig != d_.ignored_properties.end())
    at(o, pid, field).fail(fmt::format("property {} is a {} ({}:{}), which pdamp does not read (allowed: {})", pid.id,
                                       ig->second.card, d_.file(ig->second.at), ig->second.at.line, allowed));
  at(o, pid, field).fail(fmt::format("property {} is not defined (allowed: {})", pid.id, allowed));
}

void Builder::shells() {
  std::map<std::pair<long long, double>, int> sections;
  for (const ShellRec& e : d_.shells) {
    const auto it = pshell_.find(e.pid.id);
    if (it == pshell_.end()) missing_property(e.at, e.pid, "PID", "a PSHELL");
    const PshellRec& p = d_.pshells[it->second];
    const int mat = material(p.at, p.mid1, "MID1");
    const Mat1Rec& m1 = mat1(p.at, p.mid1, "MID1");
    if (p.mid2_blank)
      fail_field(d_.file(p.at), p.at.line, "PSHELL", 3, "MID2",
                 "blank: a membrane-only shell (no bending stiffness) is not supported (allowed: MID2 = MID1)");
    if (p.mid2.id != p.mid1.id) {
      const Mat1Rec& m2 = mat1(p.at, p.mid2, "MID2");
      if (!same(m2.e, m1.e) || !same(m2.nu, m1.nu))
        at(p.at, p.mid2, "MID2").fail(fmt::format("material {} (E {:g}, NU {:g}) differs from MID1 = {} (E {:g}, NU {:g}): a "
                                                  "bending material other than the membrane's is not supported (allowed: "
                                                  "MID2 = MID1, or a MAT1 with the same E and NU)",
                                                  m2.mid, m2.e, m2.nu, m1.mid, m1.e, m1.nu));
    }
    if (p.mid3_blank) {
      if (std::find(mid3_blank_.begin(), mid3_blank_.end(), p.pid) == mid3_blank_.end()) mid3_blank_.push_back(p.pid);
    } else if (p.mid3.id != p.mid1.id) {
      const Mat1Rec& m3 = mat1(p.at, p.mid3, "MID3");
      if (!same(m3.g, m1.g))
        at(p.at, p.mid3, "MID3").fail(fmt::format("material {} (G {:g}) differs from MID1 = {} (G {:g}): a transverse-shear "
                                                  "material other than the membrane's is not supported (allowed: MID3 = "
                                                  "MID1, or a MAT1 with the same G)",
                                                  m3.mid, m3.g, m1.mid, m1.g));
    }
    // Thickness: T, or the corner thicknesses (blank corners take T; TFLAG 1: fractions of T).
    double t = p.t;
    if (e.thickness_given) {
      double first = 0;
      for (int i = 0; i < e.nodes; ++i) {
        const double ti = e.t[static_cast<std::size_t>(i)];
        double v = std::isnan(ti) ? p.t : (e.tflag == 1 ? ti * p.t : ti);
        if (!(v > 0))
          fail_field(d_.file(e.at), e.at.line, e.at.card, 11 + i, "Ti",
                     fmt::format("no thickness at corner {} (blank here and in PSHELL {}; allowed: > 0)", i + 1, p.pid));
        if (i == 0) first = v;
        else if (!same(v, first))
          fail_field(d_.file(e.at), e.at.line, e.at.card, 11 + i, "Ti",
                     fmt::format("{:g} differs from T1 = {:g}: tapered shells are not supported (allowed: equal corner "
                                 "thicknesses)",
                                 v, first));
      }
      t = first;
    } else if (p.t_blank) {
      missing_property(e.at, e.pid, "PID", "a PSHELL with a thickness T, or T1..Tn on the element");
    }
    const auto key = std::make_pair(p.pid, t);
    auto sec = sections.find(key);
    if (sec == sections.end()) {
      m_.shell_sections.push_back({t * s_.length, mat});
      sec = sections.emplace(key, static_cast<int>(m_.shell_sections.size()) - 1).first;
    }
    std::array<int, 4> n{};
    static const char* const kG[] = {"G1", "G2", "G3", "G4"};
    for (int i = 0; i < e.nodes; ++i) {
      n[static_cast<std::size_t>(i)] = node(e.at, e.g[static_cast<std::size_t>(i)], kG[i]);
      connected_[static_cast<std::size_t>(n[static_cast<std::size_t>(i)])] = true;
    }
    const auto x = [&](int i) { return m_.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(i)])]; };
    double area = 0, edge = 0;
    for (int i = 0; i < e.nodes; ++i) edge = std::max(edge, (x((i + 1) % e.nodes) - x(i)).norm());
    if (e.nodes == 4) area = 0.5 * (x(2) - x(0)).cross(x(3) - x(1)).norm();
    else area = 0.5 * (x(1) - x(0)).cross(x(2) - x(0)).norm();
    if (!(area > 1e-10 * edge * edge))
      fail_card(d_.file(e.at), e.at.line, e.at.card,
                fmt::format("element {} has zero area ({:.3g} m^2 with edges up to {:.3g} m: its nodes coincide or lie on a "
                            "line; allowed: a non-degenerate element)",
                            e.eid, area, edge));
    if (e.nodes == 4) m_.shells.push_back({n, sec->second});
    else m_.triangles.push_back({{n[0], n[1], n[2]}, sec->second});
  }
}

void Builder::bars() {
  std::map<std::tuple<std::size_t, double, double, double>, int> sections;
  for (const BarRec& e : d_.bars) {
    const bool beam = std::string_view(e.at.card) == "CBEAM";
    const OrientRec& def = beam ? d_.beamor : d_.baror;
    const char* def_name = beam ? "BEAMOR" : "BAROR";
    Ref pid = e.pid;
    if (e.pid_blank && def.present && def.pid.id != 0) pid = {def.pid.id, e.pid.k, e.pid.line};
    const auto it = line_prop_.find(pid.id);
    if (it == line_prop_.end() || !d_.line_props[it->second].bar) missing_property(e.at, pid, "PID", "a PBAR, PBARL or PBEAM");
    const LinePropRec& p = d_.line_props[it->second];
    if (p.at.card == std::string_view("PBARL")) pbarl_used_ = true;
    const int mat = material(p.at, p.mid, "MID");
    const int a = node(e.at, e.ga, "GA"), b = node(e.at, e.gb, "GB");
    connected_[static_cast<std::size_t>(a)] = connected_[static_cast<std::size_t>(b)] = true;
    const Vector3 xa = m_.nodes[static_cast<std::size_t>(a)], xb = m_.nodes[static_cast<std::size_t>(b)];
    const double length = (xb - xa).norm();
    if (!(length > 0))
      fail_card(d_.file(e.at), e.at.line, e.at.card,
                fmt::format("element {} has zero length (GRIDs {} and {} coincide; allowed: distinct positions)", e.eid,
                            e.ga.id, e.gb.id));
    // Orientation vector in basic.
    Orientation how = e.orientation;
    Vector3 v = e.v;
    Ref g0 = e.g0;
    bool basic = e.vector_in_basic;
    if (how == Orientation::Default) {
      if (!def.present || def.orientation == Orientation::Default)
        fail_field(d_.file(e.at), e.at.line, e.at.card, 4, "X1/G0",
                   fmt::format("blank and no {} gives a default (allowed: the vector X1 X2 X3, or a G0 node)", def_name));
      how = def.orientation;
      v = def.v;
      g0 = {def.g0.id, 4, e.at.line};
      if (e.offt_blank) basic = def.vector_in_basic;
    }
    if (how == Orientation::Node) {
      const int n0 = node(e.at, g0, "G0");
      orientation_node_[static_cast<std::size_t>(n0)] = true;
      v = m_.nodes[static_cast<std::size_t>(n0)] - xa;
    } else if (!basic && frame_of_[static_cast<std::size_t>(a)] >= 0) {
      const auto& r = frames_[static_cast<std::size_t>(frame_of_[static_cast<std::size_t>(a)])];
      if (!r)
        fail_field(d_.file(e.at), e.at.line, e.at.card, 4, "X1",
                   fmt::format("the vector is in GA's displacement frame, which is undefined at GRID {} (on the frame's "
                               "axis; allowed: OFFT = BGG for a vector in basic, or a G0 node)",
                               e.ga.id));
      v = r->transpose() * v;
    }
    const Vector3 ex = (xb - xa) / length;
    const Vector3 z = ex.cross(v);
    if (!(z.norm() > 1e-8 * v.norm()))
      fail_field(d_.file(e.at), e.at.line, e.at.card, 4, "X1/G0",
                 fmt::format("the orientation ({:.4g}, {:.4g}, {:.4g}) is parallel to the element axis (allowed: a "
                             "vector or G0 node off the axis)",
                             v.x(), v.y(), v.z()));
    const Vector3 o = z.normalized();
    const auto key = std::make_tuple(it->second, o.x(), o.y(), o.z());
    auto sec = sections.find(key);
    if (sec == sections.end()) {
      BeamSection s;
      const double l2 = s_.length * s_.length;
      s.area = p.area * l2;
      s.iz = p.i1 * l2 * l2;
      s.iy = p.i2 * l2 * l2;
      s.torsion = p.torsion * l2 * l2;
      s.theory = p.shear ? BeamTheory::Timoshenko : BeamTheory::EulerBernoulli;
      if (p.shear) {
        s.shear_factor_y = p.k1;
        s.shear_factor_z = p.k2;
      }
      s.orientation = o;
      s.material = mat;
      m_.beam_sections.push_back(s);
      sec = sections.emplace(key, static_cast<int>(m_.beam_sections.size()) - 1).first;
    }
    m_.beams.push_back({{a, b}, sec->second});
  }
}

void Builder::rods() {
  std::map<std::tuple<long long, long long, double, double>, int> sections;  // (pid or 0, mid, A, J)
  for (const RodRec& e : d_.rods) {
    Ref mid = e.mid;
    double area = e.area, torsion = e.torsion;
    long long pid = 0;
    Origin mat_owner = e.at;
    if (!e.inline_section) {
      const auto it = line_prop_.find(e.pid.id);
      if (it == line_prop_.end() || d_.line_props[it->second].bar) missing_property(e.at, e.pid, "PID", "a PROD");
      const LinePropRec& p = d_.line_props[it->second];
      mid = p.mid;
      area = p.area;
      torsion = p.torsion;
      pid = p.pid;
      mat_owner = p.at;
    }
    const int mat = material(mat_owner, mid, "MID");
    const int a = node(e.at, e.g1, "G1"), b = node(e.at, e.g2, "G2");
    connected_[static_cast<std::size_t>(a)] = connected_[static_cast<std::size_t>(b)] = true;
    if (!((m_.nodes[static_cast<std::size_t>(b)] - m_.nodes[static_cast<std::size_t>(a)]).norm() > 0))
      fail_card(d_.file(e.at), e.at.line, e.at.card,
                fmt::format("element {} has zero length (GRIDs {} and {} coincide; allowed: distinct positions)", e.eid,
                            e.g1.id, e.g2.id));
    const auto key = std::make_tuple(pid, mid.id, area, torsion);
    auto sec = sections.find(key);
    if (sec == sections.end()) {
      BeamSection s;
      s.rod = true;
      s.area = area * s_.length * s_.length;
      s.torsion = torsion * std::pow(s_.length, 4);
      s.iy = s.iz = 0;
      s.material = mat;
      m_.beam_sections.push_back(s);
      sec = sections.emplace(key, static_cast<int>(m_.beam_sections.size()) - 1).first;
    }
    m_.beams.push_back({{a, b}, sec->second});
  }
}

void Builder::springs() {
  for (const ElasRec& e : d_.springs) {
    double k = e.k;
    if (!e.inline_k) {
      const auto it = pelas_.find(e.pid.id);
      if (it == pelas_.end()) missing_property(e.at, e.pid, "PID", "a PELAS");
      k = d_.pelas[it->second].k;
      if (d_.pelas[it->second].damping) damping_cards_.insert("PELAS");
    } else if (e.damping) {
      damping_cards_.insert("CELAS2");
    }
    int dof[2] = {-1, -1}, sign[2] = {1, 1};
    bool rotation[2] = {false, false};
    const Ref* g[2] = {&e.g1, &e.g2};
    const Ref* c[2] = {&e.c1, &e.c2};
    for (int s = 0; s < 2; ++s) {
      if (g[s]->id == 0) continue;
      const int n = node(e.at, *g[s], s == 0 ? "G1" : "G2");
      connected_[static_cast<std::size_t>(n)] = true;
      const int comp = global_component(n, static_cast<int>(c[s]->id) - 1, sign[s], at(e.at, *c[s], s == 0 ? "C1" : "C2"));
      dof[s] = kDofPerNode * n + comp;
      rotation[s] = comp >= 3;
    }
    if (dof[0] >= 0 && dof[1] >= 0) {
      if (rotation[0] != rotation[1])
        at(e.at, e.c2, "C2").fail("the spring joins a translation to a rotation (allowed: two translations or two rotations)");
      if (sign[0] != sign[1])
        at(e.at, e.c2, "C2").fail("the two components point in opposite global directions through their CD frames: pdamp's "
                                  "scalar springs act on u1 - u2 of global components (allowed: CD frames whose axes agree)");
      if (dof[0] == dof[1]) at(e.at, e.c2, "C2").fail("the spring joins a DOF to itself");
    }
    const bool rot = dof[0] >= 0 ? rotation[0] : rotation[1];
    const double scale = rot ? s_.force * s_.length : s_.force / s_.length;
    if (dof[0] < 0) std::swap(dof[0], dof[1]);
    if (!std::isfinite(k * scale))
      fail_card(d_.file(e.at), e.at.line, e.at.card, fmt::format("element {}: the stiffness in SI units overflows a double", e.eid));
    m_.dof_springs.push_back({dof[0], dof[1], k * scale});
  }
}

void Builder::masses() {
  for (const Conm2Rec& c : d_.masses) {
    const int n = node(c.at, c.g, "G");
    const Vector3 xn = m_.nodes[static_cast<std::size_t>(n)];
    Vector3 offset;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();  // rows: CID axes in basic
    if (c.cid.id == -1) {
      offset = c.x * s_.length - xn;
    } else {
      if (c.cid.id != 0) {
        if (!cs_.has(c.cid.id)) at(c.at, c.cid, "CID").fail(fmt::format("coordinate system {} is not defined", c.cid.id));
        const auto axes = cs_.axes_at(c.cid.id, xn);
        if (!axes)
          at(c.at, c.cid, "CID").fail(fmt::format("GRID {} lies on the axis of coordinate system {}, where its directions "
                                                  "are undefined (allowed: CID = 0 or -1 there)",
                                                  c.g.id, c.cid.id));
        r = *axes;
      }
      offset = r.transpose() * (c.x * s_.length);
    }
    const auto& in = c.inertia;
    Eigen::Matrix3d j;
    j << in[0], -in[1], -in[3], -in[1], in[2], -in[4], -in[3], -in[4], in[5];
    j = r.transpose() * j * r * (s_.mass * s_.length * s_.length);
    if (!std::isfinite(c.m * s_.mass) || !j.allFinite() || !offset.allFinite())
      fail_card(d_.file(c.at), c.at.line, "CONM2", fmt::format("element {}: the mass, offset or inertia in SI units overflows a double", c.eid));
    PointMass pm;
    pm.nodes = {n};
    pm.position = xn + offset;
    pm.transform = Eigen::MatrixXd::Identity(6, 6);
    pm.transform.block<3, 3>(0, 3) = -skew(offset);
    pm.inertia.setZero();
    pm.inertia.diagonal().head<3>().setConstant(c.m * s_.mass);
    pm.inertia.block<3, 3>(3, 3) = j;
    m_.point_masses.push_back(std::move(pm));
  }
}

void Builder::links() {
  for (const Rbe2Rec& r : d_.rbe2) {
    const int gn = node(r.at, r.gn, "GN");
    connected_[static_cast<std::size_t>(gn)] = true;
    std::map<ComponentMask, RigidLink> by_mask;
    for (const Ref& g : r.gm) {
      const int n = node(r.at, g, "GM");
      connected_[static_cast<std::size_t>(n)] = true;
      const ComponentMask c = global_mask(n, r.cm, at(r.at, r.cm_field, "CM"));
      RigidLink& l = by_mask[c];
      l.independent = gn;
      l.components = c;
      if (std::find(l.dependent.begin(), l.dependent.end(), n) != l.dependent.end())
        at(r.at, g, "GM").fail(fmt::format("GRID {} is listed twice (allowed: distinct dependent nodes)", g.id));
      l.dependent.push_back(n);
    }
    for (auto& [mask, l] : by_mask) m_.rigid_links.push_back(std::move(l));
  }
  for (const Rbe3Rec& r : d_.rbe3) {
    InterpolationLink l;
    l.reference = node(r.at, r.ref, "REFGRID");
    connected_[static_cast<std::size_t>(l.reference)] = true;
    l.reference_components = global_mask(l.reference, r.refc, at(r.at, r.refc_field, "REFC"));
    for (const Rbe3Rec::Group& grp : r.groups)
      for (const Ref& g : grp.nodes) {
        const int n = node(r.at, g, "G");
        if (n == l.reference)
          at(r.at, g, "G").fail(fmt::format("GRID {} is the reference node (allowed: independent nodes other than REFGRID)", g.id));
        connected_[static_cast<std::size_t>(n)] = true;
        l.nodes.push_back(n);
        l.weights.push_back(grp.weight);
        l.node_components.push_back(global_mask(n, grp.c, at(r.at, grp.c_field, "C")));
      }
    m_.interpolation_links.push_back(std::move(l));
  }
}

void Builder::constraints() {
  // Per set: (node, global components).
  std::map<long long, std::vector<std::pair<int, ComponentMask>>> sets;
  std::vector<long long> sorted_ids(m_.node_labels.begin(), m_.node_labels.end());  // ascending (nodes are sorted)
  long long skipped = 0;
  for (const SpcRec& s : d_.spcs) {
    auto& set = sets[s.sid];
    const auto add = [&](int n) {
      set.emplace_back(n, global_mask(n, s.c, at(s.at, s.c_field, "C")));
    };
    if (s.range) {
      const auto lo = std::lower_bound(sorted_ids.begin(), sorted_ids.end(), s.g.id);
      const auto hi = std::upper_bound(sorted_ids.begin(), sorted_ids.end(), s.last);
      for (auto it = lo; it < hi; ++it) add(static_cast<int>(it - sorted_ids.begin()));
      skipped += (s.last - s.g.id + 1) - (hi - lo);
    } else {
      add(node(s.at, s.g, "G"));
    }
  }
  if (skipped > 0)
    out_.report.warnings.push_back(
        fmt::format("SPC1 THRU ranges: {} ids have no GRID and were skipped (as Nastran does)", skipped));
  std::map<long long, std::vector<long long>> adds;
  for (const SpcAddRec& a : d_.spcadds) {
    if (sets.count(a.sid) || adds.count(a.sid))
      fail_field(d_.file(a.at), a.at.line, "SPCADD", 0, "SID",
                 fmt::format("set {} is already defined by an SPC, SPC1 or SPCADD (allowed: a new set id)", a.sid));
    for (const Ref& r : a.sets) {
      if (!sets.count(r.id))
        at(a.at, r, "S").fail(fmt::format("SPC set {} is not defined (allowed: the id of an SPC or SPC1 set)", r.id));
      adds[a.sid].push_back(r.id);
    }
  }
  const auto node_set = [&](const std::vector<long long>& ids) {
    std::vector<int> nodes;
    for (long long id : ids)
      for (const auto& [n, c] : sets[id]) nodes.push_back(n);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
  };
  for (const auto& [sid, entries] : sets) m_.node_sets[fmt::format("spc{}", sid)] = node_set({sid});
  for (const auto& [sid, ids] : adds) m_.node_sets[fmt::format("spc{}", sid)] = node_set(ids);
  std::vector<long long> applied;
  if (d_.spc_selected != 0) {
    if (sets.count(d_.spc_selected)) applied = {d_.spc_selected};
    else if (adds.count(d_.spc_selected)) applied = adds[d_.spc_selected];
    else
      throw InputError(fmt::format("{}:{}: case control SPC = {}: no SPC, SPC1 or SPCADD set {} in the bulk data", d_.files[0],
                                   d_.spc_selected_line, d_.spc_selected, d_.spc_selected));
  } else {
    for (const auto& [sid, entries] : sets) applied.push_back(sid);
    if (applied.size() > 1)
      out_.report.warnings.push_back(fmt::format(
          "SPC sets {} are all applied (no case control SPC = n selects one; each is also the node set spc<n>)",
          fmt::join(applied, ", ")));
  }
  for (long long sid : applied)
    for (const auto& [n, c] : sets[sid])
      for (int k = 0; k < kDofPerNode; ++k)
        if (c & (1u << k)) m_.fixed[static_cast<std::size_t>(kDofPerNode * n + k)] = true;
}

void Builder::connectivity() {
  for (const Conm2Rec& c : d_.masses) {
    const int n = grid_.at(c.g.id);
    if (!connected_[static_cast<std::size_t>(n)])
      at(c.at, c.g, "G").fail(fmt::format("GRID {} is on no element, spring or rigid element: the mass would float free "
                                          "(allowed: a node of the structure)",
                                          c.g.id));
  }
  std::vector<long long> loose;
  for (std::size_t n = 0; n < connected_.size(); ++n)
    if (!connected_[n] && !orientation_node_[n]) loose.push_back(m_.node_labels[n]);
  if (!loose.empty()) {
    const std::size_t shown = std::min<std::size_t>(loose.size(), 8);
    out_.report.warnings.push_back(fmt::format(
        "{} GRID{} on no element, spring or rigid element (ids {}{}): no part of the dynamics", loose.size(),
        loose.size() == 1 ? " is" : "s are", fmt::join(loose.begin(), loose.begin() + static_cast<std::ptrdiff_t>(shown), ", "),
        loose.size() > shown ? ", ..." : ""));
  }
}

void Builder::ignored_warning() {
  if (d_.ignored_counts.empty()) return;
  std::vector<std::string> parts;
  for (const auto& [name, n] : d_.ignored_counts) parts.push_back(fmt::format("{} {}", name, n));
  out_.report.warnings.push_back(
      fmt::format("cards not read (left out of the model): {}", fmt::join(parts, ", ")));
}

ImportedMesh Builder::build() {
  out_.report.file = d_.files[0];
  out_.report.format = MeshFormat::Nastran;
  out_.report.units = units_;
  out_.report.card_counts = d_.read_counts;
  out_.report.ignored_counts = d_.ignored_counts;
  for (std::size_t i = 0; i < d_.pshells.size(); ++i) pshell_.emplace(d_.pshells[i].pid, i);
  for (std::size_t i = 0; i < d_.line_props.size(); ++i) line_prop_.emplace(d_.line_props[i].pid, i);
  for (std::size_t i = 0; i < d_.pelas.size(); ++i) pelas_.emplace(d_.pelas[i].pid, i);
  for (std::size_t i = 0; i < d_.mat1.size(); ++i) mat1_.emplace(d_.mat1[i].mid, i);
  nodes();
  shells();
  bars();
  rods();
  springs();
  links();
  masses();
  constraints();
  connectivity();
  ignored_warning();
  if (!mid3_blank_.empty())
    out_.report.warnings.push_back(fmt::format(
        "PSHELL {}: MID3 blank (Nastran: no transverse shear flexibility); pdamp's shells include transverse shear, a "
        "difference of order (thickness / span)^2 in the frequencies",
        fmt::join(mid3_blank_, ", ")));
  if (pbarl_used_)
    out_.report.warnings.push_back(
        "PBARL sections are read without transverse shear flexibility (Euler-Bernoulli, as PBAR with K1 and K2 blank)");
  if (!damping_cards_.empty())
    out_.report.warnings.push_back(fmt::format(
        "structural damping coefficients GE ({}) are not modelled; give the damping in structure.damping",
        fmt::join(damping_cards_, ", ")));
  m_.validate();
  return std::move(out_);
}

}  // namespace

ImportedMesh build_model(const Deck& deck, UnitSystem units) { return Builder(deck, units).build(); }

}  // namespace pdamp::fem::mesh::nastran
