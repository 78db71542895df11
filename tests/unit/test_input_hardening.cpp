// Extreme but syntactically valid input: every value a user (or a fuzzer) can type gets one clear
// InputError line, or is computed correctly, never an internal error, an overflow or a silent zero.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/direction.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/rng.hpp"
#include "pdamp/core/text.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/dem/time_step.hpp"
#include "pdamp/study/study_cases.hpp"

namespace pdamp {
namespace {

const char* kPrescribed = R"(
[structure]
kind = "prescribed"
motion = { direction = [0, 0, 1], amplitude = 1.0e-4, frequency = [50.0, 100.0] }
[[damper]]
cavity = { shape = "box", size = [0.02, 0.02, 0.02], center = [0, 0, 0] }
particles = { diameter = 0.002, density = 7800.0, youngs_modulus = 2.0e8, count = 100 }
[run]
seed = 7
)";

const char* kPlate = R"(
[structure]
kind = "plate"
plate = { length = 0.2, width = 0.06, thickness = 0.003, elements_x = 10, elements_y = 3 }
modes = { count = 3 }
[[damper]]
cavity = { shape = "box", size = [0.016, 0.016, 0.016], center = [0.19, 0.0, 0.0095] }
particles = { diameter = 0.002, fill_ratio = 0.3 }
[excitation]
point = [0.2, 0.03, 0.0]
amplitude = 0.05
[sweep]
frequencies = [55.0, 60.0]
[[response]]
point = [0.2, 0.0, 0.0]
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)config::read_case_text(text, "case.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(InputHardening, SetIndexThatIsNotANumberIsAnInputError) {
  // std::stoul used to throw std::invalid_argument here: "internal error", exit 3.
  for (const char* bad : {"damper[x].particles.count=3", "damper[].particles.count=3", "damper[-1].particles.count=3",
                          "damper[99999999999999999999].particles.count=3", "damper[0x1].particles.count=3"}) {
    const std::string e = error_of(kPrescribed, {bad});
    EXPECT_TRUE(has(e, "case.toml: --set")) << bad << ": " << e;
    EXPECT_TRUE(has(e, "must be a whole number from 0 to 999999")) << e;
  }
  EXPECT_TRUE(has(error_of(kPrescribed, {"damper[3].particles.count=3"}), "there is no [[damper]] block number 3"));
  EXPECT_EQ(config::read_case_text(kPrescribed, "case.toml", {"damper[0].particles.count=30"}).dampers[0].particles.count,
            30);
}

TEST(InputHardening, SeedsAreReadAsIntegersOverTheWholeDocumentedRange) {
  // Above 2^53 a double cannot hold every integer; the range check once went through one.
  auto seed = [](const char* v) {
    return config::read_case_text(kPrescribed, "case.toml", {std::string("run.seed=") + v}).run.seed;
  };
  EXPECT_EQ(seed("9007199254740993"), 9007199254740993ull);  // 2^53 + 1
  EXPECT_EQ(seed("9000000000000000000"), 9000000000000000000ull);
  EXPECT_EQ(seed("0"), 0ull);
  const std::string e = error_of(kPrescribed, {"run.seed=9000000000000000001"});
  EXPECT_TRUE(has(e, "run.seed: value 9000000000000000001 is out of range; allowed: [0, 9e+18]")) << e;
  EXPECT_TRUE(has(error_of(kPrescribed, {"run.seed=-1"}), "value -1 is out of range")) << error_of(kPrescribed, {"run.seed=-1"});
  // fill_seeds: an integer range with small bounds, unchanged.
  EXPECT_TRUE(has(error_of(kPrescribed, {"run.fill_seeds=1001"}), "value 1001 is out of range; allowed: [1, 1000]"));
}

TEST(InputHardening, HugeAndTinyVectorComponentsNormalise) {
  const auto c = config::read_case_text(kPrescribed, "case.toml",
                                        {"damper[0].cavity.axis=[1e200, 0, 1e200]", "structure.motion.direction=[1e200, 0, 0]"});
  // Exactly 1/sqrt(2) up to rounding: the scaled vector is [0.5.., 0, 0.5..].
  EXPECT_NEAR(c.dampers[0].cavity.axis.x, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(c.dampers[0].cavity.axis.y, 0.0);
  EXPECT_NEAR(c.dampers[0].cavity.axis.z, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(c.structure.prescribed.direction.x, 1.0);
  const auto tiny = config::read_case_text(kPrescribed, "case.toml", {"structure.motion.direction=[0, 5e-324, 0]"});
  EXPECT_EQ(tiny.structure.prescribed.direction.y, 1.0);  // the smallest denormal is a direction too
  EXPECT_TRUE(has(error_of(kPrescribed, {"structure.motion.direction=[0, 0, 0]"}), "must not be the zero vector"));
  // Where |a|^2 does not overflow, bitwise the plain normalisation (the power-of-two scale cancels).
  Rng rng(11);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 a{rng.uniform(-1e3, 1e3), rng.uniform(-1e-3, 1e-3), rng.uniform(-5.0, 5.0)};
    const Vec3 u = unit_direction(a), n = normalized(a);
    EXPECT_EQ(u.x, n.x);
    EXPECT_EQ(u.y, n.y);
    EXPECT_EQ(u.z, n.z);
  }
}

TEST(InputHardening, RangesExcludeValuesThePhysicsCannotTake) {
  // 5e-324 kg/m^3 gave NaN states, 1e-10 kg/m^3 (structure) modes of 0 Hz, a 1e300 m centre NaN.
  EXPECT_TRUE(has(error_of(kPrescribed, {"damper[0].particles.density=5e-324"}),
                  "damper[0].particles.density: value 5e-324 is out of range; allowed: [1, 100000] kg/m^3"));
  EXPECT_TRUE(has(error_of(kPlate, {"structure.material.density=1e-10"}),
                  "structure.material.density: value 1e-10 is out of range; allowed: [1, 100000] kg/m^3"));
  EXPECT_TRUE(has(error_of(kPrescribed, {"damper[0].cavity.center=[1e300, 0, 0]"}),
                  "damper[0].cavity.center: value 1e+300 is out of range; allowed: [-10000, 10000] m"));
  EXPECT_TRUE(has(error_of(kPlate, {"response[0].point=[0, -1e300, 0]"}), "allowed: [-10000, 10000] m"));
  EXPECT_TRUE(has(error_of(kPrescribed, {"run.gravity=[0, 0, -1e300]"}), "run.gravity: value -1e+300 is out of range"));
}

TEST(InputHardening, ErrorLinesAreEscapedAndBounded) {
  // A quoted key with a newline, an escape sequence and 5000 more bytes (it lands in [run]).
  const std::string key = "\"evil\\n\\u001b[2J" + std::string(5000, 'k') + "\" = 1\n";
  const std::string e = error_of(std::string(kPrescribed) + key);
  EXPECT_TRUE(has(e, "case.toml:10: unknown key 'run.evil\\n\\x1b[2Jkkk")) << e;
  EXPECT_LE(e.size(), 300u) << e;
  for (char ch : e) EXPECT_FALSE(static_cast<unsigned char>(ch) < 0x20) << e;
  // A string value that is not one of the choices, and a --set setting, echoed cut.
  const std::string s = error_of(kPrescribed, {"damper[0].cavity.shape=\"" + std::string(10000, 'x') + "\""});
  EXPECT_TRUE(has(s, "...")) << s;
  EXPECT_LE(s.size(), 300u) << s;
  // The last guard, applied by the command-line program to every message.
  const std::string line = one_line("case.toml:3: key: " + std::string(10000, 'v') + "\n; allowed: [0, 1]");
  EXPECT_LE(line.size(), 300u);
  EXPECT_EQ(line.rfind("case.toml:3: key: ", 0), 0u) << line;
  EXPECT_TRUE(has(line, " ... ")) << line;
  EXPECT_TRUE(has(line, "\\n; allowed: [0, 1]")) << line;
  // A deep checkout: the paths give way before the message does.
  const std::string deep = "/" + std::string(150, 'd') + "/cases/bad/case.toml:3: structure.mesh.file: /" +
                           std::string(150, 'm') + "/data/strip.msh: surface 1 has no thickness; allowed: > 0 m";
  const std::string kept = one_line(deep);
  EXPECT_EQ(kept, ".../bad/case.toml:3: structure.mesh.file: .../data/strip.msh: surface 1 has no thickness; "
                  "allowed: > 0 m");
  EXPECT_EQ(one_line("/a/b.toml: short"), "/a/b.toml: short");  // short lines keep their paths
  EXPECT_EQ(echo("a\tb\x7f"), "a\\tb\\x7f");
  EXPECT_EQ(echo("short"), "short");
}

TEST(InputHardening, SpheresThatDoNotFitNameFileAndKey) {
  const auto c = config::read_case_text(kPrescribed, "case.toml", {"damper[0].particles.diameter=0.03"});
  Rng rng(1);
  try {
    (void)dem::make_damper_setup(c.dampers[0], 0, rng);
    FAIL() << "accepted spheres larger than the cavity";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "case.toml: damper[0].particles.diameter: 0.03 m spheres do not fit")) << e.what();
    EXPECT_TRUE(has(e.what(), "allowed: a largest diameter below the cavity's smallest dimension, 0.02 m")) << e.what();
  }
}

TEST(InputHardening, DrivesNeedTwentyStepsPerCycle) {
  // At dt = 1e-5 s, 20 steps a cycle is 5 kHz.
  EXPECT_NO_THROW(dem::require_steps_per_cycle(1e-5, 5000.0, "case.toml:3: structure.motion.frequency"));
  try {
    dem::require_steps_per_cycle(1e-5, 50000.0, "case.toml:3: structure.motion.frequency");
    FAIL() << "2 steps per cycle accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "case.toml:3: structure.motion.frequency: 50000 Hz gives 2 steps per cycle at dt = 1e-05 s; "
                              "allowed: at least 20 steps per cycle, i.e. frequencies <= 5000 Hz")) << e.what();
  }
  // A cycle of more than 1e9 steps: refused, which keeps every step count far inside 64 bits.
  EXPECT_THROW(dem::require_steps_per_cycle(1e-6, 1e-4, "case.toml:3: structure.motion.frequency"), InputError);
}

TEST(InputHardening, StudyCaseCountIsBounded) {
  std::string fill = "[", dens = "[";
  for (int k = 0; k < 400; ++k) fill += std::to_string(0.001 * k) + ",";
  for (int k = 0; k < 300; ++k) dens += std::to_string(1000 + k) + ".0,";
  fill.back() = ']';
  dens.back() = ']';
  const std::string e = error_of(std::string(kPlate) + "[study]\nfill_ratio = " + fill + "\ndensity = " + dens + "\n");
  EXPECT_TRUE(has(e, "study.density: the study lists make more than 100000 cases (this list has 300 values); allowed: at "
                     "most 100000 cases")) << e;
}

// Peak memory of expanding a study of n fill ratios, measured in a child process (ru_maxrss of
// the child, less what it had on entry), in kB.
long expansion_memory_kb(const config::CaseConfig& c) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    const auto cases = study::expand_study(c);
    getrusage(RUSAGE_SELF, &after);
    const long kb = after.ru_maxrss - before.ru_maxrss;  // `cases` still alive here
    (void)!write(fd[1], &kb, sizeof kb);
    _exit(0);
  }
  close(fd[1]);
  long kb = -1;
  if (read(fd[0], &kb, sizeof kb) != sizeof kb) kb = -1;
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return kb;
}

TEST(InputHardening, StudyMemoryIsLinearInTheListLength) {
  // 10 000 fill ratios. A case is the base configuration (a few kB: dampers, sweep, responses,
  // origin strings) with one value put in; when every case also copied the 10 000-value list and
  // the resolved TOML text holding it (about 200 kB together), the expansion took about 2 GB.
  // Linear, it takes 10 000 x a few kB = tens of MB; 150 MB leaves room for a sanitizer build's
  // red zones and still fails by a factor of ten for the quadratic copy.
  std::string list = "[";
  for (int k = 0; k < 10000; ++k) list += std::to_string(k / 10000.0) + ",";
  list.back() = ']';
  const auto c = config::read_case_text(std::string(kPlate) + "[study]\nfill_ratio = " + list + "\n", "case.toml");
  EXPECT_EQ(study::expand_study(c).size(), 10000u);
  const long kb = expansion_memory_kb(c);
  ASSERT_GE(kb, 0);
  EXPECT_LT(kb, 150 * 1024) << kb << " kB for 10 000 cases";
  RecordProperty("expansion_kB", std::to_string(kb));
}

}  // namespace
}  // namespace pdamp
