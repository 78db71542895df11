#pragma once
// Readers of the case-file sections, each next to its key records (schema.hpp).
#include <cstddef>
#include <string_view>
#include <utility>

#include "pdamp/config/case_config.hpp"
#include "pdamp/config/reader.hpp"
#include "pdamp/config/schema.hpp"

namespace pdamp::config {

// The enum value of a string key whose schema `choices` are the names in `table` (the reader has
// already refused any other text).
template <typename E, std::size_t N>
E choice(const Section& s, std::string_view key, const std::pair<std::string_view, E> (&table)[N]) {
  const std::string v = s.string(key);
  for (const auto& [name, e] : table)
    if (name == v) return e;
  s.fail(key, "has a value the schema allows but the reader does not know (a schema/reader mismatch)");
}

StructureConfig read_structure(const Section& root);
std::vector<DamperConfig> read_dampers(const Section& root);
RunConfig read_run(const Section& root);
OutputConfig read_output(const Section& root);
// [excitation], [sweep], [[response]], [study]: required for finite-element structures, refused
// for a prescribed one.
void read_coupled(const Section& root, CaseConfig& c);

}  // namespace pdamp::config
