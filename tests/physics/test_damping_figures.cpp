// Every damping figure of a frequency point against a damper whose damping is known exactly: a
// linear dashpot c on the cavity of an SDOF (the test double of a particle damper). For
//   m x'' + (c_s + c) x' + k x = F sin(w t),   zeta_s = c_s / (2 sqrt(k m)),  zeta_d = c / (2 sqrt(k m))
// the figures must return zeta_d (and zeta_s + zeta_d for the whole structure):
//   damper loss factor at w = w_n:  eta_d = pi c w X^2 / (2 pi * k X^2 / 2) = c w_n / k = 2 zeta_d
//   equivalent viscous ratio:       P_d / (w_n w^2 |q|^2) with P_d = c w^2 X^2 / 2, q = sqrt(m) X
//                                   = c / (2 m w_n) = zeta_d
//   effective damping at the cavity: -Im(F / X) / w = c, effective mass Re(F / X) / w^2 = 0
//   half-power bandwidth of the swept curve: zeta_s + zeta_d (to O(zeta^2) for an SDOF).
// Errors: the step (400 per cycle: (w dt)^2 ~ 2.5e-4 on energies), the transient left after the
// settling rule (tolerance 1e-6 between 4-cycle blocks) and, for the half-power bandwidth, the
// O(zeta^2) = 6e-4 of the SDOF relation and the sampling (0.05 bandwidth spacing: ~1e-3). 1 % is
// the requirement and leaves a margin of 10 over all of them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/study/frequency_point.hpp"
#include "pdamp/study/frf_metrics.hpp"

namespace pdamp {
namespace {

constexpr double kMass = 0.55, kStiffness = 7895.6835, kZetaS = 0.005, kZetaD = 0.02;

const char* kCase = R"(
[structure]
kind = "sdof"
sdof = { mass = 0.5, stiffness = 7895.6835, damping_ratio = 0.005, axis = "z" }
[[damper]]
cavity = { shape = "box", size = [0.01, 0.01, 0.01] }
attachment = { mass = 0.05 }
particles = { diameter = 0.002, fill_ratio = 0.0 }
[excitation]
kind = "force"
point = [0, 0, 0]
amplitude = 1.0
[sweep]
frequencies = [19.0]
[[response]]
point = [0, 0, 0]
)";

struct DashpotSdof {
  config::CaseConfig config = config::read_case_text(kCase, "dashpot.toml");
  std::vector<dem::DamperSetup> setups;
  coupling::CoupledStructure structure;
  std::vector<dem::ParticleBed> beds;
  DashpotSdof() {
    Rng rng(config.run.seed);
    setups.push_back(dem::make_damper_setup(config.dampers[0], 0, rng));
    structure = coupling::build_coupled_structure(config, setups);
    beds.push_back(dem::make_bed(setups[0], config.run.gravity));
  }
  study::FrequencyPointResult point(double frequency) const {
    coupling::CoupledSystem system(structure, beds, setups);
    system.add_reference_dashpot({0, 2 * kZetaD * std::sqrt(kStiffness * kMass)});
    const study::SteadyStateRule rule{80.0, 4.0, 400.0, 1e-6};
    return study::run_frequency_point(system, frequency, 1.0, 1.0 / (400 * frequency), rule, true);
  }
};

const double kNaturalHz = std::sqrt(kStiffness / kMass) / (2 * M_PI);

TEST(DampingFigures, DashpotAtResonanceGivesItsDampingRatio) {
  const DashpotSdof s;
  const study::FrequencyPointResult p = s.point(kNaturalHz);
  ASSERT_TRUE(p.settled);
  const double c = 2 * kZetaD * std::sqrt(kStiffness * kMass);
  EXPECT_NEAR(p.damping.damper_loss_factor / (2 * kZetaD), 1.0, 0.01);
  EXPECT_NEAR(p.damping.loss_factor / (2 * (kZetaS + kZetaD)), 1.0, 0.01);
  EXPECT_EQ(p.damping.mode, 0);
  EXPECT_NEAR(p.damping.equivalent_viscous_ratio / kZetaD, 1.0, 0.01);
  EXPECT_NEAR(p.damping.effective_damping / c, 1.0, 0.01);
  EXPECT_LT(std::abs(p.damping.effective_mass), 0.01 * kMass);
  // The dashpot's dissipation is booked: the balance closes to the step's error.
  EXPECT_GT(p.energy.dashpot, 0.0);
  EXPECT_LT(std::abs(p.energy.balance_residual), 1e-3);
  // Settled to 1e-6 between blocks; the block-to-block spread is of that order.
  EXPECT_GE(p.blocks, 2);
  EXPECT_LE(p.settle_change, 1e-6);
  EXPECT_LT(p.displacement_spread.at(0), 1e-4 * p.responses[0].displacement.amplitude);
}

TEST(DampingFigures, HalfPowerBandwidthOfTheSweptCurve) {
  const DashpotSdof s;
  const double zeta = kZetaS + kZetaD, band = 2 * zeta * kNaturalHz;
  std::vector<double> f, a;
  for (int i = -30; i <= 30; ++i) {
    f.push_back(kNaturalHz + 0.05 * band * i);
    a.push_back(s.point(f.back()).responses[0].displacement.amplitude);
  }
  const study::PeakMetrics m = study::peak_metrics(f, a);
  ASSERT_TRUE(m.resolved);
  EXPECT_NEAR(m.damping_ratio / zeta, 1.0, 0.01);
}

}  // namespace
}  // namespace pdamp
