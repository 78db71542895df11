#pragma once
// Nastran bulk data (.bdf, .dat, .nas) -> fem::Model. Hand-written: the deck is split into cards
// (nastran_fields.hpp: small, large and free field, continuations, Nastran reals), each card into
// a record (nastran_cards.hpp), the files and sections handled in nastran_deck.hpp (INCLUDE,
// executive and case control, ENDDATA, cards not read), and the model built in nastran_model.hpp
// (nodes, frames, elements, constraints, units). Those headers say what each card means here and
// what is refused; docs/nastran.md is the user's summary.
//
// Units: the file is in `units` (SI, or mm-t-s as most pre-processors write: mm, t, s, N, MPa,
// t/mm^3) and everything is converted to SI on reading (unit_scale()).
// Errors: one InputError line, "file:line: CARD field N (NAME): what is wrong (allowed ...)".
#include <string>

#include "pdamp/fem/mesh/imported_mesh.hpp"

namespace pdamp::fem::mesh {

// Reads a deck from its file; INCLUDE paths are relative to the file holding the INCLUDE.
ImportedMesh read_nastran_file(const std::string& path, UnitSystem units);

// Reads a deck given as text; `name` stands for the file in messages. INCLUDE is refused (a deck
// given as text has no directory to resolve it against, and reads no file).
ImportedMesh read_nastran_text(const std::string& text, const std::string& name, UnitSystem units);

}  // namespace pdamp::fem::mesh
