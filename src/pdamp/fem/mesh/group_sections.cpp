#include "pdamp/fem/mesh/group_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "pdamp/core/error.hpp"

namespace pdamp::fem::mesh {

namespace {

// The one group among `entity`'s physical groups for which `has` is true; -1 if none.
template <typename Has>
int pick(const GmshEntity& entity, const std::vector<GroupProperties>& groups, Has has, const char* what) {
  int found = -1;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (!has(groups[g])) continue;
    if (std::find(entity.groups.begin(), entity.groups.end(), groups[g].name) == entity.groups.end()) continue;
    if (found >= 0)
      throw InputError(fmt::format("{}: {} takes a {} from two groups, '{}' ({}) and '{}'; give it in one of them",
                                   groups[g].origin, entity.describe(), what, groups[static_cast<std::size_t>(found)].name,
                                   groups[static_cast<std::size_t>(found)].origin, groups[g].name));
    found = static_cast<int>(g);
  }
  return found;
}

}  // namespace

ImportedMesh apply_group_properties(GmshMesh in, const std::vector<GroupProperties>& groups) {
  ImportedMesh out = std::move(in.mesh);
  Model& m = out.model;
  // The case file and key come before this in the error line; the mesh's own name is enough here.
  const std::string file = std::filesystem::path(out.report.file).filename().string();

  std::set<std::string> known;
  for (const auto& e : in.shell_entities) known.insert(e.groups.begin(), e.groups.end());
  for (const auto& e : in.beam_entities) known.insert(e.groups.begin(), e.groups.end());
  for (const auto& [name, set] : m.node_sets) known.insert(name);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (!known.count(groups[g].name))
      throw InputError(fmt::format("{}: {} has no physical group '{}'; its groups: {}", groups[g].origin, file,
                                   groups[g].name, fmt::join(known, " | ")));
    for (std::size_t h = 0; h < g; ++h)
      if (groups[h].name == groups[g].name)
        throw InputError(fmt::format("{}: group '{}' is given twice (also at {})", groups[g].origin, groups[g].name,
                                     groups[h].origin));
  }

  m.materials.clear();
  std::vector<int> material_of(groups.size(), -1);
  const auto material = [&](int g) {
    auto& mat = material_of[static_cast<std::size_t>(g)];
    if (mat < 0) mat = m.add_material(groups[static_cast<std::size_t>(g)].material);
    return mat;
  };
  std::vector<bool> used(groups.size(), false);

  // Shells: every surface needs its thickness.
  for (std::size_t s = 0; s < in.shell_entities.size(); ++s) {
    const GmshEntity& e = in.shell_entities[s];
    const int g = pick(e, groups, [](const GroupProperties& p) { return p.thickness.has_value(); }, "thickness");
    if (g < 0)
      throw InputError(fmt::format("{}: {} has shell elements but no thickness: give one of its groups a "
                                   "[[structure.mesh.group]] with thickness and material",
                                   file, e.describe()));
    used[static_cast<std::size_t>(g)] = true;
    m.shell_sections[s] = ShellSection{*groups[static_cast<std::size_t>(g)].thickness, material(g)};
  }

  // Beams: curves with a beam section keep their lines; the others only name nodes.
  std::vector<int> new_section(in.beam_entities.size(), -1);
  std::vector<BeamSection> sections;
  for (std::size_t s = 0; s < in.beam_entities.size(); ++s) {
    const int g = pick(in.beam_entities[s], groups, [](const GroupProperties& p) { return p.beam.has_value(); },
                       "beam section");
    if (g < 0) continue;
    used[static_cast<std::size_t>(g)] = true;
    BeamSection b = *groups[static_cast<std::size_t>(g)].beam;
    b.material = material(g);
    new_section[s] = static_cast<int>(sections.size());
    sections.push_back(b);
  }
  std::vector<BeamElement> beams;
  std::size_t dropped = 0;
  for (const BeamElement& b : m.beams) {
    const int s = new_section[static_cast<std::size_t>(b.section)];
    if (s < 0) {
      ++dropped;
      continue;
    }
    beams.push_back({b.nodes, s});
  }
  m.beams = std::move(beams);
  m.beam_sections = std::move(sections);
  if (dropped > 0)
    out.report.warnings.push_back(fmt::format("{}: {} line element(s) on curves without a beam section are not "
                                              "elements (their nodes stay in their node sets)", file, dropped));

  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (used[g] || (!groups[g].thickness && !groups[g].beam)) continue;
    throw InputError(fmt::format("{}: group '{}' gives a {} but holds no {} element of {}", groups[g].origin,
                                 groups[g].name, groups[g].thickness ? "thickness" : "beam section",
                                 groups[g].thickness ? "triangle or quadrangle" : "line", file));
  }

  // Nodes in no element: held, so that they add no zero-stiffness DOF.
  std::vector<bool> in_element(m.nodes.size(), false);
  for (const auto& e : m.shells)
    for (int n : e.nodes) in_element[static_cast<std::size_t>(n)] = true;
  for (const auto& e : m.triangles)
    for (int n : e.nodes) in_element[static_cast<std::size_t>(n)] = true;
  for (const auto& e : m.beams)
    for (int n : e.nodes) in_element[static_cast<std::size_t>(n)] = true;
  std::size_t loose = 0;
  for (std::size_t n = 0; n < in_element.size(); ++n) {
    if (in_element[n]) continue;
    ++loose;
    for (int c = 0; c < kDofPerNode; ++c) m.fix_dof(static_cast<int>(n), c);
  }
  if (loose > 0)
    out.report.warnings.push_back(fmt::format("{}: {} node(s) belong to no shell or beam element and are held fixed "
                                              "(a physical point off the mesh?)", file, loose));
  if (m.shells.empty() && m.triangles.empty() && m.beams.empty())
    throw InputError(fmt::format("{}: the mesh has no shell or beam element", file));
  m.validate();
  return out;
}

}  // namespace pdamp::fem::mesh
