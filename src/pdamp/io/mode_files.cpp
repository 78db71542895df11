#include "pdamp/io/mode_files.hpp"

#include <fmt/format.h>

#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/mesh_vtu.hpp"

namespace pdamp::io {

namespace {

// Scale making the largest nodal translation of mode k equal to one.
double unit_scale(const fem::ModalModel& modes, int k) {
  double big = 0;
  for (int n = 0; n < modes.num_nodes(); ++n) big = std::max(big, modes.shapes.block<3, 1>(6 * n, k).norm());
  return big > 0 ? 1.0 / big : 1.0;
}

PointVectors mode_vectors(const char* name, const fem::ModalModel& modes, int k, int offset) {
  const double s = unit_scale(modes, k);
  PointVectors v{name, {}};
  for (int n = 0; n < modes.num_nodes(); ++n) v.values.push_back(s * modes.shapes.block<3, 1>(6 * n + offset, k));
  return v;
}

}  // namespace

std::string modes_csv(const fem::ModalModel& modes, const std::vector<std::string>& classes) {
  const Eigen::MatrixXd eff = modes.effective_mass();
  std::string out =
      "mode,frequency_Hz,damping_ratio,class,effective_mass_x_kg,effective_mass_y_kg,effective_mass_z_kg,"
      "effective_inertia_rx_kg_m2,effective_inertia_ry_kg_m2,effective_inertia_rz_kg_m2,"
      "fraction_x,fraction_y,fraction_z,fraction_rx,fraction_ry,fraction_rz\n";
  const Eigen::VectorXd f = modes.frequencies_hz();
  for (int k = 0; k < modes.num_modes(); ++k) {
    out += fmt::format("{},{},{},{}", k + 1, f[k], modes.zeta[k], classes.at(static_cast<std::size_t>(k)));
    // Round-off (fractions below 1e-12) is written as 0.
    const auto fraction = [&](int j) { return modes.rigid_mass[j] > 0 ? eff(j, k) / modes.rigid_mass[j] : 0.0; };
    for (int j = 0; j < 6; ++j) out += fmt::format(",{}", fraction(j) < 1e-12 ? 0.0 : eff(j, k));
    for (int j = 0; j < 6; ++j) out += fmt::format(",{}", fraction(j) < 1e-12 ? 0.0 : fraction(j));
    out += "\n";
  }
  return out;
}

std::string modes_vtu(const fem::Model& model, const fem::ModalModel& modes, int mode) {
  std::vector<PointVectors> data;
  if (mode < 0) {
    for (int k = 0; k < modes.num_modes(); ++k) data.push_back(mode_vectors(fmt::format("mode_{:02d}", k + 1).c_str(), modes, k, 0));
  } else {
    data.push_back(mode_vectors("displacement", modes, mode, 0));
    data.push_back(mode_vectors("rotation", modes, mode, 3));
  }
  return mesh_vtu(model, data);
}

std::string modes_pvd(const fem::ModalModel& modes) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  for (int k = 0; k < modes.num_modes(); ++k)
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"modes/mode_{:02d}.vtu\"/>\n", k + 1, k + 1);
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

std::vector<std::filesystem::path> write_mode_files(const std::filesystem::path& folder, const fem::Model& model,
                                                    const fem::ModalModel& modes,
                                                    const std::vector<std::string>& classes) {
  std::vector<std::filesystem::path> written;
  const auto put = [&](const std::filesystem::path& p, const std::string& text) {
    write_file_atomic(p, text);
    written.push_back(p);
  };
  for (int k = 0; k < modes.num_modes(); ++k)
    put(folder / "modes" / fmt::format("mode_{:02d}.vtu", k + 1), modes_vtu(model, modes, k));
  put(folder / "modes.vtu", modes_vtu(model, modes));
  put(folder / "modes.pvd", modes_pvd(modes));
  put(folder / "modes.csv", modes_csv(modes, classes));
  return written;
}

}  // namespace pdamp::io
