#include "pdamp/fem/model.hpp"

#include <fmt/format.h>

#include <cmath>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/element_quality.hpp"

namespace pdamp::fem {

int Model::add_node(const Vector3& x) {
  nodes.push_back(x);
  fixed.resize(static_cast<std::size_t>(num_dofs()), false);
  return num_nodes() - 1;
}

int Model::add_material(const Material& m) {
  materials.push_back(m);
  return static_cast<int>(materials.size()) - 1;
}

void Model::fix_dof(int node, int component) {
  fixed.resize(static_cast<std::size_t>(num_dofs()), false);
  fixed.at(static_cast<std::size_t>(kDofPerNode * node + component)) = true;
}

void Model::clamp(const std::string& node_set) {
  const auto it = node_sets.find(node_set);
  if (it == node_sets.end()) throw InputError(fmt::format("clamp: no node set named '{}'", node_set));
  if (it->second.empty()) throw InputError(fmt::format("clamp: node set '{}' holds no node", node_set));
  for (int n : it->second)
    for (int c = 0; c < kDofPerNode; ++c) fix_dof(n, c);
}

void Model::validate() const {
  const auto check_node = [&](int n, const char* what, std::size_t e) {
    if (n < 0 || n >= num_nodes())
      throw InputError(fmt::format("model: {} {} refers to node {} (the model has {})", what, e, n, num_nodes()));
  };
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const Material& m = materials[i];
    if (!(m.youngs_modulus > 0) || !(m.density > 0) || !(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
      throw InputError(fmt::format("model: material {} needs E > 0, density > 0 and -1 < nu < 0.5", i));
  }
  for (std::size_t i = 0; i < shell_sections.size(); ++i)
    if (!(shell_sections[i].thickness > 0))
      throw InputError(fmt::format("model: shell section {} has thickness {} m; must be > 0", i,
                                   shell_sections[i].thickness));
  for (std::size_t i = 0; i < beam_sections.size(); ++i) {
    const BeamSection& s = beam_sections[i];
    if (s.rod) {
      if (!(s.area > 0 && s.torsion >= 0))
        throw InputError(fmt::format("model: rod section {} needs A > 0 and J >= 0", i));
    } else if (!(s.area > 0 && s.iy > 0 && s.iz > 0 && s.torsion > 0)) {
      throw InputError(fmt::format("model: beam section {} needs A, Iy, Iz, J > 0", i));
    }
  }
  for (std::size_t e = 0; e < shells.size(); ++e) {
    for (int n : shells[e].nodes) check_node(n, "shell element", e);
    if (shells[e].section < 0 || shells[e].section >= static_cast<int>(shell_sections.size()))
      throw InputError(fmt::format("model: shell element {} has no section", e));
  }
  for (std::size_t e = 0; e < beams.size(); ++e) {
    for (int n : beams[e].nodes) check_node(n, "beam element", e);
    if (beams[e].section < 0 || beams[e].section >= static_cast<int>(beam_sections.size()))
      throw InputError(fmt::format("model: beam element {} has no section", e));
    if (beams[e].nodes[0] == beams[e].nodes[1])
      throw InputError(fmt::format("model: beam element {} joins node {} to itself", e, beams[e].nodes[0]));
  }
  for (std::size_t e = 0; e < triangles.size(); ++e) {
    const auto& t = triangles[e].nodes;
    for (int n : t) check_node(n, "triangular shell element", e);
    if (triangles[e].section < 0 || triangles[e].section >= static_cast<int>(shell_sections.size()))
      throw InputError(fmt::format("model: triangular shell element {} has no section", e));
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      throw InputError(fmt::format("model: triangular shell element {} uses one node twice", e));
  }
  for (std::size_t i = 0; i < springs.size(); ++i) check_node(springs[i].node, "spring", i);
  for (std::size_t i = 0; i < dof_springs.size(); ++i) {
    const DofSpring& s = dof_springs[i];
    if (s.dof_a < 0 || s.dof_a >= num_dofs() || s.dof_b >= num_dofs())
      throw InputError(fmt::format("model: scalar spring {} refers to DOF {} / {} (the model has {})", i, s.dof_a, s.dof_b, num_dofs()));
    if (s.dof_a == s.dof_b)
      throw InputError(fmt::format("model: scalar spring {} joins DOF {} to itself", i, s.dof_a));
    if (!(s.stiffness >= 0) || !std::isfinite(s.stiffness))
      throw InputError(fmt::format("model: scalar spring {} has stiffness {}; allowed: >= 0", i, s.stiffness));
  }
  for (std::size_t i = 0; i < rigid_links.size(); ++i) {
    check_node(rigid_links[i].independent, "rigid link", i);
    for (int n : rigid_links[i].dependent) check_node(n, "rigid link", i);
  }
  for (std::size_t i = 0; i < interpolation_links.size(); ++i) {
    check_node(interpolation_links[i].reference, "interpolation link", i);
    for (int n : interpolation_links[i].nodes) check_node(n, "interpolation link", i);
  }
  if (!node_labels.empty() && node_labels.size() != nodes.size())
    throw InputError(fmt::format("model: {} node labels for {} nodes", node_labels.size(), nodes.size()));
  for (std::size_t i = 0; i < point_masses.size(); ++i)
    for (int n : point_masses[i].nodes) check_node(n, "point mass", i);
  for (const auto& [name, set] : node_sets)
    for (int n : set)
      if (n < 0 || n >= num_nodes()) throw InputError(fmt::format("model: node set '{}' refers to node {}", name, n));
  refuse_degenerate_elements(*this);
}

}  // namespace pdamp::fem
