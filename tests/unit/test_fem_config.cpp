// The [structure] section for finite-element kinds: values reach the model, and each kind of bad
// input is one InputError line naming the file, the key and what is allowed.
#include <gtest/gtest.h>

#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/fem/from_config.hpp"
#include "pdamp/fem/frf.hpp"
#include "pdamp/fem/modal_solver.hpp"

namespace {

using namespace pdamp;

const char* kPlate = R"([structure]
kind = "plate"
plate = { length = 0.2, width = 0.06, thickness = 0.003, elements_x = 10, elements_y = 3 }
modes = { count = 6 }
damping = { ratio = 0.01 }

[[structure.point_mass]]
position = [0.19, 0.03, 0.0]
mass = 0.05

[run]
output = "out"
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

// The message of the InputError raised while reading the text and building and solving its model.
std::string error_of(const std::string& text) {
  try {
    const auto c = config::read_structure_text(text, "case.toml");
    const auto s = fem::build_structure(c.structure);
    (void)fem::solve_modes(s.model, s.options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FemConfig, PlateCaseBuildsAndSolves) {
  const auto c = config::read_structure_text(kPlate, "case.toml");
  EXPECT_EQ(c.structure.kind, config::StructureKind::Plate);
  EXPECT_EQ(c.run.output, "out");
  const auto s = fem::build_structure(c.structure);
  EXPECT_EQ(s.model.num_nodes(), 11 * 4);
  ASSERT_EQ(s.model.point_masses.size(), 1u);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("node"), std::string::npos) << s.notes[0];
  const auto m = fem::solve_modes(s.model, s.options);
  EXPECT_EQ(m.num_modes(), 6);
  EXPECT_DOUBLE_EQ(m.zeta[3], 0.01);
  EXPECT_EQ(m.rigid_modes, 0);
  // The resolved configuration carries the defaults of the structure keys.
  EXPECT_NE(c.resolved_toml.find("clamped_edge"), std::string::npos) << c.resolved_toml;
}

TEST(FemConfig, ModesFileNeedsNoDamperButARunCaseDoes) {
  EXPECT_NO_THROW((void)config::read_structure_text(kPlate, "case.toml"));
  EXPECT_THROW((void)config::read_case_text(kPlate, "case.toml"), InputError);
}

TEST(FemConfig, ZeroThicknessIsRefused) {
  const auto e = error_of(replace(kPlate, "thickness = 0.003", "thickness = 0.0"));
  EXPECT_NE(e.find("case.toml:3: structure.plate.thickness"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: (0, 10] m"), std::string::npos) << e;
}

TEST(FemConfig, ClampOnNoNodeIsRefused) {
  const auto e = error_of(std::string(kPlate) + "[[structure.clamp]]\nbox_min = [1, 1, 1]\nbox_max = [2, 2, 2]\n");
  EXPECT_NE(e.find("case.toml:14: structure.clamp[0].box_min"), std::string::npos) << e;
  EXPECT_NE(e.find("holds no node"), std::string::npos) << e;
  const auto e2 = error_of(std::string(kPlate) + "[[structure.clamp]]\nnode_set = \"tip\"\n");
  EXPECT_NE(e2.find("no node set 'tip'; allowed: all | x_max | x_min | y_max | y_min"), std::string::npos) << e2;
}

TEST(FemConfig, PointMassOutsideTheStructureIsRefused) {
  const auto e = error_of(replace(kPlate, "position = [0.19, 0.03, 0.0]", "position = [0.25, 0.03, 0.0]"));
  EXPECT_NE(e.find("case.toml:8: structure.point_mass[0].position"), std::string::npos) << e;
  EXPECT_NE(e.find("0.05 m from the structure; allowed: <= 0.0015 m"), std::string::npos) << e;
  // Above the plate by 10 mm (a cavity's centre) is accepted once max_distance says so.
  EXPECT_NE(error_of(replace(kPlate, "position = [0.19, 0.03, 0.0]", "position = [0.19, 0.03, 0.01]")), "");
  EXPECT_EQ(error_of(replace(kPlate, "position = [0.19, 0.03, 0.0]", "position = [0.19, 0.03, 0.01]\nmax_distance = 0.02")), "");
}

TEST(FemConfig, TooManyModesIsRefused) {
  // 10 x 3 plate clamped on one edge: 44 nodes - 4 clamped = 40 free nodes, 240 DOFs.
  const auto e = error_of(replace(kPlate, "count = 6", "count = 241"));
  EXPECT_NE(e.find("case.toml:4: structure.modes.count"), std::string::npos) << e;
  EXPECT_NE(e.find("only 240 free degrees of freedom; allowed: [1, 240]"), std::string::npos) << e;
  EXPECT_EQ(error_of(replace(kPlate, "count = 6", "count = 240")), "");
}

TEST(FemConfig, UnconstrainedStructureHasNoFrequencyResponse) {
  const auto c = config::read_structure_text(replace(kPlate, "elements_y = 3", "elements_y = 3, clamped_edge = \"none\""), "case.toml");
  const auto s = fem::build_structure(c.structure);
  fem::ModalOptions o = s.options;
  o.count = 8;
  const auto m = fem::solve_modes(s.model, o);
  EXPECT_EQ(m.rigid_modes, 6);
  fem::Vector6 dir = fem::Vector6::Zero();
  dir[2] = 1;
  try {
    (void)fem::frequency_response(m, 0, dir, 1, dir, {100.0}, fem::ResponseKind::Displacement);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("6 rigid-body mode(s)"), std::string::npos) << e.what();
  }
}

TEST(FemConfig, KeysOfOtherKindsAreRefused) {
  auto e = error_of(replace(kPlate, "kind = \"plate\"", "kind = \"beam\""));
  EXPECT_NE(e.find("structure.plate: is read only when kind = \"plate\""), std::string::npos) << e;
  e = error_of(replace(kPlate, "kind = \"plate\"", "kind = \"prescribed\""));
  EXPECT_NE(e.find("structure.motion"), std::string::npos) << e;
  e = error_of(replace(kPlate, "damping = { ratio = 0.01 }", "damping = { ratio = 0.01, alpha = 2.0 }"));
  EXPECT_NE(e.find("structure.damping.alpha: is for kind = \"rayleigh\""), std::string::npos) << e;
  e = error_of(replace(kPlate, "elements_x = 10", "elements_x = 0"));
  EXPECT_NE(e.find("structure.plate.elements_x: value 0 is out of range; allowed: [1, 2000]"), std::string::npos) << e;
}

TEST(FemConfig, BeamAndSdofCases) {
  const char* beam = R"([structure]
kind = "beam"
beam = { length = 0.5, elements = 10, section = "rectangle", width = 0.02, height = 0.005, theory = "timoshenko" }
damping = { kind = "rayleigh", alpha = 1.0, beta = 1e-6 }
)";
  const auto b = fem::build_structure(config::read_structure_text(beam, "beam.toml").structure);
  EXPECT_EQ(b.model.beams.size(), 10u);
  const auto mb = fem::solve_modes(b.model, b.options);
  EXPECT_NEAR(mb.zeta[0], 1.0 / (2 * mb.omega[0]) + 1e-6 * mb.omega[0] / 2, 1e-15);
  EXPECT_NE(error_of(replace(beam, "width = 0.02, ", "")).find("a rectangle needs `width` and `height`"), std::string::npos);

  const char* sdof = R"([structure]
kind = "sdof"
sdof = { mass = 2.0, stiffness = 8.0e4, damping_ratio = 0.05 }
modes = { count = 1 }
)";
  const auto s = fem::build_structure(config::read_structure_text(sdof, "sdof.toml").structure);
  const auto ms = fem::solve_modes(s.model, s.options);
  ASSERT_EQ(ms.num_modes(), 1);
  EXPECT_NEAR(ms.omega[0], 200.0, 1e-9);
  EXPECT_DOUBLE_EQ(ms.zeta[0], 0.05);
  EXPECT_NE(error_of(std::string(sdof) + "[structure.damping]\nratio = 0.1\n").find("not both"), std::string::npos);
  EXPECT_NE(error_of(replace(sdof, "count = 1", "count = 2")).find("allowed: [1, 1]"), std::string::npos);
}

}  // namespace
