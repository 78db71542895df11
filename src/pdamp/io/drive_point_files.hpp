#pragma once
// The files a drive point writes on request while it runs, in the result folder:
//   history_<point>.csv                 time history (output.time_history, every history_every steps)
//   vtk/point_<point>/particles_<b>_<step>.vtp, walls_<b>_<step>.vtp, bed.pvd
//                                       ParaView snapshots (output.vtk_every)
// Written by the worker that runs the point (under MPI: on its rank, into the shared folder);
// the history and the collection are written, atomically, when the point finishes.
#include <memory>
#include <string>

#include "pdamp/study/isolated_damper.hpp"

namespace pdamp::io {

std::unique_ptr<study::DrivePointObserver> drive_point_files(const std::string& folder, std::size_t point_index);

}  // namespace pdamp::io
