// Long validation (ctest -L long): the coupled frequency response is converged in the DEM time
// step. The quickstart plate with its damper 30 % full, at three frequencies around its
// resonance, once at the default 0.2 dt_R and once at 0.1 dt_R: the first-harmonic tip amplitude
// may differ by no more than the steady-state tolerance plus the bed's cycle-to-cycle scatter
// (the bed is chaotic, so two step sizes give different trajectories with the same statistics):
// 5 %. Just above the resonance (60 Hz) the response drifts over tens of cycles while the bed
// rearranges, so a loose steady-state rule stops the two runs at different points of the drift
// (with a 2 % rule and 80 cycles: 6.95e-5 against 7.60e-5 m); the rule is therefore tightened to
// 0.5 % with up to 200 cycles (measured at 60 Hz: 7.50e-5, 7.52e-5 and, at 0.05 dt_R, 7.34e-5 m).
#include <gtest/gtest.h>

#include <cmath>

#include "pdamp/config/case_config.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp {
namespace {

TEST(LongValidation, CoupledPlateResponseIsConvergedInTheTimeStep) {
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/examples/quickstart.toml";
  std::vector<double> amplitude[2];
  for (int pass = 0; pass < 2; ++pass) {
    auto c = config::read_case_file(
        file, {"sweep.frequencies=[57.5, 59.0, 60.0]", "study.fill_ratio=[0.3]", "sweep.max_cycles=200",
               "sweep.tolerance=0.005",
               pass == 0 ? "run.dt_fraction=0.2" : "run.dt_fraction=0.1",
               "run.output=\"" + std::string(testing::TempDir()) + "/pdamp_step_convergence\""});
    study::FrfStudyOptions o;
    o.quiet = true;
    o.plot = false;
    const auto r = study::run_frf_study(c, o);
    for (const auto& p : r.cases.at(0).points) amplitude[pass].push_back(p.responses.at(0).displacement.amplitude);
  }
  for (std::size_t i = 0; i < amplitude[0].size(); ++i)
    EXPECT_NEAR(amplitude[1][i] / amplitude[0][i], 1.0, 0.05) << "frequency point " << i;
}

}  // namespace
}  // namespace pdamp
