#include "pdamp/fem/mesh/nastran_reader.hpp"

#include "pdamp/fem/mesh/nastran_deck.hpp"
#include "pdamp/fem/mesh/nastran_model.hpp"

namespace pdamp::fem::mesh {

ImportedMesh read_nastran_file(const std::string& path, UnitSystem units) {
  return nastran::build_model(nastran::read_deck_file(path), units);
}

ImportedMesh read_nastran_text(const std::string& text, const std::string& name, UnitSystem units) {
  return nastran::build_model(nastran::read_deck_text(text, name), units);
}

}  // namespace pdamp::fem::mesh
