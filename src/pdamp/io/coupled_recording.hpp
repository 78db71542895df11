#pragma once
// Files of a coupled run's recorded point (study/point_recording.hpp), written after the run:
//   history.csv          time histories (columns in point_recording.hpp), when output.time_history
//   vtk/particles_<d>_<step>.vtp, vtk/walls_<d>_<step>.vtp   damper d's spheres and cavity walls
//   vtk/structure_<step>.vtu   the structure's mesh with point data "displacement" (m) and
//                               "rotation" (rad): Warp By Vector shows it deformed
//   vtk/point.pvd              the collection with the times (part 0 the structure, 2d + 1 and
//                               2d + 2 damper d's particles and walls)
// Each file is written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "pdamp/study/point_recording.hpp"

namespace pdamp::io {

std::string history_csv(const study::PointRecording& r);
std::string structure_vtu(const fem::Model& model, const Eigen::VectorXd& displacement);

// Returns the paths written.
std::vector<std::filesystem::path> write_recording(const std::filesystem::path& folder, const study::PointRecording& r);

}  // namespace pdamp::io
