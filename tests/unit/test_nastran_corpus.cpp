// The fuzz target's seed corpus (fuzz/corpus/nastran) read the way the target reads it: every
// deck either reads or is refused with an InputError (the fuzz target's contract), and the decks
// written to be valid do read (a seed that is refused at its first line exercises nothing).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/mesh/nastran_reader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pdamp::fem::mesh;

TEST(NastranCorpus, SeedsReadOrAreRefusedCleanly) {
  const fs::path dir = fs::path(PDAMP_SOURCE_DIR) / "fuzz" / "corpus" / "nastran";
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string name = entry.path().filename().string();
    // Seeds named *errors* are malformed on purpose; all others are valid decks.
    const bool malformed = name.find("errors") != std::string::npos;
    for (auto units : {UnitSystem::SI, UnitSystem::MmTonneSecond}) {
      std::string error;
      try {
        const ImportedMesh m = read_nastran_text(ss.str(), name, units);
        EXPECT_GT(m.model.num_nodes(), 0) << name;
      } catch (const pdamp::InputError& e) {
        error = e.what();
      }
      if (malformed) EXPECT_EQ(error.rfind(name + ":", 0), 0u) << name << ": " << error;
      else EXPECT_EQ(error, "") << name;
    }
    ++seeds;
  }
  EXPECT_GE(seeds, 12);
}

}  // namespace
