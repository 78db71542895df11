// `pdamp modes case.toml`: modal analysis of the case's structure. Reads only [structure] and
// [run] (a file without [[damper]] is fine), prints the mode table and writes modes.csv,
// modes.vtu and modes.pvd (+ modes/mode_NN.vtu) into the output folder (run.output, or --output).
#include <fmt/format.h>

#include "commands.hpp"
#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/fem/classify.hpp"
#include "pdamp/fem/from_config.hpp"
#include "pdamp/fem/modal_solver.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/mode_files.hpp"

namespace pdamp::cli {

Action add_modes_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("modes", "Modal analysis of the structure: mode table, modes.csv, modes.vtu/.pvd");
  auto file = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  cmd->add_option("case", *file, "Case file (TOML); only [structure] and [run] are read")->required();
  cmd->add_option("-o,--output", *output, "Output folder (default: run.output of the case)");
  return [file, output] {
    const config::StructureCase c = config::read_structure_file(*file);
    if (c.structure.kind == config::StructureKind::Prescribed)
      throw InputError(fmt::format("{}: structure.kind = \"prescribed\" has no modes; use plate, beam, sdof or mesh", *file));
    const fem::BuiltStructure s = fem::build_structure(c.structure);
    const fem::ModalModel modes = fem::solve_modes(s.model, s.options);
    const auto classes = fem::classify_modes(s.model, modes);
    fmt::print("structure: {}\n", s.source);
    for (const auto& w : s.warnings) fmt::print("  warning: {}\n", w);
    for (const auto& line : s.summary) fmt::print("  {}\n", line);
    fmt::print("{}", s.quality);
    for (const auto& note : s.notes) fmt::print("{}\n", note);
    fmt::print("{}: {} nodes, {} free DOFs, total mass {:.6g} kg\n", *file, s.model.num_nodes(), modes.free_dofs,
               fem::total_mass(s.model, s.options.mass));
    fmt::print("{:>4}  {:>12}  {:<20}  {:>8}  {:>8}  {:>8}\n", "mode", "f [Hz]", "class", "m_x [%]", "m_y [%]", "m_z [%]");
    const Eigen::MatrixXd eff = modes.effective_mass();
    const Eigen::VectorXd f = modes.frequencies_hz();
    for (int k = 0; k < modes.num_modes(); ++k) {
      const auto pct = [&](int j) { return modes.rigid_mass[j] > 0 ? 100 * eff(j, k) / modes.rigid_mass[j] : 0.0; };
      fmt::print("{:>4}  {:>12.4f}  {:<20}  {:>8.2f}  {:>8.2f}  {:>8.2f}\n", k + 1, f[k], classes[static_cast<std::size_t>(k)],
                 pct(0), pct(1), pct(2));
    }
    const std::filesystem::path folder = output->empty() ? c.run.output : *output;
    const auto written = io::write_mode_files(folder, s.model, modes, classes);
    io::write_file_atomic(folder / "modes_config.toml", c.resolved_toml);
    fmt::print("wrote {} (and {} more files)\n", (folder / "modes.csv").string(), written.size());
    return 0;
  };
}

}  // namespace pdamp::cli
