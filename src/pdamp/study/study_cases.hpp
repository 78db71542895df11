#pragma once
// Parameter studies: the cartesian product of the [study] lists (and of a list of excitation
// amplitudes) makes the cases; each case is the base configuration with those values put into
// every damper (fill_ratio, count, density, diameter, youngs_modulus, friction and restitution
// for particle-particle and particle-wall contacts alike, cavity_scale on the cavity dimensions)
// or into the excitation (amplitude). The first parameter varies slowest.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "pdamp/config/case_config.hpp"

namespace pdamp::study {

struct StudyCase {
  std::size_t index = 0;
  std::vector<std::pair<std::string, double>> values;  // the varied parameters of this case
  config::CaseConfig config;  // with them applied; without the study lists and resolved_toml (see c)
  double amplitude = 0.0;                              // of the excitation
};

// The varied parameters' names, in column order (amplitude included when it varies).
std::vector<std::string> study_parameter_names(const config::CaseConfig& c);

std::vector<StudyCase> expand_study(const config::CaseConfig& c);

// Puts one parameter value into a configuration (see above); throws std::invalid_argument for an
// unknown name.
void apply_parameter(config::CaseConfig& c, const std::string& name, double value);

// The fill seeds every case is run on: the list of study.seed (run.seeds) when given, else
// run.seed, run.seed + 1, ..., run.seed + run.fill_seeds - 1.
std::vector<std::uint64_t> fill_seeds(const config::RunConfig& run);

// The unit of a study parameter in column headers ("kg_per_m3", "m", ...; "" when dimensionless,
// io/units.hpp).
std::string parameter_unit(const std::string& name, bool base_excitation);

}  // namespace pdamp::study
