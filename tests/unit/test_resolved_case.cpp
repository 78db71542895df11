// resolved.toml, the configuration a run writes with every default filled in, is itself a case
// file that reads back to the same configuration.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

TEST(ResolvedCase, EveryExampleReadsBackFromItsResolvedFile) {
  int examples = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(PDAMP_SOURCE_DIR) + "/examples")) {
    if (e.path().extension() != ".toml") continue;
    const std::string file = e.path().string();
    config::CaseConfig first;
    try {
      first = config::read_case_file(file);
    } catch (const InputError&) {
      continue;  // a structure-only file (pdamp modes), not a case
    }
    ++examples;
    config::CaseConfig again;
    ASSERT_NO_THROW(again = config::read_case_text(first.resolved_toml, file + " (resolved)")) << file;
    // Read back, the resolved file resolves to itself (the header comment aside).
    EXPECT_EQ(again.resolved_toml, first.resolved_toml) << file;
  }
  EXPECT_GE(examples, 4);
}

}  // namespace
}  // namespace pdamp
