#pragma once
// Plots of a frequency-response study (PNG and SVG, matplotlib), read from the tables only:
//   frf_<parameter>[_<k>]  FRF family per varied parameter (one figure per combination of the
//                          others, at most six): |x| / load on a log axis with the empty
//                          structure's linear FRF over the whole band, phase below, unsettled
//                          points as open markers, the excitation level in the title
//   reduction_<parameter>  peak reduction (dB, against the exact empty peak), peak amplitude (mm)
//                          and resonance frequency against the parameter, with error bars
//   energy_split           the particles' dissipated power by mechanism at resonance, per case,
//                          and its split between particle-particle and particle-wall contacts
// Error bars come from the interval columns name_low_UNIT / name_high_UNIT when the tables have
// them, otherwise from the spread over the seeds (standard error sd / sqrt(count)) or, for one
// seed's FRF point, its block-to-block spread. The script is written into the result folder as
// plot_frf.py.
#include <string>
#include <vector>

namespace pdamp::io {

bool plot_frf(const std::string& folder, const std::vector<std::string>& parameters, bool quiet);

}  // namespace pdamp::io
