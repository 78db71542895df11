#pragma once
// Warnings about a coupled case's sweep, from the empty structure's linear response alone
// (cheap, so `check` states them before anything is run):
//   - the sweep band [f_min, f_max] holds no natural frequency of the structure;
//   - the empty structure's response peaks at an end of the band (the resonance lies outside it,
//     so peak reductions there compare band edges, not resonances);
//   - the predicted linear amplitude at a response point, max over the band of |H(f)| times the
//     largest excitation amplitude (the exact peak where it is inside the band), exceeds 5 % of
//     the structure's largest extent L: linear (small-deflection) theory, which the modal model
//     is, no longer holds there, and a damper will not be allowed to reach that far in reality.
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/coupling/coupled_structure.hpp"

namespace pdamp::study {

// One line per warning, each starting with "warning: ".
// `max_amplitude`: the largest excitation amplitude of the study's cases (N or m/s^2).
std::vector<std::string> sweep_warnings(const config::CaseConfig& c, const coupling::CoupledStructure& s,
                                        double max_amplitude);

}  // namespace pdamp::study
