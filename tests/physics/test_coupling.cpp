// The coupled DEM-FEM system: against the linear modal response, momentum and energy exchange,
// a bed that moves as a rigid added mass, and a single-sphere impact damper.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/study/frequency_point.hpp"

namespace pdamp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// An SDOF structure (default m = 0.5 kg + 0.05 kg of empty cavity, k for 20 Hz without the
// cavity) driven by a force, one box cavity.
std::string sdof_case(double zeta, const std::string& particles, const std::string& contact, double force,
                      const std::string& box = "[0.02, 0.02, 0.02]", const std::string& gravity = "[0, 0, -9.81]",
                      double mass = 0.5, double stiffness = 7895.6835, double cavity_mass = 0.05) {
  return R"(
[structure]
kind = "sdof"
sdof = { mass = )" + std::to_string(mass) + ", stiffness = " + std::to_string(stiffness) +
         ", damping_ratio = " + std::to_string(zeta) + R"(, axis = "z" }
[[damper]]
cavity = { shape = "box", size = )" + box + R"( }
attachment = { mass = )" + std::to_string(cavity_mass) + R"( }
particles = )" + particles + R"(
contact = )" + contact + R"(
wall_contact = )" + contact + R"(
[excitation]
kind = "force"
point = [0, 0, 0]
amplitude = )" + std::to_string(force) + R"(
[sweep]
frequencies = [20.0]
[[response]]
point = [0, 0, 0]
[run]
gravity = )" + gravity + "\n";
}

struct Coupled {
  config::CaseConfig config;
  std::vector<dem::DamperSetup> setups;
  coupling::CoupledStructure structure;
  std::vector<dem::ParticleBed> beds;
  double dt = 0.0;
};

// Builds the structure and settles the beds, as the study does.
std::unique_ptr<Coupled> build(const std::string& text) {
  auto c = std::make_unique<Coupled>();
  c->config = config::read_case_text(text, "test.toml");
  Rng rng(c->config.run.seed);
  for (std::size_t d = 0; d < c->config.dampers.size(); ++d)
    c->setups.push_back(dem::make_damper_setup(c->config.dampers[d], d, rng));
  c->structure = coupling::build_coupled_structure(c->config, c->setups);
  c->dt = c->setups[0].radii.empty() ? 1e-4 : dem::choose_time_step(c->config.run, c->setups, 1.0, "test").dt;
  for (const auto& s : c->setups) {
    dem::ParticleBed bed = dem::make_bed(s, c->config.run.gravity);
    dem::insert_particles(bed, s.radii, s.density, c->config.run.gravity, rng, "test");
    if (!s.radii.empty()) dem::settle(bed, {c->dt, 1.0, 1e-7});
    c->beds.push_back(std::move(bed));
  }
  return c;
}

TEST(Coupling, EmptyDamperTimeDomainMatchesLinearFrf) {
  // A cantilever beam (3 modes kept) with an empty cavity of 20 g near its tip, driven from rest
  // at 0.8, 1 and 1.3 times its first natural frequency: once steady, the first harmonic of the
  // time-domain response equals the linear modal FRF. Errors: the force held at mid-step
  // (O((w dt)^2) ~ 1e-4 at 200 steps per cycle) and the transient left when the steady-state rule
  // stops (below the 1e-4 tolerance at that point); 0.5 % is the requirement.
  const std::string text = R"(
[structure]
kind = "beam"
material = { youngs_modulus = 2.1e11, poisson_ratio = 0.3, density = 7850.0 }
beam = { length = 0.3, elements = 12, section = "rectangle", width = 0.02, height = 0.005 }
modes = { count = 3 }
damping = { ratio = 0.03 }
[[damper]]
cavity = { shape = "box", size = [0.01, 0.01, 0.01], center = [0.28, 0, 0.0075] }
attachment = { mass = 0.02 }
particles = { diameter = 0.002, fill_ratio = 0.0 }
[excitation]
kind = "force"
point = [0.15, 0, 0]
amplitude = 1.0
[sweep]
frequencies = [30.0]
[[response]]
point = [0.3, 0, 0]
[[response]]
point = [0.2, 0, 0]
)";
  auto c = build(text);
  ASSERT_EQ(c->structure.num_modes(), 3);
  const double f1 = c->structure.modes.omega[0] / (2 * kPi);
  study::SteadyStateRule rule{10, 10, 2000, 1e-4};
  for (double f : {0.8 * f1, f1, 1.3 * f1}) {
    coupling::CoupledSystem system(c->structure, c->beds, c->setups);
    const auto r = study::run_frequency_point(system, f, 1.0, 1.0 / (200 * f), rule, false);
    EXPECT_TRUE(r.settled) << f;
    const auto lin = coupling::linear_response(c->structure, f);
    for (std::size_t q = 0; q < 2; ++q) {
      EXPECT_NEAR(r.responses[q].displacement.amplitude / std::abs(lin[q]), 1.0, 0.005) << "f " << f << " point " << q;
      EXPECT_NEAR(std::remainder(r.responses[q].displacement.phase - std::arg(lin[q]), 2 * kPi), 0.0, 0.005);
      // Velocity and acceleration are the same harmonic times i w and -w^2.
      EXPECT_NEAR(r.responses[q].acceleration.amplitude / (std::abs(lin[q]) * std::pow(2 * kPi * f, 2)), 1.0, 0.005);
    }
    // The structure's ledger closes: input work = its damping over whole cycles (no particles).
    EXPECT_NEAR(r.energy.input_work / r.energy.structural_damping, 1.0, 1e-3);
  }
}

TEST(Coupling, BaseExcitationMatchesTheTransmissibility) {
  // The SDOF on a support accelerating as a sin(w t): its absolute motion is the base motion
  // times the transmissibility T = (k + i c w) / (k - m w^2 + i c w). The time-domain run (relative
  // coordinates, base added back) from rest must reach it; tolerance as for the force case.
  std::string text = sdof_case(0.05, "{ diameter = 0.002, fill_ratio = 0.0 }", "{ restitution = 0.5 }", 1.0);
  text.replace(text.find("kind = \"force\"\npoint = [0, 0, 0]"), std::string("kind = \"force\"\npoint = [0, 0, 0]").size(),
               "kind = \"base\"");
  auto c = build(text);
  ASSERT_TRUE(c->structure.base_excitation);
  const double m = 0.55, k = 7895.6835, zeta = 0.05, cd = 2 * zeta * std::sqrt(k * m);
  for (double f : {15.0, 19.0, 25.0}) {
    coupling::CoupledSystem system(c->structure, c->beds, c->setups);
    const auto r = study::run_frequency_point(system, f, 2.0, 1.0 / (200 * f), {10, 10, 2000, 1e-5}, false);
    const double w = 2 * kPi * f;
    const std::complex<double> t = std::complex<double>(k, cd * w) / std::complex<double>(k - m * w * w, cd * w);
    const double base_amplitude = 2.0 / (w * w);
    EXPECT_NEAR(r.responses[0].displacement.amplitude / (std::abs(t) * base_amplitude), 1.0, 0.005) << f;
    EXPECT_NEAR(r.responses[0].acceleration.amplitude / (std::abs(t) * 2.0), 1.0, 0.005) << f;
  }
}

TEST(Coupling, SteadyStateRuleStopsWithinToleranceOfTheAnalyticAmplitude) {
  // The SDOF alone from rest at its resonance: the transient decays as exp(-zeta w t); with blocks
  // of 10 cycles it shrinks by exp(-2 pi zeta 10) = 0.28 per block at zeta = 0.02, so when two
  // blocks differ by less than the tolerance the remaining error is below tol / (1 - 0.28) = 1.4
  // tol. The rule must stop (settled) and land within 2 tol of the closed form.
  auto c = build(sdof_case(0.02, "{ diameter = 0.002, fill_ratio = 0.0 }", "{ restitution = 0.5 }", 1.0));
  const double tol = 0.01;
  study::SteadyStateRule rule{0, 10, 1000, tol};
  coupling::CoupledSystem system(c->structure, c->beds, c->setups);
  const double m = 0.55, k = 7895.6835, zeta = 0.02;
  const double fn = std::sqrt(k / m) / (2 * kPi);
  const auto r = study::run_frequency_point(system, fn, 1.0, 1.0 / (400 * fn), rule, false);
  ASSERT_TRUE(r.settled);
  const double exact = 1.0 / (2 * zeta * k);  // |X| at w = w_n
  EXPECT_NEAR(r.responses[0].displacement.amplitude / exact, 1.0, 2 * tol);
  EXPECT_GT(r.cycles, 20.0);  // it did have to wait for the transient
}

TEST(Coupling, StructureReceivesMinusTheWallForceEveryStep) {
  // Momentum: the walls' force on the particles is sum_i F_i - M g (particle-particle forces
  // cancel in the sum); the cavity must receive exactly its opposite, and the structure its
  // projection. Checked at every step of a vibrated coupled bed, to rounding (1e-9 of the weight:
  // sums of ~1e3 forces of the weight's size in double precision).
  auto c = build(sdof_case(0.01, "{ diameter = 0.002, count = 150, youngs_modulus = 2.0e8 }",
                           "{ restitution = 0.5, friction = 0.3 }", 3.0));
  coupling::CoupledSystem system(c->structure, c->beds, c->setups);
  system.set_drive(20.0, 3.0, c->dt);
  system.start_from_linear_steady_state();
  const auto& bed = system.beds()[0];
  const double weight = bed.particles().total_mass() * 9.81;
  double largest = 0.0;
  for (int k = 0; k < 3000; ++k) {
    system.step();
    Vec3 on_particles;
    for (std::size_t i = 0; i < bed.particles().size(); ++i)
      on_particles += bed.particles().force[i] - Vec3{0, 0, -9.81} * bed.particles().mass[i];
    const Vec3 on_cavity = bed.wall_load().force;
    ASSERT_LT(norm(on_cavity + on_particles), 1e-9 * weight) << "step " << k;
    // SDOF along z: the modal load is the z force scaled by the mode shape at the node.
    const double phi = c->structure.cavities[0].rows(2, 0);
    ASSERT_NEAR(system.particle_load()[0], phi * on_cavity.z, 1e-12 * std::abs(phi) * (weight + std::abs(on_cavity.z)));
    largest = std::max(largest, std::abs(on_cavity.z));
  }
  EXPECT_GT(largest, 1.5 * weight);  // the bed was really shaken (impacts), not resting
}

TEST(Coupling, EnergyBalanceOfACoupledRun) {
  // Input work = change of structure and particle energy + structural damping + particle
  // dissipation over a measured block, within 1 % of the dissipation: both sides exchange work
  // through the same kicks (second order in dt), and the particle ledger closes to a few 1e-3.
  auto c = build(sdof_case(0.01, "{ diameter = 0.002, count = 150, youngs_modulus = 2.0e8 }",
                           "{ restitution = 0.5, friction = 0.3 }", 3.0));
  coupling::CoupledSystem system(c->structure, c->beds, c->setups);
  study::SteadyStateRule rule{4, 4, 12, 0.02};
  const auto r = study::run_frequency_point(system, 20.0, 3.0, c->dt, rule, true);
  EXPECT_GT(r.energy.particle_dissipation(), 0.1 * r.energy.structural_damping);  // the particles matter
  EXPECT_LT(std::abs(r.energy.balance_residual), 0.01) << r.energy.balance_residual;
  // The particles' dissipation is fed by the structure: exchange work is negative.
  EXPECT_LT(r.energy.exchange_work, 0.0);
}

TEST(Coupling, EnergyBalanceUnderBaseExcitation) {
  // As above with the support shaken (relative coordinates for the structure): the base's work
  // on the particles through the walls' base velocity must be part of the input. Here that work
  // is 7e-3 of the dissipation while the ledgers close to about 1e-3 (measured: 1.1e-3), so a
  // balance within 4e-3 requires it to be booked.
  std::string text = sdof_case(0.01, "{ diameter = 0.002, count = 150, youngs_modulus = 2.0e8 }",
                               "{ restitution = 0.5, friction = 0.3 }", 6.0);
  const std::string force = "kind = \"force\"\npoint = [0, 0, 0]";
  text.replace(text.find(force), force.size(), "kind = \"base\"");
  auto c = build(text);
  coupling::CoupledSystem system(c->structure, c->beds, c->setups);
  study::SteadyStateRule rule{4, 4, 12, 0.02};
  const auto r = study::run_frequency_point(system, 20.0, 6.0, c->dt, rule, true);
  // The particles matter (about a tenth of the structure's damping; the bed is chaotic, so the
  // share moves by a few per cent of itself with round-off).
  EXPECT_GT(r.energy.particle_dissipation(), 0.05 * r.energy.structural_damping);
  EXPECT_LT(std::abs(r.energy.balance_residual), 0.004) << r.energy.balance_residual;
}

TEST(Coupling, SubCyclingKeepsTheBalanceAndTheResponse) {
  // Three DEM steps per structure step (the structure state interpolated): the structure's step
  // is then 3 dt_DEM, still ~1e-3 of its period, so the response must agree with the exchange at
  // every step to within the bed's block-to-block scatter (5 %), and the energy still balance to
  // 1 %: over a block the mean-load kicks deliver the particles' impulse and work.
  auto c = build(sdof_case(0.01, "{ diameter = 0.002, count = 150, youngs_modulus = 2.0e8 }",
                           "{ restitution = 0.5, friction = 0.3 }", 3.0));
  study::SteadyStateRule rule{4, 4, 12, 0.02};
  coupling::CoupledSystem every(c->structure, c->beds, c->setups);
  const auto r1 = study::run_frequency_point(every, 20.0, 3.0, c->dt, rule, true);
  coupling::CoupledSystem sub(c->structure, c->beds, c->setups);
  const auto r3 = study::run_frequency_point(sub, 20.0, 3.0, c->dt, rule, true, {}, 3);
  EXPECT_EQ(sub.substeps(), 3);
  EXPECT_NEAR(r3.dt, r1.dt, 0.01 * r1.dt);  // the DEM step is kept
  EXPECT_NEAR(r3.responses[0].displacement.amplitude / r1.responses[0].displacement.amplitude, 1.0, 0.05);
  EXPECT_LT(std::abs(r3.energy.balance_residual), 0.01) << r3.energy.balance_residual;
}

TEST(Coupling, NonLiftingBedActsAsRigidAddedMass) {
  // Cavity acceleration below 0.3 g and friction 0.8: the bed (200 spheres of 4 mm, 52 g) moves
  // with the box, so the SDOF behaves as one of mass m + m_cavity + m_p with the same spring and
  // dashpot. The phase of x against the force, tan(-phi) = c w / (k - M w^2), gives M at each
  // frequency; its error enters the resonance frequency halved (f ~ M^-1/2). 1 % on the
  // resonance: 2 % on M.
  const double force = 0.1;
  auto c = build(sdof_case(0.05, "{ diameter = 0.004, count = 200, youngs_modulus = 2.0e8 }",
                           "{ restitution = 0.3, friction = 0.8 }", force, "[0.04, 0.04, 0.04]"));
  const double k = 7895.6835, m_s = 0.55, zeta = 0.05;
  const double cdamp = 2 * zeta * std::sqrt(k * m_s);
  const double m_p = c->beds[0].particles().total_mass();
  ASSERT_GT(m_p / m_s, 0.08);
  const double f_rigid = std::sqrt(k / (m_s + m_p)) / (2 * kPi);
  for (double f : {0.97 * f_rigid, 1.03 * f_rigid}) {
    coupling::CoupledSystem system(c->structure, c->beds, c->setups);
    study::SteadyStateRule rule{6, 4, 40, 0.005};
    const auto r = study::run_frequency_point(system, f, force, c->dt, rule, true);
    const double w = 2 * kPi * f;
    // Peak cavity acceleration stays below 0.3 g: the bed never lifts off.
    EXPECT_LT(r.responses[0].acceleration.amplitude, 0.3 * 9.81);
    const double phase = r.responses[0].displacement.phase;  // x = |X| sin(w t + phase)
    const double mass = (k - cdamp * w / std::tan(-phase)) / (w * w);
    EXPECT_NEAR(mass / (m_s + m_p), 1.0, 0.02) << "f " << f << " phase " << phase;
  }
}

TEST(Coupling, SingleSphereImpactDamperAlternatesWalls) {
  // No gravity, one 8 mm dense sphere (18000 kg/m^3, 4.8 g: 4.8 % of the 0.1 kg structure) in a
  // box 11 mm long along the motion (3 mm clearance), e = 0.7, the structure lightly damped
  // (zeta = 0.005). At resonance the sphere hits the two end walls in turn and the response falls far
  // below the linear one (the textbook impact damper: a 4.8 % mass cannot detune the resonance
  // by itself, the linear reference includes the cavity, so a drop by half comes from the
  // impacts). The impacts (contiguous runs of wall force along z) must alternate in sign.
  const double m = 0.1, k = m * std::pow(2 * kPi * 20.0, 2);
  auto c = build(sdof_case(0.005, "{ diameter = 0.008, density = 18000.0, count = 1, youngs_modulus = 2.0e11 }",
                           "{ restitution = 0.7, friction = 0.0 }", 0.05, "[0.0096, 0.0096, 0.011]", "[0, 0, 0]", m,
                           k, 0.0));
  const double fn = c->structure.modes.omega[0] / (2 * kPi);
  coupling::CoupledSystem system(c->structure, c->beds, c->setups);
  study::SteadyStateRule rule{40, 10, 300, 0.02};
  const auto r = study::run_frequency_point(system, fn, 0.05, c->dt, rule, true);
  const double linear = std::abs(coupling::linear_response(c->structure, fn)[0]) * 0.05;
  EXPECT_LT(r.responses[0].displacement.amplitude, 0.5 * linear);
  // Then watch 10 more cycles: record the sign of each impact (a contiguous run of wall force).
  std::vector<int> signs;
  int current = 0;
  const auto steps = static_cast<int>(std::ceil(10.0 / (fn * system.dt())));
  for (int s = 0; s < steps; ++s) {
    system.step();
    const double fz = system.beds()[0].wall_load().force.z;
    const int sign = fz > 0 ? 1 : (fz < 0 ? -1 : 0);
    if (sign != 0 && sign != current) signs.push_back(sign);
    current = sign;
  }
  ASSERT_GE(signs.size(), 8u);  // roughly one or two impacts per cycle
  // In the periodic two-impact motion every impact alternates; the impact damper's motion is
  // only nearly periodic (occasional repeated hits on one wall), so 80 % of successive impacts
  // must alternate (a sphere resting on one wall, or random hits, would give 0 % or ~50 %).
  int alternations = 0;
  for (std::size_t i = 1; i < signs.size(); ++i) alternations += signs[i] != signs[i - 1];
  EXPECT_GE(alternations, static_cast<int>(0.8 * static_cast<double>(signs.size() - 1))) << signs.size() << " impacts";
}

}  // namespace
}  // namespace pdamp
