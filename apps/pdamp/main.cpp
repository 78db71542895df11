// pdamp: particle-damper simulator. `pdamp --help` lists the commands.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <map>

#include "commands.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/text.hpp"
#include "pdamp/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pdamp: predicts what a particle damper does to a vibrating structure (DEM-FEM coupling)."};
  app.set_version_flag("--version", fmt::format("pdamp {} (commit {})", pdamp::kVersion, pdamp::kGitCommit));
  app.require_subcommand(1);
  std::map<const CLI::App*, pdamp::cli::Action> actions;
  for (auto add : {pdamp::cli::add_run_command, pdamp::cli::add_check_command,
                    pdamp::cli::add_modes_command, pdamp::cli::add_schema_command,
                    pdamp::cli::add_merge_command}) {
    auto action = add(app);
    actions[app.get_subcommands({}).back()] = action;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  // Under mpirun every rank meets the same input error: rank 0 alone reports it.
  const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
  if (rank == nullptr) rank = std::getenv("PMI_RANK");
  const bool report = rank == nullptr || std::string(rank) == "0";
  try {
    for (const CLI::App* sub : app.get_subcommands()) return actions.at(sub)();
  } catch (const pdamp::Error& e) {
    // One line of at most 300 bytes, control characters escaped (core/text.hpp).
    if (report) std::fprintf(stderr, "pdamp: error: %s\n", pdamp::one_line(e.what(), 300 - 14).c_str());
    return 2;
  } catch (const std::exception& e) {
    if (report) std::fprintf(stderr, "pdamp: internal error: %s\n", pdamp::one_line(e.what(), 300 - 23).c_str());
    return 3;
  }
  return 0;
}
