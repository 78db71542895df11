#include "pdamp/io/coupled_recording.hpp"

#include <fmt/format.h>

#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/mesh_vtu.hpp"
#include "pdamp/io/table.hpp"
#include "pdamp/io/vtk.hpp"

namespace pdamp::io {

std::string history_csv(const study::PointRecording& r) {
  std::vector<std::string> cols{"time_s"};
  for (const auto& n : r.response_names)
    for (const char* q : {"displacement_m", "velocity_m_per_s", "acceleration_m_per_s2"})
      cols.push_back(fmt::format("{}_{}", n, q));
  const std::size_t dampers = r.history.empty() ? 0 : r.history.front().wall_force.size();
  for (std::size_t d = 0; d < dampers; ++d)
    for (const char* a : {"x", "y", "z"}) cols.push_back(fmt::format("damper{}_force_{}_N", d, a));
  for (const char* s : {"structure_energy_J", "particle_energy_J", "input_work_J", "structural_damping_J",
                        "damper_dissipation_J"})
    cols.emplace_back(s);
  Table t(cols);
  for (const auto& h : r.history) {
    std::vector<std::string> row{Table::number(h.time)};
    for (double v : h.response) row.push_back(Table::number(v));
    for (const auto& f : h.wall_force)
      for (double v : {f.x, f.y, f.z}) row.push_back(Table::number(v));
    for (double v : {h.structure_energy, h.particle_energy, h.input_work, h.structural_damping, h.damper_dissipation})
      row.push_back(Table::number(v));
    t.add_row(std::move(row));
  }
  return t.csv();
}

std::string structure_vtu(const fem::Model& model, const Eigen::VectorXd& u) {
  PointVectors disp{"displacement", {}}, rot{"rotation", {}};
  for (int n = 0; n < model.num_nodes(); ++n) {
    disp.values.push_back(u.segment<3>(6 * n));
    rot.values.push_back(u.segment<3>(6 * n + 3));
  }
  return mesh_vtu(model, {disp, rot});
}

std::vector<std::filesystem::path> write_recording(const std::filesystem::path& folder, const study::PointRecording& r) {
  std::vector<std::filesystem::path> out;
  auto put = [&](const std::filesystem::path& p, const std::string& text) {
    write_file_atomic(p.string(), text);
    out.push_back(p);
  };
  if (!r.history.empty()) put(folder / "history.csv", history_csv(r));
  if (r.frames.empty()) return out;
  PvdCollection pvd;
  for (const auto& f : r.frames) {
    const std::string sf = fmt::format("structure_{:09}.vtu", f.step);
    put(folder / "vtk" / sf, structure_vtu(r.model, f.displacement));
    pvd.add(f.time, sf, 0);
    for (std::size_t d = 0; d < f.particles.size(); ++d) {
      const std::string pf = fmt::format("particles_{}_{:09}.vtp", d, f.step);
      const std::string wf = fmt::format("walls_{}_{:09}.vtp", d, f.step);
      put(folder / "vtk" / pf, particles_vtp(f.particles[d]));
      put(folder / "vtk" / wf, cavity_vtp(r.cavities.at(d), f.cavities[d]));
      pvd.add(f.time, pf, static_cast<int>(2 * d + 1));
      pvd.add(f.time, wf, static_cast<int>(2 * d + 2));
    }
  }
  put(folder / "vtk" / "point.pvd", pvd.xml());
  return out;
}

}  // namespace pdamp::io
