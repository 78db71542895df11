#pragma once
// Test helper: a fem::Model as a CalculiX (ccx) input deck for a natural-frequency analysis, and
// the frequencies read back from ccx's .dat file.
//
// Deck: *NODE (the nodes some element uses, numbered from 1), *ELEMENT TYPE=S4 (quadrangles),
// S3 (triangles), B31 (beams, with a RECT section whose sides b = sqrt(12 Iz / A) and
// h = sqrt(12 Iy / A) reproduce the model's A, Iy and Iz; the torsion constant follows from
// ccx's own rectangle), one *MATERIAL (*ELASTIC, *DENSITY) per material, one *SHELL SECTION or
// *BEAM SECTION per section, *BOUNDARY for every fixed DOF (components 1-6), and a *STEP with
// *FREQUENCY for the requested number of modes. Point masses, springs and links are not written
// (the models compared have none).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::testing {

std::string ccx_frequency_deck(const fem::Model& model, int modes);

// Frequencies (Hz) from the "E I G E N V A L U E   O U T P U T" table of a ccx .dat file.
std::vector<double> parse_ccx_frequencies(const std::string& dat_text);

// Writes `work`/model.inp, runs `ccx -i model` in `work`, returns the frequencies; nothing when
// ccx is not installed. Throws std::runtime_error when ccx runs but fails.
std::optional<std::vector<double>> run_ccx_frequencies(const fem::Model& model, int modes,
                                                       const std::filesystem::path& work);

}  // namespace pdamp::testing
