#pragma once
// Sections of a Gmsh mesh from the case file: a Gmsh file carries geometry and physical groups
// only, so the thickness of each shell surface, the section of each beam curve and their materials
// come from [[structure.mesh.group]] tables, one per physical group.
//
// Rules (each violation is one InputError line naming the group's origin in the case file):
//  - every surface's elements take the one group among the surface's physical groups that gives a
//    `thickness`; none or two is an error naming the surface and its groups;
//  - every curve's line elements become beams with the one group among its physical groups that
//    gives a beam section; a curve with none keeps its nodes in its node sets but has no elements
//    (a physical curve that only names a clamped edge or an attachment line), two is an error;
//  - a group names a physical group of the file, and a group with a thickness (a beam section)
//    must hold surface (curve) elements;
//  - nodes left in no element (an isolated physical point) have their six DOFs fixed, with a
//    warning, so that they cannot make the stiffness matrix singular.
#include <optional>
#include <string>
#include <vector>

#include "pdamp/fem/mesh/gmsh_reader.hpp"

namespace pdamp::fem::mesh {

struct GroupProperties {
  std::string name;    // physical group name
  std::string origin;  // "file:line: structure.mesh.group[i]" for messages
  Material material;
  std::optional<double> thickness;  // m: the group's surfaces are shells
  std::optional<BeamSection> beam;  // its curves are beams (material index set here)
};

ImportedMesh apply_group_properties(GmshMesh mesh, const std::vector<GroupProperties>& groups);

}  // namespace pdamp::fem::mesh
