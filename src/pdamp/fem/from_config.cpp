#include "pdamp/fem/from_config.hpp"

#include <fmt/format.h>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/beam3d.hpp"
#include "pdamp/fem/builders.hpp"
#include "pdamp/fem/locate.hpp"
#include "pdamp/fem/mesh/gmsh_reader.hpp"
#include "pdamp/fem/mesh/group_sections.hpp"
#include "pdamp/fem/mesh/nastran_reader.hpp"
#include "pdamp/fem/element_quality.hpp"

namespace pdamp::fem {

namespace {

Vector3 v3(const Vec3& v) { return {v.x, v.y, v.z}; }

// Re-throws an InputError from the model code with the configuration's file:line: key prefix.
template <typename F>
auto with_origin(const std::string& origin, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", origin, e.what()));
  }
}

BeamSection beam_section(const config::BeamSectionConfig& c, double poisson_ratio) {
  using Shape = config::BeamSectionConfig::Shape;
  BeamSection s = c.shape == Shape::Circle ? circular_section(c.diameter, poisson_ratio)
                                           : rectangular_section(c.width, c.height, poisson_ratio);
  s.orientation = v3(c.orientation);
  s.theory = c.theory == config::BeamSectionConfig::Theory::Timoshenko ? BeamTheory::Timoshenko
                                                                       : BeamTheory::EulerBernoulli;
  return s;
}

Material material_of(const config::FeMaterialConfig& m) { return {m.youngs_modulus, m.poisson_ratio, m.density}; }

// kind = "mesh": the reader of the file's format, then the case file's group properties.
mesh::ImportedMesh read_mesh(const config::FeModelConfig& fe) {
  const config::MeshConfig& c = fe.mesh;
  const mesh::UnitSystem units =
      c.units == config::MeshConfig::Units::MmTonneSecond ? mesh::UnitSystem::MmTonneSecond : mesh::UnitSystem::SI;
  switch (c.format) {
    case config::MeshConfig::Format::Gmsh: {
      std::vector<mesh::GroupProperties> groups;
      for (const auto& g : c.groups) {
        mesh::GroupProperties p;
        p.name = g.name;
        p.origin = g.origin;
        p.material = material_of(g.material.value_or(fe.material));
        p.thickness = g.thickness;
        if (g.beam) p.beam = beam_section(*g.beam, p.material.poisson_ratio);
        groups.push_back(p);
      }
      return with_origin(c.origin, [&] { return mesh::apply_group_properties(mesh::read_gmsh_file(c.path, units), groups); });
    }
    case config::MeshConfig::Format::Nastran:
      return with_origin(c.origin, [&] { return mesh::read_nastran_file(c.path, units); });
  }
  throw InputError(fmt::format("{}: unknown mesh format", c.origin));
}

Model build_geometry(const config::StructureConfig& c, BuiltStructure& out) {
  const auto& fe = c.fe;
  const Material mat = material_of(fe.material);
  using Kind = config::StructureKind;
  switch (c.kind) {
    case Kind::Plate: {
      PlateSpec s;
      s.length = fe.plate.length;
      s.width = fe.plate.width;
      s.thickness = fe.plate.thickness;
      s.elements_x = fe.plate.elements_x;
      s.elements_y = fe.plate.elements_y;
      s.material = mat;
      s.origin = v3(fe.plate.origin);
      using Edge = config::PlateConfig::Edge;
      switch (fe.plate.clamped_edge) {
        case Edge::XMin: s.clamped = {PlateEdge::XMin}; break;
        case Edge::XMax: s.clamped = {PlateEdge::XMax}; break;
        case Edge::YMin: s.clamped = {PlateEdge::YMin}; break;
        case Edge::YMax: s.clamped = {PlateEdge::YMax}; break;
        case Edge::None: break;
      }
      out.source = fmt::format("built-in plate {:g} x {:g} x {:g} m, {} x {} MITC4 shells (SI)", s.length, s.width,
                               s.thickness, s.elements_x, s.elements_y);
      return build_rectangular_plate(s);
    }
    case Kind::Beam: {
      BeamSpec s;
      s.start = v3(fe.beam.start);
      s.direction = v3(fe.beam.direction);
      s.length = fe.beam.length;
      s.elements = fe.beam.elements;
      s.material = mat;
      s.section = beam_section(fe.beam.section, mat.poisson_ratio);
      using End = config::BeamConfig::End;
      s.clamp_start = fe.beam.clamped_end == End::Start || fe.beam.clamped_end == End::Both;
      s.clamp_end = fe.beam.clamped_end == End::End || fe.beam.clamped_end == End::Both;
      out.source = fmt::format("built-in beam {:g} m, {} elements (SI)", s.length, s.elements);
      return build_straight_beam(s);
    }
    case Kind::Sdof: {
      SdofSpec s;
      s.mass = fe.sdof.mass;
      s.stiffness = fe.sdof.stiffness;
      s.axis = fe.sdof.axis;
      s.position = v3(fe.sdof.position);
      out.source = "built-in single-DOF oscillator (SI)";
      return build_sdof(s);
    }
    case Kind::Mesh: {
      mesh::ImportedMesh m = read_mesh(fe);
      const mesh::ImportReport& r = m.report;
      std::string counts;
      for (const auto& [card, n] : r.card_counts) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, card);
      out.source = fmt::format("mesh {} ({}, units {}{}): {}", fe.mesh.file,
                               fe.mesh.format == config::MeshConfig::Format::Gmsh ? "gmsh" : "nastran",
                               mesh::unit_name(r.units), r.units == mesh::UnitSystem::SI ? "" : ", converted to SI",
                               counts);
      out.warnings = r.warnings;
      return std::move(m.model);
    }
    case Kind::Prescribed: break;
  }
  throw InputError("structure.kind = \"prescribed\" has no finite-element model; use plate, beam, sdof or mesh");
}

}  // namespace

BuiltStructure build_structure(const config::StructureConfig& c) {
  BuiltStructure out;
  out.model = build_geometry(c, out);
  Model& m = out.model;
  const auto& fe = c.fe;
  for (const auto& cl : fe.clamps) {
    with_origin(cl.origin, [&] {
      std::vector<int> nodes;
      if (cl.node_set) {
        const auto it = m.node_sets.find(*cl.node_set);
        if (it == m.node_sets.end()) {
          std::vector<std::string> names;
          for (const auto& [k, v] : m.node_sets) names.push_back(k);
          throw InputError(fmt::format("no node set '{}'; allowed: {}", *cl.node_set, fmt::join(names, " | ")));
        }
        nodes = it->second;
      } else if (cl.sphere_center) {
        nodes = nodes_within(m, v3(*cl.sphere_center), cl.sphere_radius);
        if (nodes.empty())
          throw InputError(fmt::format("the clamp sphere of radius {:g} m about ({:g}, {:g}, {:g}) m holds no node",
                                       cl.sphere_radius, cl.sphere_center->x, cl.sphere_center->y, cl.sphere_center->z));
      } else {
        const Vector3 lo = v3(*cl.box_min), hi = v3(*cl.box_max);
        for (int n = 0; n < m.num_nodes(); ++n) {
          const Vector3& x = m.nodes[static_cast<std::size_t>(n)];
          if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) nodes.push_back(n);
        }
        if (nodes.empty())
          throw InputError(fmt::format("the clamp box [{:g}, {:g}, {:g}] - [{:g}, {:g}, {:g}] m holds no node", lo.x(), lo.y(),
                                       lo.z(), hi.x(), hi.y(), hi.z()));
      }
      for (int n : nodes)
        for (int d = 0; d < kDofPerNode; ++d) m.fix_dof(n, d);
      out.notes.push_back(fmt::format("clamp: {} node(s) fixed", nodes.size()));
      return 0;
    });
  }
  for (std::size_t i = 0; i < fe.point_masses.size(); ++i) {
    const auto& p = fe.point_masses[i];
    const AttachmentReport r = with_origin(p.origin, [&] {
      return add_point_mass(m, v3(p.position), p.mass, v3(p.rotary_inertia),
                            p.distributed ? MassAttachment::Distributed : MassAttachment::NearestNode,
                            p.max_distance.value_or(-1.0));
    });
    out.notes.push_back(fmt::format("point mass {} ({:g} kg): {}", i, p.mass, r.describe()));
  }
  for (std::size_t i = 0; i < fe.springs.size(); ++i) {
    const auto& s = fe.springs[i];
    Vector6 k;
    k << s.stiffness.x, s.stiffness.y, s.stiffness.z, s.rotational_stiffness.x, s.rotational_stiffness.y,
        s.rotational_stiffness.z;
    const AttachmentReport r = with_origin(s.origin, [&] { return add_ground_spring(m, v3(s.position), k, s.max_distance.value_or(-1.0)); });
    out.notes.push_back(fmt::format("spring {}: at node {} ({:.4g} m from the given point)", i, r.nodes.front(), r.distance));
  }
  ModalOptions& o = out.options;
  o.count = fe.modes.count;
  o.count_origin = fe.modes.count_origin;
  o.mass = fe.modes.lumped_mass ? MassKind::Lumped : MassKind::Consistent;
  if (fe.modes.damping_kind == config::FeModalConfig::Damping::Rayleigh) {
    o.damping.kind = DampingSpec::Kind::Rayleigh;
    o.damping.alpha = fe.modes.rayleigh_alpha;
    o.damping.beta = fe.modes.rayleigh_beta;
  } else {
    o.damping.kind = DampingSpec::Kind::Modal;
    o.damping.ratio = fe.modes.damping_ratio;
    o.damping.ratios = fe.modes.damping_ratios;
  }
  out.summary = describe_mass_and_extent(m, o.mass);
  if (!m.shells.empty() || !m.triangles.empty() || !m.beams.empty()) out.quality = describe(m, assess_quality(m));
  return out;
}

std::vector<std::string> describe_mass_and_extent(const Model& m, MassKind kind) {
  std::vector<std::string> lines;
  if (m.nodes.empty()) return lines;
  Vector3 lo = m.nodes.front(), hi = lo;
  for (const Vector3& x : m.nodes) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const Vector3 size = hi - lo;
  const Vector3 g = mass_centre(m, kind);
  lines.push_back(fmt::format("total mass {:.6g} kg, centre of gravity ({:.6g}, {:.6g}, {:.6g}) m", total_mass(m, kind),
                              g.x(), g.y(), g.z()));
  lines.push_back(fmt::format("bounding box ({:.6g}, {:.6g}, {:.6g}) - ({:.6g}, {:.6g}, {:.6g}) m, size {:.6g} x {:.6g} x "
                              "{:.6g} m",
                              lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), size.x(), size.y(), size.z()));
  return lines;
}

}  // namespace pdamp::fem
