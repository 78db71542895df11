// Fuzz target of the Gmsh .msh reader: any byte string either reads as a mesh (and then its
// placeholder sections can be filled) or is refused with an InputError; anything else (a crash, a
// hang, another exception) is a defect. Seeds: fuzz/corpus/gmsh/ (ASCII and binary meshes written
// by gmsh, see tests/data/gmsh/).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/mesh/gmsh_reader.hpp"
#include "pdamp/fem/mesh/group_sections.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pdamp::fem::mesh;
  try {
    GmshMesh mesh = read_gmsh_buffer(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.msh",
                                     UnitSystem::MmTonneSecond);
    // Give every surface of the file a thickness, so that the section step runs too.
    std::vector<GroupProperties> groups;
    for (const auto& e : mesh.shell_entities)
      for (const auto& name : e.groups) {
        bool seen = false;
        for (const auto& g : groups) seen = seen || g.name == name;
        if (seen) continue;
        GroupProperties g;
        g.name = name;
        g.origin = "fuzz";
        g.thickness = 0.002;
        groups.push_back(g);
      }
    (void)apply_group_properties(std::move(mesh), groups);
  } catch (const pdamp::InputError&) {
  }
  return 0;
}
