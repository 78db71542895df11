#pragma once
// Gmsh mesh reader: the .msh 4.1 format, ASCII and binary (little-endian, size_t of 4 or 8
// bytes), written by `gmsh -2 part.geo -format msh41 [-bin]`.
//
// Sections read: $MeshFormat, $PhysicalNames, $Entities (the physical groups of every point,
// curve and surface), $Nodes, $Elements. Other sections ($NodeData, $Periodic, ...) are skipped and
// listed in the report; a partitioned mesh ($PartitionedEntities) is refused.
// Elements: 2-node lines (type 1), 3-node triangles (2), 4-node quadrangles (3), points (15).
// Higher-order and solid elements are refused with the element type named.
//
// What the result holds (units: coordinates times unit_scale(units).length, so SI):
//  - nodes in file order, with the file's node tags as node_labels;
//  - quadrangles as Model::shells, triangles as Model::triangles, lines as Model::beams, each
//    carrying a placeholder section (thickness or area zero, material -1) per Gmsh entity: the
//    file names no thickness, material or beam section. `shell_entities[i]` / `beam_entities[i]`
//    say which surface / curve, and its physical groups, placeholder section i stands for;
//    group_sections.hpp fills them from the case file's [[structure.mesh.group]] tables (and drops
//    the lines of curves that are named only to select nodes, such as a clamped edge);
//  - node sets: one per physical group of any dimension, by name, holding the nodes of its
//    elements (a physical group without a name is called "physical<dim>d<tag>", e.g.
//    "physical1d3"), and "all".
// Errors: one InputError line "file:line N: $Section: what is wrong" (ASCII) or
// "file: byte N: $Section: ..." (binary).
#include <string>
#include <string_view>
#include <vector>

#include "pdamp/fem/mesh/imported_mesh.hpp"

namespace pdamp::fem::mesh {

// A Gmsh entity (dimension 1: curve, 2: surface) and the names of its physical groups.
struct GmshEntity {
  int dim = 0;
  int tag = 0;
  std::vector<std::string> groups;
  std::string describe() const;  // "surface 3 (physical groups: skin)"
};

struct GmshMesh {
  ImportedMesh mesh;
  std::vector<GmshEntity> shell_entities;  // one per mesh.model.shell_sections entry
  std::vector<GmshEntity> beam_entities;   // one per mesh.model.beam_sections entry
};

GmshMesh read_gmsh_file(const std::string& path, UnitSystem units);
// The same from the file's bytes; `name` is used in messages.
GmshMesh read_gmsh_buffer(std::string_view bytes, const std::string& name, UnitSystem units);

}  // namespace pdamp::fem::mesh
