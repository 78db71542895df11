#pragma once
// Building the finite-element model and its modal options from the [structure] configuration.
// Problems only visible once the mesh exists (a point mass or spring off the structure, a clamp
// box holding no node, too many modes) are InputErrors prefixed with the file:line and key they
// come from.
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/fem/attachments.hpp"
#include "pdamp/fem/modal_solver.hpp"
#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

struct BuiltStructure {
  Model model;
  ModalOptions options;
  std::vector<std::string> notes;  // one line per attachment: where each mass/spring went
  // What `pdamp check` shows of every structure: where it came from (built-in, or the mesh file
  // with its format, unit system and what was read), the reader's warnings, and its total mass,
  // centre of gravity and bounding box in SI (a mm-model read as metres is 1e9 times too heavy).
  std::string source;
  std::vector<std::string> warnings;
  std::vector<std::string> summary;
  std::string quality;  // element quality summary, lines ending in '\n' (element_quality.hpp)
};

// Throws InputError for kind = "prescribed" (no finite-element model).
BuiltStructure build_structure(const config::StructureConfig& config);

// "total mass ... kg, centre of gravity (...) m" and "bounding box (...) - (...) m, size ...".
std::vector<std::string> describe_mass_and_extent(const Model& model, MassKind kind);

}  // namespace pdamp::fem
