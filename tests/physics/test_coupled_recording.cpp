// A coupled run's recorded point: time histories whose energy columns balance, and ParaView files
// that follow VTK XML's conventions (counts, types, offsets), checked by parsing what was written.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/coupled_recording.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

// A cantilever strip (a mesh with beam cells) with a box of 40 spheres at its tip, one point.
config::CaseConfig strip_case(const std::string& folder) {
  const std::string text = R"(
[structure]
kind = "beam"
material = { youngs_modulus = 2.1e11, poisson_ratio = 0.3, density = 7850.0 }
beam = { length = 0.3, elements = 12, section = "rectangle", width = 0.02, height = 0.005 }
modes = { count = 3 }
damping = { ratio = 0.01 }
[[damper]]
cavity = { shape = "box", size = [0.012, 0.012, 0.012], center = [0.29, 0, 0.0085] }
attachment = { mass = 0.02 }
particles = { diameter = 0.002, youngs_modulus = 2.0e8, count = 40 }
[excitation]
kind = "force"
point = [0.15, 0, 0]
amplitude = 2.0
[sweep]
frequencies = [40.0, 46.0]
min_cycles = 4
block_cycles = 2
max_cycles = 8
[[response]]
name = "tip"
point = [0.3, 0, 0]
[output]
time_history = true
history_every = 4
vtk_every = 400
plot = false
record_frequency = 46.0
[run]
output = ")" + folder + R"("
)";
  return config::read_case_text(text, "strip.toml");
}

// The whitespace-separated values of the DataArray named `name` (the first one after `from`).
std::vector<double> data_array(const std::string& xml, const std::string& name, std::size_t from = 0) {
  const std::size_t tag = xml.find("Name=\"" + name + "\"", from);
  if (tag == std::string::npos) return {};
  const std::size_t begin = xml.find('>', tag) + 1, end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

long attribute(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find(name + "=\"");
  if (at == std::string::npos) return -1;
  return std::stol(xml.substr(at + name.size() + 2));
}

TEST(CoupledRecording, HistoriesBalanceAndVtkFilesAreWellFormed) {
  const std::string folder = std::string(testing::TempDir()) + "/pdamp_coupled_recording";
  fs::remove_all(folder);
  const auto c = strip_case(folder);
  study::FrfStudyOptions o;
  o.quiet = true;
  o.plot = false;
  const auto r = study::run_frf_study(c, o);
  ASSERT_FALSE(r.recording.empty()) << r.recording_note;
  io::write_recording(folder, r.recording);  // the study computes; the writer writes
  EXPECT_EQ(r.recording.frequency, 46.0);

  // History: header, rows, and the ledger. Between the first and the last row,
  //   W - dE_s - D_s - dE_p - D_d = 0
  // up to the error of the ledger itself: for this soft (E = 2e8 Pa), loose bed the point's own
  // balance_residual (energy.csv, last block) is 1.6e-3, from the elastic energy of contacts
  // resolved at the step; the history over the whole point closes to the same order (1.5e-3
  // measured), so 5e-3 separates that from a missing or double-counted dissipation (D_d is 21 %
  // of the dissipation here, D_s 79 %) or particle energy change (2 %).
  const std::string h = io::read_text_file(folder + "/history.csv");
  std::istringstream in(h);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "time_s,tip_displacement_m,tip_velocity_m_per_s,tip_acceleration_m_per_s2,damper0_force_x_N,"
            "damper0_force_y_N,damper0_force_z_N,structure_energy_J,particle_energy_J,input_work_J,"
            "structural_damping_J,damper_dissipation_J");
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> v;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 12u);
    rows.push_back(v);
  }
  ASSERT_GT(rows.size(), 100u);
  const auto& a = rows.front();
  const auto& b = rows.back();
  const double dissipated = (b[10] - a[10]) + (b[11] - a[11]);
  ASSERT_GT(dissipated, 0.0);
  const double residual = (b[9] - a[9]) - (b[7] - a[7]) - (b[10] - a[10]) - (b[8] - a[8]) - (b[11] - a[11]);
  EXPECT_LT(std::abs(residual) / dissipated, 5e-3);
  // Samples every 4 steps of the point's uniform clock.
  EXPECT_GT(rows[1][0] - rows[0][0], 0.0);
  EXPECT_NEAR((rows[2][0] - rows[1][0]) / (rows[1][0] - rows[0][0]), 1.0, 1e-9);

  // ParaView: the PVD lists, per frame, the structure (part 0), particles (1) and walls (2).
  const std::string pvd = io::read_text_file(folder + "/vtk/point.pvd");
  std::size_t datasets = 0;
  for (std::size_t at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1)) {
    ++datasets;
    const std::size_t f = pvd.find("file=\"", at) + 6;
    const std::string file = pvd.substr(f, pvd.find('"', f) - f);
    EXPECT_TRUE(fs::exists(folder + "/vtk/" + file)) << file;
  }
  ASSERT_EQ(datasets, 3 * r.recording.frames.size());
  ASSERT_GE(r.recording.frames.size(), 2u);
  const auto& frame = r.recording.frames.back();
  const std::string step = fmt::format("{:09}", frame.step);
  // Structure: 13 nodes, 12 beam cells (VTK_LINE = 3); offsets end each cell's list; connectivity
  // indices are nodes; the displacement is a 3-vector per point.
  const std::string vtu = io::read_text_file(folder + "/vtk/structure_" + step + ".vtu");
  EXPECT_EQ(attribute(vtu, "NumberOfPoints"), 13);
  EXPECT_EQ(attribute(vtu, "NumberOfCells"), 12);
  const auto conn = data_array(vtu, "connectivity"), offsets = data_array(vtu, "offsets"), types = data_array(vtu, "types");
  ASSERT_EQ(offsets.size(), 12u);
  ASSERT_EQ(types.size(), 12u);
  EXPECT_EQ(offsets.back(), static_cast<double>(conn.size()));
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    EXPECT_EQ(offsets[k], 2.0 * static_cast<double>(k + 1));
    EXPECT_EQ(types[k], 3.0);
  }
  for (double n : conn) EXPECT_TRUE(n >= 0 && n < 13);
  EXPECT_EQ(data_array(vtu, "displacement").size(), 3u * 13u);
  // The tip moves: its displacement is the recorded frame's (to the 9 digits written).
  EXPECT_NEAR(data_array(vtu, "displacement")[3 * 12 + 2], frame.displacement[6 * 12 + 2],
              1e-8 * std::abs(frame.displacement[6 * 12 + 2]) + 1e-15);
  // Particles: one vertex per sphere, arrays of the right lengths.
  const std::string vtp = io::read_text_file(folder + "/vtk/particles_0_" + step + ".vtp");
  EXPECT_EQ(attribute(vtp, "NumberOfPoints"), 40);
  EXPECT_EQ(attribute(vtp, "NumberOfVerts"), 40);
  EXPECT_EQ(data_array(vtp, "radius").size(), 40u);
  EXPECT_EQ(data_array(vtp, "velocity").size(), 120u);
  EXPECT_EQ(data_array(vtp, "offsets").back(), 40.0);
  // Walls: a closed box, 8 corners, 6 quadrilateral faces.
  const std::string walls = io::read_text_file(folder + "/vtk/walls_0_" + step + ".vtp");
  EXPECT_EQ(attribute(walls, "NumberOfPolys"), 6);
  EXPECT_EQ(data_array(walls, "offsets", walls.find("<Polys>")).back(), 24.0);
}

TEST(CoupledRecording, ARunOutOfRangeIsRefused) {
  const std::string folder = std::string(testing::TempDir()) + "/pdamp_coupled_recording_bad";
  fs::remove_all(folder);
  auto c = strip_case(folder);
  c.output.record_run = 3;
  study::FrfStudyOptions o;
  o.quiet = true;
  o.plot = false;
  try {
    study::run_frf_study(c, o);
    FAIL() << "accepted output.record_run = 3 for a study of one run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("output.record_run = 3: the study has 1 run(s), allowed 0 .. 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pdamp
