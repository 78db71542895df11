#pragma once
// Result files of a modal analysis.
//   modes.csv   one row per mode: mode, frequency_Hz, damping_ratio, class, effective masses
//               (kg for translations, kg m^2 for rotations about the mass centre) and their
//               fractions of the rigid-body mass of the free DOFs
//   modes.vtu   the mesh (VTK XML unstructured grid, ASCII) with one point-data vector per mode,
//               "mode_NN" (translations, scaled so the largest is 1; use Warp By Vector)
//   modes.pvd   a ParaView collection stepping through modes/mode_NN.vtu (time = mode number),
//               each with "displacement" and "rotation" (same scaling)
// All files are written atomically (io::write_file_atomic).
#include <filesystem>
#include <string>
#include <vector>

#include "pdamp/fem/modal_model.hpp"
#include "pdamp/fem/model.hpp"

namespace pdamp::io {

std::string modes_csv(const fem::ModalModel& modes, const std::vector<std::string>& classes);
// mode < 0: every mode as "mode_NN" arrays; else that mode as "displacement" and "rotation".
std::string modes_vtu(const fem::Model& model, const fem::ModalModel& modes, int mode = -1);
std::string modes_pvd(const fem::ModalModel& modes);

// Writes the three files (and modes/mode_NN.vtu) into `folder`; returns the paths written.
std::vector<std::filesystem::path> write_mode_files(const std::filesystem::path& folder, const fem::Model& model,
                                                    const fem::ModalModel& modes,
                                                    const std::vector<std::string>& classes);

}  // namespace pdamp::io
