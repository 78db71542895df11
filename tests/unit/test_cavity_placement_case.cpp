// The cavity's placement as `pdamp check` and `pdamp run` see it: both go through the coupled
// structure's preparation, which refuses a cavity whose footprint leaves the structure, that
// floats or sinks, or whose bore does not fit in the material, with one line saying by how much;
// the accepted placements are reported. Plate, beam and a tilted beam with a rolled box.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/study/case_check.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp {
namespace {

// The quickstart's plate (200 x 60 x 3 mm, y = 0 .. 0.06) with an empty damper (no particles:
// `check` and `run` stay linear and fast).
std::string plate_case(const std::string& cavity) {
  return R"(
[structure]
kind = "plate"
plate = { length = 0.200, width = 0.060, thickness = 0.003, elements_x = 20, elements_y = 6, clamped_edge = "x_min" }
modes = { count = 3 }
[[damper]]
cavity = )" + cavity + R"(
attachment = { region_radius = 0.012, mass = 0.010 }
particles = { diameter = 0.002, fill_ratio = 0.0 }
[excitation]
kind = "force"
point = [0.200, 0.030, 0.0]
amplitude = 0.05
[sweep]
frequencies = [60.0]
[[response]]
point = [0.200, 0.0, 0.0]
)";
}

// A cantilever strip along `dir` (20 mm wide, h high), the damper at 0.25 m along it.
std::string beam_case(const std::string& cavity, double height, const std::string& dir = "[1, 0, 0]",
                      double tip = 0.3, double mid = 0.15) {
  const bool diagonal = dir != "[1, 0, 0]";
  auto at = [&](double s) {
    return diagonal ? "[" + std::to_string(s / std::sqrt(2.0)) + ", " + std::to_string(s / std::sqrt(2.0)) + ", 0]"
                    : "[" + std::to_string(s) + ", 0, 0]";
  };
  return R"(
[structure]
kind = "beam"
beam = { length = 0.3, elements = 12, section = "rectangle", width = 0.02, height = )" + std::to_string(height) +
         ", direction = " + dir + R"( }
modes = { count = 3 }
[[damper]]
cavity = )" + cavity + R"(
particles = { diameter = 0.001, fill_ratio = 0.0 }
[excitation]
kind = "force"
point = )" + at(mid) + R"(
amplitude = 0.05
[sweep]
frequencies = [40.0]
[[response]]
point = )" + at(tip) + "\n";
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// `check` and `run` on the same case: both refuse with the same line, or both accept.
std::string check_error(const std::string& text) {
  return error_of([&] { study::check_case(config::read_case_text(text, "case.toml")); });
}
std::string run_error(const std::string& text) {
  config::CaseConfig c = config::read_case_text(text, "case.toml");
  c.run.output = (std::filesystem::path(testing::TempDir()) / "placement_run").string();
  study::FrfStudyOptions o;
  o.quiet = true;
  o.plot = false;
  return error_of([&] { study::run_frf_study(c, o); });
}

TEST(CavityPlacementCase, QuickstartBoxOnThePlateEdgeIsRefusedByCheckAndRun) {
  // The 16 mm cube centred on the edge y = 0: 8 mm and half its area over nothing.
  const std::string text = plate_case(R"({ shape = "box", size = [0.016, 0.016, 0.016], center = [0.190, 0.0, 0.0095] })");
  const std::string e = check_error(text);
  EXPECT_NE(e.find("case.toml:7: damper[0].cavity.center: the box's footprint leaves the structure by 8.0 mm beyond "
                   "its edge at (0.182, 0, 0) m (50 % of its area over nothing"),
            std::string::npos)
      << e;
  EXPECT_EQ(run_error(text), e);
}

TEST(CavityPlacementCase, BoxSeatedOnThePlateIsAcceptedAndReported) {
  const std::string text = plate_case(R"({ shape = "box", size = [0.016, 0.016, 0.016], center = [0.190, 0.030, 0.0095] })");
  std::string out;
  ASSERT_NO_THROW(out = study::check_case(config::read_case_text(text, "case.toml")));
  EXPECT_NE(out.find("damper[0]: box on the structure's surface (normal (0, 0, 1)): footprint 256 mm^2, all over the "
                     "structure; nearest-surface distance 0 mm"),
            std::string::npos)
      << out;
  EXPECT_EQ(run_error(text), "");
}

TEST(CavityPlacementCase, BoxSunkIntoOrFloatingAboveThePlateIsRefused) {
  const std::string sunk =
      check_error(plate_case(R"({ shape = "box", size = [0.016, 0.016, 0.016], center = [0.150, 0.030, 0.009] })"));
  EXPECT_NE(sunk.find("the box enters the structure's material by 0.5 mm"), std::string::npos) << sunk;
  EXPECT_NE(sunk.find("seated on the surface has it at 9.5 mm"), std::string::npos) << sunk;
  const std::string floating =
      check_error(plate_case(R"({ shape = "box", size = [0.016, 0.016, 0.016], center = [0.150, 0.030, 0.0115] })"));
  EXPECT_NE(floating.find("the box does not sit on the structure: 2 mm between it and the surface"), std::string::npos)
      << floating;
  // Within mount_tolerance it is accepted.
  EXPECT_EQ(check_error(plate_case(R"({ shape = "box", size = [0.016, 0.016, 0.016], center = [0.150, 0.030, 0.0096], mount_tolerance = 2.0e-4 })")),
            "");
}

TEST(CavityPlacementCase, EightMillimetreBoreInATwoMillimetreStripIsRefused) {
  // Centre on the strip's axis: `auto` takes it as bored; radius 4 mm against 1 mm of half height.
  const std::string text = beam_case(
      R"({ shape = "cylinder", diameter = 0.008, length = 0.02, center = [0.25, 0, 0], axis = [1, 0, 0] })", 0.002);
  const std::string e = check_error(text);
  EXPECT_NE(e.find("damper[0].cavity.center: the bored cylinder does not fit in the material: it breaks out by 3 mm"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("with cavity.wall_thickness = 0.5 mm it misses by 3.5 mm"), std::string::npos) << e;
  EXPECT_EQ(run_error(text), e);
}

TEST(CavityPlacementCase, BoreInAThickBeamIsAcceptedWithItsMassRemoved) {
  // A 4 mm bore along a 20 x 8 mm bar: 2 mm of wall; 1.5 mm asked.
  const std::string text = beam_case(R"({ shape = "cylinder", diameter = 0.004, length = 0.02, center = [0.25, 0, 0], axis = [1, 0, 0], wall_thickness = 0.0015 })",
                                     0.008);
  std::string out;
  ASSERT_NO_THROW(out = study::check_case(config::read_case_text(text, "case.toml")));
  EXPECT_NE(out.find("damper[0]: cylinder bored in the material, thinnest wall 2 mm"), std::string::npos) << out;
  // rho pi r^2 L = 7850 pi 4e-6 0.02 = 1.973 g.
  EXPECT_NE(out.find("damper[0]: the bore removes 1.973 g of structure"), std::string::npos) << out;
  // 2.5 mm asked: refused, by 0.5 mm.
  const std::string thin = check_error(beam_case(R"({ shape = "cylinder", diameter = 0.004, length = 0.02, center = [0.25, 0, 0], axis = [1, 0, 0], wall_thickness = 0.0025 })", 0.008));
  EXPECT_NE(thin.find("leaves only 2 mm of material"), std::string::npos) << thin;
  EXPECT_NE(thin.find("misses by 0.5 mm"), std::string::npos) << thin;
  // mount = "surface" for a centre in the material is a contradiction, said so.
  const std::string contradiction = check_error(beam_case(R"({ shape = "cylinder", diameter = 0.004, length = 0.02, center = [0.25, 0, 0], axis = [1, 0, 0], mount = "surface" })", 0.008));
  EXPECT_NE(contradiction.find("cavity.mount = \"surface\" but the cylinder's centre lies in the material"),
            std::string::npos)
      << contradiction;
}

TEST(CavityPlacementCase, RolledBoxOnADiagonalBeam) {
  // A strip 20 x 5 mm along (1, 1, 0); a 16 mm cube on it at 0.25 m, rolled 45 degrees about z so
  // that its edges run along the strip: 8 mm of half width on 10 mm, accepted. Not rolled, its
  // diagonal reaches 8 sqrt(2) = 11.3 mm across the strip: 1.3 mm over the edge, refused.
  const std::string centre = "center = [0.1767767, 0.1767767, 0.0105]";
  EXPECT_EQ(check_error(beam_case(R"({ shape = "box", size = [0.016, 0.016, 0.016], )" + centre +
                                      ", roll = 0.7853981634 }",
                                  0.005, "[1, 1, 0]")),
            "");
  const std::string e =
      check_error(beam_case(R"({ shape = "box", size = [0.016, 0.016, 0.016], )" + centre + " }", 0.005, "[1, 1, 0]"));
  EXPECT_NE(e.find("the box's footprint leaves the structure by 1.3 mm"), std::string::npos) << e;
}

}  // namespace
}  // namespace pdamp
