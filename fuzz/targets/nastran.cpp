// Fuzz target of the Nastran bulk-data reader: the bytes are a deck, read as text (so that no
// INCLUDE reaches the file system) in both unit systems. A deck the reader refuses throws
// pdamp::InputError, which is the expected outcome for most inputs; any other exception, a crash,
// a hang or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/mesh/nastran_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (auto units : {pdamp::fem::mesh::UnitSystem::SI, pdamp::fem::mesh::UnitSystem::MmTonneSecond}) {
    try {
      const pdamp::fem::mesh::ImportedMesh m = pdamp::fem::mesh::read_nastran_text(text, "fuzz.bdf", units);
      // What was read must be a consistent model (the reader validates it; do it again so that a
      // reader bug that skips a check shows up here).
      m.model.validate();
    } catch (const pdamp::InputError&) {
    }
  }
  return 0;
}
