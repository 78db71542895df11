#include "pdamp/io/drive_point_files.hpp"

#include <fmt/format.h>

#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/table.hpp"
#include "pdamp/io/vtk.hpp"

namespace pdamp::io {

namespace {

class DrivePointFiles : public study::DrivePointObserver {
 public:
  DrivePointFiles(std::string folder, std::size_t point)
      : folder_(std::move(folder)),
        point_(point),
        vtk_dir_(fmt::format("{}/vtk/point_{}", folder_, point)),
        history_({"time_s", "displacement_m", "velocity_m_per_s", "acceleration_m_per_s2", "wall_force_N",
                  "wall_force_x_N", "wall_force_y_N", "wall_force_z_N", "kinetic_energy_J", "dissipated_J"}) {}

  void history(const std::array<double, 10>& row) override {
    std::vector<std::string> cells;
    for (double v : row) cells.push_back(Table::number(v));
    history_.add_row(std::move(cells));
  }

  void snapshot(std::uint64_t step, double time, const std::vector<dem::ParticleBed>& beds) override {
    for (std::size_t b = 0; b < beds.size(); ++b) {
      const std::string pf = fmt::format("particles_{}_{:09}.vtp", b, step);
      const std::string wf = fmt::format("walls_{}_{:09}.vtp", b, step);
      write_file_atomic(vtk_dir_ + "/" + pf, particles_vtp(beds[b].particles()));
      write_file_atomic(vtk_dir_ + "/" + wf, cavity_vtp(beds[b].geometry(), beds[b].pose()));
      pvd_.add(time, pf, static_cast<int>(2 * b));
      pvd_.add(time, wf, static_cast<int>(2 * b + 1));
    }
  }

  void finished() override {
    if (history_.rows() > 0) write_file_atomic(fmt::format("{}/history_{}.csv", folder_, point_), history_.csv());
    if (!pvd_.empty()) write_file_atomic(vtk_dir_ + "/bed.pvd", pvd_.xml());
  }

 private:
  std::string folder_;
  std::size_t point_;
  std::string vtk_dir_;
  Table history_;
  PvdCollection pvd_;
};

}  // namespace

std::unique_ptr<study::DrivePointObserver> drive_point_files(const std::string& folder, std::size_t point_index) {
  return std::make_unique<DrivePointFiles>(folder, point_index);
}

}  // namespace pdamp::io
