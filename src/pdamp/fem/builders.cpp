#include "pdamp/fem/builders.hpp"

#include <fmt/format.h>

#include "pdamp/core/error.hpp"

namespace pdamp::fem {

Model build_rectangular_plate(const PlateSpec& s) {
  if (!(s.length > 0) || !(s.width > 0)) throw InputError("plate: length and width must be > 0");
  if (!(s.thickness > 0)) throw InputError(fmt::format("plate: thickness {} m; must be > 0", s.thickness));
  if (s.elements_x < 1 || s.elements_y < 1) throw InputError("plate: at least one element along each side");
  Model m;
  m.add_material(s.material);
  m.shell_sections.push_back({s.thickness, 0});
  const int nx = s.elements_x, ny = s.elements_y;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.add_node(s.origin + Vector3(s.length * i / nx, s.width * j / ny, 0.0));
  const auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (!s.triangles) {
        m.shells.push_back({{a, b, c, d}, 0});
      } else if ((i + j) % 2 == 0) {
        m.triangles.push_back({{a, b, c}, 0});
        m.triangles.push_back({{a, c, d}, 0});
      } else {
        m.triangles.push_back({{a, b, d}, 0});
        m.triangles.push_back({{b, c, d}, 0});
      }
    }
  auto& all = m.node_sets["all"];
  for (int n = 0; n < m.num_nodes(); ++n) all.push_back(n);
  for (int j = 0; j <= ny; ++j) {
    m.node_sets["x_min"].push_back(id(0, j));
    m.node_sets["x_max"].push_back(id(nx, j));
  }
  for (int i = 0; i <= nx; ++i) {
    m.node_sets["y_min"].push_back(id(i, 0));
    m.node_sets["y_max"].push_back(id(i, ny));
  }
  for (PlateEdge e : s.clamped) {
    switch (e) {
      case PlateEdge::XMin: m.clamp("x_min"); break;
      case PlateEdge::XMax: m.clamp("x_max"); break;
      case PlateEdge::YMin: m.clamp("y_min"); break;
      case PlateEdge::YMax: m.clamp("y_max"); break;
    }
  }
  m.frame.defined = true;
  m.frame.kind = ModelFrame::Kind::Plate;
  m.frame.origin = s.origin + Vector3(0, 0.5 * s.width, 0);
  m.frame.axis = s.length >= s.width ? Vector3::UnitX() : Vector3::UnitY();
  if (s.length < s.width) m.frame.origin = s.origin + Vector3(0.5 * s.length, 0, 0);
  m.frame.normal = Vector3::UnitZ();
  return m;
}

Model build_straight_beam(const BeamSpec& s) {
  if (!(s.length > 0)) throw InputError("beam: length must be > 0");
  if (s.elements < 1) throw InputError("beam: at least one element");
  if (!(s.direction.norm() > 0)) throw InputError("beam: direction must not be the zero vector");
  Model m;
  m.add_material(s.material);
  BeamSection sec = s.section;
  sec.material = 0;
  m.beam_sections.push_back(sec);
  const Vector3 d = s.direction.normalized();
  for (int i = 0; i <= s.elements; ++i) m.add_node(s.start + d * (s.length * i / s.elements));
  for (int i = 0; i < s.elements; ++i) m.beams.push_back({{i, i + 1}, 0});
  m.node_sets["start"] = {0};
  m.node_sets["end"] = {s.elements};
  auto& all = m.node_sets["all"];
  for (int n = 0; n < m.num_nodes(); ++n) all.push_back(n);
  if (s.clamp_start) m.clamp("start");
  if (s.clamp_end) m.clamp("end");
  m.validate();
  m.frame.defined = true;
  m.frame.kind = ModelFrame::Kind::Beam;
  m.frame.origin = s.start;
  m.frame.axis = d;
  Vector3 z = sec.orientation - sec.orientation.dot(d) * d;
  m.frame.normal = z.normalized();
  return m;
}

Model build_sdof(const SdofSpec& s) {
  if (!(s.mass > 0)) throw InputError("sdof: mass must be > 0");
  if (!(s.stiffness >= 0)) throw InputError("sdof: stiffness must be >= 0");
  if (s.axis < 0 || s.axis > 2) throw InputError("sdof: axis must be 0 (x), 1 (y) or 2 (z)");
  Model m;
  m.add_node(s.position);
  for (int c = 0; c < 3; ++c) m.dof_mass.emplace_back(c, s.mass);
  m.dof_stiffness.emplace_back(s.axis, s.stiffness);
  for (int c = 0; c < 6; ++c)
    if (c != s.axis) m.fix_dof(0, c);
  m.node_sets["all"] = {0};
  m.frame.defined = true;
  m.frame.kind = ModelFrame::Kind::Sdof;
  m.frame.origin = s.position;
  m.frame.axis = Vector3::Unit(s.axis);
  m.frame.normal = Vector3::Unit(s.axis);
  return m;
}

}  // namespace pdamp::fem
