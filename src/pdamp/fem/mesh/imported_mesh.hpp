#pragma once
// What a mesh reader returns: the finite-element model in SI units, the node sets the file names
// (Nastran SPC/SPC1 sets, Gmsh physical groups) and a report of what was read, converted and
// left out. One reader per format (nastran_reader.hpp, gmsh_reader.hpp); the structure builder
// picks one by `structure.mesh.format` (or the file's extension).
#include <map>
#include <string>
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem::mesh {

enum class MeshFormat { Nastran, Gmsh };

// The unit system the file is written in; everything is converted to SI on reading.
//   SI:             m, kg, s, N, Pa, kg/m^3
//   MmTonneSecond:  mm, t (1000 kg), s, N, MPa, t/mm^3 (what most pre-processors write)
enum class UnitSystem { SI, MmTonneSecond };

// Scale factors from the file's units to SI (multiply a file value by these).
struct UnitScale {
  double length = 1.0;   // -> m
  double mass = 1.0;     // -> kg
  double force = 1.0;    // -> N
  double stress() const { return force / (length * length); }        // -> Pa
  double density() const { return mass / (length * length * length); }  // -> kg/m^3
};
inline UnitScale unit_scale(UnitSystem u) {
  if (u == UnitSystem::MmTonneSecond) return {1e-3, 1e3, 1.0};
  return {};
}
inline const char* unit_name(UnitSystem u) { return u == UnitSystem::MmTonneSecond ? "mm-t-s" : "SI"; }

struct ImportReport {
  std::string file;
  MeshFormat format = MeshFormat::Nastran;
  UnitSystem units = UnitSystem::SI;
  std::map<std::string, int> card_counts;     // what was read, per card / element type
  std::map<std::string, int> ignored_counts;  // cards or entities not handled, with their counts
  std::vector<std::string> warnings;          // one line each, shown by `pdamp check`
};

struct ImportedMesh {
  Model model;  // SI units; node_sets and fixed DOFs as the file defines them
  ImportReport report;
};

}  // namespace pdamp::fem::mesh
