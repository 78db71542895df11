// The isolated-damper study: a driven bed's energy ledger balances, a bed that never lifts off
// moves as a rigid added mass, and one seed gives bitwise identical results. Steady state:
// a bed that settles is flagged settled after whole even blocks, one given too few cycles is
// flagged not settled. Fill seeds: two seeds give two beds, and the summary their mean and spread.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/io/damper_tables.hpp"
#include "pdamp/study/damper_study.hpp"
#include "pdamp/study/isolated_damper.hpp"

namespace pdamp {
namespace {

config::CaseConfig make_case(const std::string& motion, const std::string& extra = "",
                             const std::string& damper_extra = "") {
  const std::string text = R"(
[structure]
kind = "prescribed"
motion = )" + motion + R"(
[[damper]]
cavity = { shape = "box", size = [0.012, 0.012, 0.012] }
particles = { diameter = 0.002, density = 7800.0, youngs_modulus = 2.0e8, count = 120 }
contact = { restitution = 0.5, friction = 0.3 }
wall_contact = { restitution = 0.5, friction = 0.3 }
)" + damper_extra + R"([sweep]
min_cycles = 6
block_cycles = 4
max_cycles = 14
[run]
seed = 11
)" + extra;
  return config::read_case_text(text, "test.toml");
}

study::DamperPointResult run_one(const config::CaseConfig& c) {
  const study::PreparedDampers prepared = study::prepare_dampers(c);
  study::IsolatedDamperOptions o;
  o.rule = study::steady_state_rule(c.sweep);
  const auto pt = c.structure.prescribed.points().at(0);
  return study::run_drive_point(prepared, c, {pt.amplitude, pt.frequency}, o, 0);
}

TEST(IsolatedDamper, VibratedBedLedgerBalances) {
  // 120 spheres shaken at 5 g, 80 Hz: impacts, friction and rolling all active.
  // With the default, energy-consistent law (coulomb_test = spring_and_dashpot, history_turn =
  // keep_length, predicted velocities) the central-difference ledger closes to O(dt^2); at 0.2 dt_R
  // (about 13 steps in the hardest contact) the residual is about 3.5e-3 of the dissipation, so 1 %
  // is the requirement with margin.
  // With the reference codes' Coulomb test (the spring alone) a sliding spring is held at the full
  // cap mu F_n / k_t, and its energy 1/2 k_t |xi|^2 changes with k_t(delta) without any work being
  // done (the incremental spring's known inconsistency, larger than with the cap shared by the
  // dashpot): measured 1.8e-2 of the dissipation, with predicted and with half-step velocities
  // alike (the ledger books the dashpots and the spring's lag with v*). Bound 2.5 %; a mechanism
  // mis-booked moves it by more (booking the half-step spring and dashpots with the velocities the
  // forces saw gave 3.7e-2).
  struct Variant {
    const char* law;
    double bound;
  };
  for (const Variant& v :
       {Variant{"", 0.01}, Variant{"contact_law = { coulomb_test = \"spring\", history_turn = \"project\" }\n", 0.025},
        Variant{"contact_law = { coulomb_test = \"spring\", history_turn = \"project\", velocities = \"half_step\" }\n",
                0.025}}) {
    SCOPED_TRACE(v.law);
    const auto c = make_case("{ direction = [0, 0, 1], acceleration = 49.05, frequency = 80.0 }", "", v.law);
    const auto r = run_one(c);
    EXPECT_GT(r.dissipated_power, 0.0);
    EXPECT_LT(std::abs(r.balance_residual), v.bound) << "residual " << r.balance_residual;
    // At steady state the drive's power feeds the dissipation; over the measured blocks of a chaotic
    // bed the two agree to within the bed's energy fluctuation (a generous 30 %).
    EXPECT_NEAR(r.drive_power / r.dissipated_power, 1.0, 0.3);
    const double pp = r.dissipation_pp.total(), pw = r.dissipation_pw.total();
    EXPECT_GT(pp, 0.0);
    EXPECT_GT(pw, 0.0);
    EXPECT_GT(r.dissipation_pp.normal_damping + r.dissipation_pw.normal_damping, 0.0);
  }
}

TEST(IsolatedDamper, BedBelowOneGMovesAsRigidMass) {
  // Peak acceleration 0.3 g: the settled bed never lifts off and moves with the box, so the force
  // it puts on the walls is M_p x'' (effective mass = particle mass) and it dissipates almost
  // nothing. The bed's contacts are stiff springs of natural frequency >> 40 Hz, so the quasi-static
  // error is (f / f_bed)^2 < 1e-3; tolerance 2 %. The mean wall force is the weight (0.5 %).
  const auto c = make_case("{ direction = [0, 0, 1], acceleration = 2.943, frequency = 40.0 }");
  const auto r = run_one(c);
  EXPECT_NEAR(r.effective_mass_ratio, 1.0, 0.02);
  EXPECT_LT(std::abs(r.loss_factor), 0.05);
  const double weight = 120 * 7800.0 * 4.0 / 3.0 * M_PI * 1e-9 * 9.81;
  EXPECT_NEAR(r.mean_force.z / -weight, 1.0, 0.005);
}

TEST(IsolatedDamper, OneSeedGivesBitwiseIdenticalResults) {
  // Two drive points on one and on two threads, twice: the table must match byte for byte.
  auto c = make_case("{ direction = [0, 0, 1], acceleration = 39.24, frequency = [60.0, 90.0] }",
                     "output = \"" + std::string(testing::TempDir()) + "/pdamp_repeat\"\n");
  c.sweep.min_cycles = 2;
  c.sweep.block_cycles = 2;
  c.sweep.max_cycles = 6;
  c.output.plot = false;
  study::DamperStudyOptions o;
  o.quiet = true;
  o.plot = false;
  o.jobs = 1;
  const auto a = study::run_damper_study(c, o);
  o.jobs = 2;
  const auto b = study::run_damper_study(c, o);
  EXPECT_EQ(io::damper_csv(a.points), io::damper_csv(b.points));
  EXPECT_EQ(a.points.size(), 2u);
  // A different seed fills the box differently, so the numbers change.
  c.run.seed = 12;
  const auto d = study::run_damper_study(c, o);
  EXPECT_NE(io::damper_csv(a.points), io::damper_csv(d.points));
}

TEST(IsolatedDamper, SteadyBedSettlesAfterWholeEvenBlocks) {
  // The bed below 1 g moves with the box (see above): after its start-up transient (contact
  // oscillations ringing down within a few cycles) |F1| repeats to 1e-5 from block to block and
  // the small dissipation (contact damping, micro-slip shaking down) changes by about 0.6 % per
  // 4-cycle block, still so after 100 cycles (measured on seeds 11-14: steady after 16-28 cycles).
  // So the point must be found steady at the 1 % tolerance well before max_cycles. block_cycles =
  // 3 is rounded up to 4: every block is a whole even number of cycles, so the cycles run are
  // min_cycles + blocks x 4 exactly.
  auto c = make_case("{ direction = [0, 0, 1], acceleration = 2.943, frequency = 40.0 }");
  c.sweep.min_cycles = 4;
  c.sweep.block_cycles = 3;  // as the reader leaves it for a file: rounded up to even below
  c.sweep.max_cycles = 200;
  c.sweep.tolerance = 0.01;
  const study::PreparedDampers prepared = study::prepare_dampers(c);
  study::IsolatedDamperOptions o;
  o.rule = study::steady_state_rule(c.sweep);
  const auto pt = c.structure.prescribed.points().at(0);
  const auto r = study::run_drive_point(prepared, c, {pt.amplitude, pt.frequency}, o, 0);
  EXPECT_TRUE(r.settled) << "relative change " << r.relative_change << " after " << r.cycles << " cycles";
  EXPECT_EQ(r.block_cycles, 4.0);
  EXPECT_GE(r.blocks, 2u);
  EXPECT_EQ(r.cycles, 4.0 + 4.0 * static_cast<double>(r.blocks));
  EXPECT_LT(r.cycles, 200.0);
  EXPECT_LE(r.relative_change, 0.01);
  // The standard errors are the block-to-block spread: small next to the figures of a steady bed,
  // and |F1| (the rigid-mass force M_p A w^2) within the 2 % of the rigid-mass test above.
  EXPECT_GE(r.force_amplitude_standard_error, 0.0);
  EXPECT_LT(r.force_amplitude_standard_error, 0.01 * r.force_amplitude);
  EXPECT_NEAR(r.effective_mass_ratio, 1.0, 0.02);
  EXPECT_EQ(r.fill_seed, 11u);
}

TEST(IsolatedDamper, PointNotSteadyByMaxCyclesIsFlagged) {
  // A bed shaken at 5 g is chaotic: its block-to-block changes are of order per cent, never below
  // 1e-9. With max_cycles = min_cycles + 2 blocks the point stops after exactly two blocks and must
  // say so: settled = false, the last relative change (above the tolerance) and the cycles run.
  auto c = make_case("{ direction = [0, 0, 1], acceleration = 49.05, frequency = 80.0 }");
  c.sweep.min_cycles = 4;
  c.sweep.block_cycles = 2;
  c.sweep.max_cycles = 8;
  c.sweep.tolerance = 1e-9;
  const study::PreparedDampers prepared = study::prepare_dampers(c);
  study::IsolatedDamperOptions o;
  o.rule = study::steady_state_rule(c.sweep);
  const auto pt = c.structure.prescribed.points().at(0);
  const auto r = study::run_drive_point(prepared, c, {pt.amplitude, pt.frequency}, o, 0);
  EXPECT_FALSE(r.settled);
  EXPECT_EQ(r.blocks, 2u);
  EXPECT_EQ(r.cycles, 8.0);
  EXPECT_GT(r.relative_change, 1e-9);
  EXPECT_TRUE(std::isfinite(r.relative_change));
  EXPECT_GT(r.power_standard_error, 0.0);
  // The CSV carries the flag, never hides it.
  const std::string csv = io::damper_csv({r});
  const auto header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",settled,"), std::string::npos);
  EXPECT_NE(header.find("relative_change,"), std::string::npos);
}

TEST(IsolatedDamper, TwoFillSeedsGiveTwoBedsAndTheirMeanAndSpread) {
  // run.fill_seeds = 2: the study fills the box with seeds 11 and 12 (two different beds) and runs
  // the drive point on both; the summary is their mean and sample standard deviation, K = 2.
  auto c = make_case("{ direction = [0, 0, 1], acceleration = 39.24, frequency = 90.0 }",
                     "fill_seeds = 2\noutput = \"" + std::string(testing::TempDir()) + "/pdamp_seeds\"\n");
  c.sweep.min_cycles = 2;
  c.sweep.block_cycles = 2;
  c.sweep.max_cycles = 6;
  c.output.plot = false;
  study::DamperStudyOptions o;
  o.quiet = true;
  o.plot = false;
  const auto r = study::run_damper_study(c, o);
  ASSERT_EQ(r.prepared.size(), 2u);
  EXPECT_EQ(r.prepared[0].fill_seed, 11u);
  EXPECT_EQ(r.prepared[1].fill_seed, 12u);
  // Two different beds: the same spheres, placed differently.
  const auto& a = r.prepared[0].beds.at(0).particles();
  const auto& b = r.prepared[1].beds.at(0).particles();
  ASSERT_EQ(a.size(), b.size());
  double moved = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) moved = std::max(moved, norm(a.position[i] - b.position[i]));
  EXPECT_GT(moved, 1e-4);  // more than 5 % of a diameter: not round-off
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_EQ(r.points[0].fill_seed, 11u);
  EXPECT_EQ(r.points[1].fill_seed, 12u);
  EXPECT_NE(r.points[0].dissipated_power, r.points[1].dissipated_power);
  ASSERT_EQ(r.summary.size(), 1u);
  const auto& s = r.summary[0];
  EXPECT_EQ(s.seeds, 2u);
  const double p0 = r.points[0].dissipated_power, p1 = r.points[1].dissipated_power;
  // Mean and sample deviation of two values: (a + b) / 2 and |a - b| / sqrt(2), to round-off.
  EXPECT_NEAR(s.dissipated_power.mean, 0.5 * (p0 + p1), 1e-12 * (p0 + p1));
  EXPECT_NEAR(s.dissipated_power.sd, std::abs(p0 - p1) / std::sqrt(2.0), 1e-12 * (p0 + p1));
  EXPECT_EQ(s.dissipated_power.count, 2u);
  const double f0 = r.points[0].force_amplitude, f1 = r.points[1].force_amplitude;
  EXPECT_NEAR(s.force_amplitude.mean, 0.5 * (f0 + f1), 1e-12 * (f0 + f1));
  // The tables: a fill_seed column with one row per seed, and the summary with mean, sd and K.
  const std::string csv = io::damper_csv(r.points);
  EXPECT_EQ(csv.substr(0, csv.find(',')), "fill_seed");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  const std::string sum = io::damper_summary_csv(r.summary);
  EXPECT_NE(sum.find(",seeds,"), std::string::npos);
  EXPECT_NE(sum.find("dissipated_power_sd_W"), std::string::npos);
}

}  // namespace
}  // namespace pdamp
