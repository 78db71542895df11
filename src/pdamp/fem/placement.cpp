#include "pdamp/fem/placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/locate.hpp"
#include "pdamp/fem/material_probe.hpp"
#include "pdamp/fem/shell_mitc4.hpp"

namespace pdamp::fem {

namespace {

bool has_elements(const Model& m) { return !m.shells.empty() || !m.triangles.empty() || !m.beams.empty(); }

// The structure's normal at the located foot, oriented towards p.
Vector3 normal_at(const Model& model, const Location& loc, const Vector3& p) {
  auto node = [&](int n) { return model.nodes[static_cast<std::size_t>(n)]; };
  Vector3 n = Vector3::UnitZ();
  const Vector3 to_p = p - loc.foot;
  if (loc.kind == Location::Kind::Shell) {
    const auto& el = model.shells[static_cast<std::size_t>(loc.element)];
    n = shell_frame({node(el.nodes[0]), node(el.nodes[1]), node(el.nodes[2]), node(el.nodes[3])}).rotation.row(2).transpose();
  } else if (loc.kind == Location::Kind::Triangle) {
    const auto& el = model.triangles[static_cast<std::size_t>(loc.element)];
    n = (node(el.nodes[1]) - node(el.nodes[0])).cross(node(el.nodes[2]) - node(el.nodes[0])).normalized();
  } else if (loc.kind == Location::Kind::Beam) {
    const auto& el = model.beams[static_cast<std::size_t>(loc.element)];
    const auto& s = model.beam_sections[static_cast<std::size_t>(el.section)];
    const Vector3 ex = (node(el.nodes[1]) - node(el.nodes[0])).normalized();
    const Vector3 ez = (s.orientation - s.orientation.dot(ex) * ex).normalized();
    const Vector3 ey = ez.cross(ex);
    // The face of the section's equivalent rectangle (b_y, b_z) the point lies beyond.
    const double by = std::sqrt(12 * s.iz / s.area), bz = std::sqrt(12 * s.iy / s.area);
    n = std::abs(to_p.dot(ey)) / by > std::abs(to_p.dot(ez)) / bz ? ey : ez;
  } else if (to_p.norm() > 0) {
    n = to_p.normalized();
  }
  return n.dot(to_p) < 0 ? Vector3(-n) : n;
}

}  // namespace

bool in_material(const Model& model, const Vector3& x) { return MaterialProbe(model, x, 0.0).holder(x) >= 0; }

SurfaceMount measure_surface_mount(const Model& model, const CavityBody& body, int grid) {
  if (!has_elements(model)) throw InputError("the structure has no element to place a cavity on");
  SurfaceMount r;
  const Location loc = locate(model, body.center);
  r.foot = loc.foot;
  r.normal = normal_at(model, loc, body.center);
  r.centre_distance = loc.distance;
  const MaterialProbe probe(model, body.center, body.half.norm() + loc.distance);
  r.centre_in_material = probe.holder(body.center) >= 0;
  const Vector3& n = r.normal;
  for (const auto& [t0, t1] : probe.along(r.foot, n))
    if (t0 <= 0 && t1 >= 0) r.half_thickness = std::max(r.half_thickness, t1);
  // Grid axes across n, along the cavity axis most nearly across n (cells aligned with a box's face).
  int across = 0;
  (body.rotation.transpose() * n).cwiseAbs().minCoeff(&across);
  const Vector3 u = (body.rotation.col(across) - body.rotation.col(across).dot(n) * n).normalized();
  const Vector3 v = n.cross(u);
  const double su = body.support(u) * (1 - 1e-9), sv = body.support(v) * (1 - 1e-9);
  const double du = 2 * su / grid, dv = 2 * sv / grid;
  r.gap = std::numeric_limits<double>::infinity();
  // One line g + t n through the footprint, carrying `area` of it.
  auto visit = [&](const Vector3& g, const std::pair<double, double>& chord, double area) {
    r.footprint_area += area;
    const auto material = probe.along(g, n);
    if (material.empty()) {
      r.area_over_nothing += area;
      const auto [d, edge] = probe.overhang(g + chord.first * n, n);
      if (d > r.overhang) {
        r.overhang = d;
        r.overhang_point = g + chord.first * n;
        r.edge_point = edge;
      }
      return;
    }
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& [t0, t1] : material) {
      const double overlap = std::min(chord.second, t1) - std::max(chord.first, t0);
      if (overlap > r.penetration) {
        r.penetration = overlap;
        r.penetration_point = g + std::max(chord.first, t0) * n;
      }
      if (t0 < chord.first) top = std::max(top, t1);
    }
    if (std::isfinite(top)) r.gap = std::min(r.gap, chord.first - top);
  };
  // The grid's cell centres carry the area (midpoint rule); its nodes, the shadow's edges
  // included, carry none but find the overhang and the gap at the edges.
  for (int i = 0; i <= 2 * grid; ++i)
    for (int j = 0; j <= 2 * grid; ++j) {
      const Vector3 g = body.center + (-su + i * 0.5 * du) * u + (-sv + j * 0.5 * dv) * v;
      if (const auto chord = body.chord(g, n)) visit(g, *chord, (i % 2 == 1 && j % 2 == 1) ? du * dv : 0.0);
    }
  // Lines of no area through the cavity's point nearest the structure (where the gap to a flat
  // surface is least: a tilted box's lowest edge) and through its outline across n in 8 grid
  // directions (the farthest overhang, to 1 - cos(pi / (8 grid)) of the cavity's reach).
  const Vector3 low = body.extreme_point(-n);
  visit(low, {0.0, 0.0}, 0.0);
  for (int k = 0; k < 8 * grid; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / (8 * grid);
    const Vector3 g = body.extreme_point(std::cos(a) * u + std::sin(a) * v);
    if (const auto chord = body.chord(g, n)) visit(g, *chord, 0.0);
  }
  return r;
}

BoreFit measure_bore_fit(const Model& model, const CavityBody& body, int per_edge) {
  if (!has_elements(model)) throw InputError("the structure has no element to bore a cavity in");
  const MaterialProbe probe(model, body.center, body.half.norm());
  BoreFit r;
  r.clearance = std::numeric_limits<double>::infinity();
  for (const Vector3& x : body.surface_points(per_edge)) {
    const auto c = probe.clearance(x);
    if (c.value < r.clearance) {
      r.clearance = c.value;
      r.where = x;
      r.boundary = c.boundary;
    }
  }
  return r;
}

std::string BoreRemoval::describe() const {
  return fmt::format("removes {:.4g} g of structure ({:.4g} mm^3) from {} element(s), least solid fraction {:.3f}; "
                     "{}",
                     1e3 * mass, 1e9 * volume, elements, least_solid_fraction,
                     stiffness ? "their moduli scaled by it too" : "stiffness kept (cavity.remove_stiffness = false)");
}

BoreRemoval remove_bore_material(Model& model, const CavityBody& body, bool stiffness, int grid) {
  if (!has_elements(model)) throw InputError("the structure has no element to bore a cavity in");
  const MaterialProbe probe(model, body.center, body.half.norm());
  const std::vector<Vector3> points = body.volume_points(grid);
  std::map<int, std::size_t> held;  // piece -> points
  for (const Vector3& x : points) {
    const int h = probe.holder(x);
    if (h >= 0) ++held[h];
  }
  BoreRemoval r;
  r.stiffness = stiffness;
  const double per_point = body.volume() / static_cast<double>(points.size());
  for (const auto& [index, count] : held) {
    const MaterialProbe::Piece& pc = probe.pieces()[static_cast<std::size_t>(index)];
    const double cut = per_point * static_cast<double>(count);
    // The wall left around a bore keeps s > 0; the floor only guards a grid count's rounding.
    const double s = std::max(1e-3, 1.0 - cut / pc.volume);
    int* section = nullptr;
    int material = 0;
    if (pc.kind == MaterialProbe::Piece::Kind::Beam) {
      section = &model.beams[static_cast<std::size_t>(pc.element)].section;
      material = model.beam_sections[static_cast<std::size_t>(*section)].material;
    } else {
      section = pc.kind == MaterialProbe::Piece::Kind::Quad ? &model.shells[static_cast<std::size_t>(pc.element)].section
                                                            : &model.triangles[static_cast<std::size_t>(pc.element)].section;
      material = model.shell_sections[static_cast<std::size_t>(*section)].material;
    }
    Material mat = model.materials[static_cast<std::size_t>(material)];
    r.volume += pc.volume * (1.0 - s);
    r.mass += mat.density * pc.volume * (1.0 - s);
    mat.density *= s;
    if (stiffness) mat.youngs_modulus *= s;
    const int new_material = model.add_material(mat);
    if (pc.kind == MaterialProbe::Piece::Kind::Beam) {
      BeamSection bs = model.beam_sections[static_cast<std::size_t>(*section)];
      bs.material = new_material;
      model.beam_sections.push_back(bs);
      *section = static_cast<int>(model.beam_sections.size()) - 1;
    } else {
      ShellSection ss = model.shell_sections[static_cast<std::size_t>(*section)];
      ss.material = new_material;
      model.shell_sections.push_back(ss);
      *section = static_cast<int>(model.shell_sections.size()) - 1;
    }
    ++r.elements;
    r.least_solid_fraction = std::min(r.least_solid_fraction, s);
  }
  return r;
}

}  // namespace pdamp::fem
