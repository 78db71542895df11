#include "pdamp/io/mode_files.hpp"

#include <fmt/format.h>

#include "pdamp/io/atomic_file.hpp"

namespace pdamp::io {

namespace {

// Scale making the largest nodal translation of mode k equal to one.
double unit_scale(const fem::ModalModel& modes, int k) {
  double big = 0;
  for (int n = 0; n < modes.num_nodes(); ++n) big = std::max(big, modes.shapes.block<3, 1>(6 * n, k).norm());
  return big > 0 ? 1.0 / big : 1.0;
}

void append_vector(std::string& out, const char* name, const fem::ModalModel& modes, int k, int offset) {
  const double s = unit_scale(modes, k);
  out += fmt::format("        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" format=\"ascii\">\n", name);
  for (int n = 0; n < modes.num_nodes(); ++n)
    out += fmt::format("          {:.9g} {:.9g} {:.9g}\n", s * modes.shapes(6 * n + offset, k),
                       s * modes.shapes(6 * n + offset + 1, k), s * modes.shapes(6 * n + offset + 2, k));
  out += "        </DataArray>\n";
}

}  // namespace

std::string modes_csv(const fem::ModalModel& modes, const std::vector<std::string>& classes) {
  const Eigen::MatrixXd eff = modes.effective_mass();
  std::string out =
      "mode,frequency_hz,damping_ratio,class,effective_mass_x_kg,effective_mass_y_kg,effective_mass_z_kg,"
      "effective_inertia_rx_kgm2,effective_inertia_ry_kgm2,effective_inertia_rz_kgm2,"
      "fraction_x,fraction_y,fraction_z,fraction_rx,fraction_ry,fraction_rz\n";
  const Eigen::VectorXd f = modes.frequencies_hz();
  for (int k = 0; k < modes.num_modes(); ++k) {
    out += fmt::format("{},{:.9g},{:.6g},{}", k + 1, f[k], modes.zeta[k], classes.at(static_cast<std::size_t>(k)));
    // Round-off (fractions below 1e-12) is written as 0.
    const auto fraction = [&](int j) { return modes.rigid_mass[j] > 0 ? eff(j, k) / modes.rigid_mass[j] : 0.0; };
    for (int j = 0; j < 6; ++j) out += fmt::format(",{:.6g}", fraction(j) < 1e-12 ? 0.0 : eff(j, k));
    for (int j = 0; j < 6; ++j) out += fmt::format(",{:.6g}", fraction(j) < 1e-12 ? 0.0 : fraction(j));
    out += "\n";
  }
  return out;
}

std::string modes_vtu(const fem::Model& model, const fem::ModalModel& modes, int mode) {
  std::vector<std::pair<std::vector<int>, int>> cells;  // nodes, VTK type
  for (const auto& e : model.shells) cells.push_back({{e.nodes.begin(), e.nodes.end()}, 9});
  for (const auto& e : model.triangles) cells.push_back({{e.nodes.begin(), e.nodes.end()}, 5});
  for (const auto& e : model.beams) cells.push_back({{e.nodes[0], e.nodes[1]}, 3});
  if (cells.empty())
    for (int n = 0; n < model.num_nodes(); ++n) cells.push_back({{n}, 1});
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <UnstructuredGrid>\n";
  out += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", model.num_nodes(), cells.size());
  out += "      <PointData>\n";
  if (mode < 0) {
    for (int k = 0; k < modes.num_modes(); ++k) append_vector(out, fmt::format("mode_{:02d}", k + 1).c_str(), modes, k, 0);
  } else {
    append_vector(out, "displacement", modes, mode, 0);
    append_vector(out, "rotation", modes, mode, 3);
  }
  out += "      </PointData>\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& x : model.nodes) out += fmt::format("          {:.9g} {:.9g} {:.9g}\n", x.x(), x.y(), x.z());
  out += "        </DataArray>\n      </Points>\n      <Cells>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : cells) out += fmt::format("          {}\n", fmt::join(c.first, " "));
  out += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t off = 0;
  for (const auto& c : cells) out += fmt::format("          {}\n", off += c.first.size());
  out += "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const auto& c : cells) out += fmt::format("          {}\n", c.second);
  out += "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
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
