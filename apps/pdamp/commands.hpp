#pragma once
// Sub-commands of the pdamp program, one file each. Each registers itself on the CLI11 app and
// returns the function that runs it (returning the process exit code).
#include <CLI/CLI.hpp>
#include <functional>

namespace pdamp::cli {

using Action = std::function<int()>;

Action add_schema_command(CLI::App& app);
Action add_check_command(CLI::App& app);
Action add_run_command(CLI::App& app);
Action add_modes_command(CLI::App& app);
Action add_merge_command(CLI::App& app);

}  // namespace pdamp::cli
