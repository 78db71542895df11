// Checkpoints of a point in progress: a coupled frequency point stopped at cycle k, its state
// exported, imported into freshly built objects and continued gives bitwise the result of the
// point run without a stop (a plain point, and a continuation branch resumed mid-point or from
// the state the previous frequency left); taking checkpoints does not perturb the run. The bed
// has friction and rolling resistance, so the tangential springs (pair and wall histories) and the
// spins carry the state between cycles: a continuation that lost them would differ in the last
// bits at least (the bed is chaotic, so any difference grows).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/study/frequency_point.hpp"
#include "pdamp/study/point_codec.hpp"

namespace pdamp {
namespace {

// An SDOF structure (0.5 kg, 20 Hz without the cavity) driven by a force, a box of 120 spheres
// with friction and rolling resistance against each other and the walls.
constexpr const char* kCase = R"(
[structure]
kind = "sdof"
sdof = { mass = 0.5, stiffness = 7895.6835, damping_ratio = 0.01, axis = "z" }
[[damper]]
cavity = { shape = "box", size = [0.016, 0.016, 0.016] }
attachment = { mass = 0.05 }
particles = { diameter = 0.002, count = 120, youngs_modulus = 2.0e8 }
contact = { restitution = 0.5, friction = 0.4, rolling_friction = 0.02 }
wall_contact = { restitution = 0.6, friction = 0.3, rolling_friction = 0.01 }
[excitation]
kind = "force"
point = [0, 0, 0]
amplitude = 3.0
[sweep]
frequencies = [20.0]
[[response]]
point = [0, 0, 0]
)";

struct Coupled {
  config::CaseConfig config;
  std::vector<dem::DamperSetup> setups;
  coupling::CoupledStructure structure;
  std::vector<dem::ParticleBed> beds;  // settled
  double dt = 0.0;
};

std::unique_ptr<Coupled> build() {
  auto c = std::make_unique<Coupled>();
  c->config = config::read_case_text(kCase, "test.toml");
  Rng rng(c->config.run.seed);
  for (std::size_t d = 0; d < c->config.dampers.size(); ++d)
    c->setups.push_back(dem::make_damper_setup(c->config.dampers[d], d, rng));
  c->structure = coupling::build_coupled_structure(c->config, c->setups);
  c->dt = dem::choose_time_step(c->config.run, c->setups, 1.0, "test").dt;
  for (const auto& s : c->setups) {
    dem::ParticleBed bed = dem::make_bed(s, c->config.run.gravity);
    dem::insert_particles(bed, s.radii, s.density, c->config.run.gravity, rng, "test");
    dem::settle(bed, {c->dt, 1.0, 1e-7});
    c->beds.push_back(std::move(bed));
  }
  return c;
}

// Warm-up of 3 cycles, blocks of 2, a tolerance no chaotic bed meets: every point runs its 9
// cycles (3 blocks), so stops in the warm-up, inside a block and at a block's end all occur.
const study::SteadyStateRule kRule{3, 2, 9, 1e-12};
constexpr double kAmplitude = 3.0;

struct Stopped {};  // thrown by a checkpoint's save to stop the point there

// Runs the point at f on `system`, stopping at cycle `stop_at` (0: not at all); returns the
// encoded result, or the state taken at the stop in `state`.
std::string run_point(coupling::CoupledSystem& system, const Coupled& c, double f, bool start_linear,
                      std::uint64_t stop_at, std::string* state, std::string_view resume = {},
                      std::vector<std::string>* every_cycle = nullptr) {
  study::PointCheckpointing cp;
  cp.resume = resume;
  cp.due = [&](std::uint64_t cycles) { return every_cycle != nullptr || cycles == stop_at; };
  cp.save = [&](std::uint64_t cycles, std::string s) {
    if (every_cycle != nullptr) every_cycle->push_back(s);
    if (cycles == stop_at) {
      *state = std::move(s);
      throw Stopped{};
    }
  };
  try {
    return study::encode_point(
        study::run_frequency_point(system, f, kAmplitude, c.dt, kRule, start_linear, {}, 1, nullptr, &cp));
  } catch (const Stopped&) {
    return {};
  }
}

// Non-zero tangential springs among the listed pairs (their history is part of the state).
std::size_t live_springs(const coupling::CoupledSystem& s) {
  std::size_t n = 0;
  const auto& list = s.beds()[0].neighbours();
  for (const auto& h : list.histories()) n += norm2(h.tangential_displacement) > 0.0 ? 1 : 0;
  return n;
}

TEST(PointCheckpoint, PlainPointContinuedFromAnyCycleIsBitwiseTheUninterruptedOne) {
  const auto c = build();
  coupling::CoupledSystem reference_system(c->structure, c->beds, c->setups);
  const std::string reference = run_point(reference_system, *c, 20.0, true, 0, nullptr);
  ASSERT_FALSE(reference.empty());
  const auto r = study::decode_frequency_point(reference);
  ASSERT_EQ(r.blocks, 3);
  // Friction and rolling matter in this bed: they dissipate, and springs are live.
  EXPECT_GT(r.energy.particle_particle.friction_slip, 0.0);
  EXPECT_GT(r.energy.particle_particle.rolling + r.energy.particle_wall.rolling, 0.0);

  // Checkpoints taken at every cycle leave the run as it was.
  {
    coupling::CoupledSystem system(c->structure, c->beds, c->setups);
    std::vector<std::string> states;
    EXPECT_EQ(run_point(system, *c, 20.0, true, 0, nullptr, {}, &states), reference);
    EXPECT_EQ(states.size(), 9u);
  }
  // Stopped in the warm-up (2), inside a block (4) and at a block's end (5, 9). The bed is in
  // flight at some cycle boundaries and resting on the floor at others: at least one stop has
  // live pair springs to carry over.
  std::size_t springs = 0;
  for (std::uint64_t k : {2u, 4u, 5u, 9u}) {
    std::string state;
    {
      coupling::CoupledSystem system(c->structure, c->beds, c->setups);
      EXPECT_TRUE(run_point(system, *c, 20.0, true, k, &state).empty());
      springs += live_springs(system);
    }
    ASSERT_FALSE(state.empty());
    coupling::CoupledSystem fresh(c->structure, c->beds, c->setups);  // as a rerun builds it
    EXPECT_EQ(run_point(fresh, *c, 20.0, true, 0, nullptr, state), reference) << "stopped at cycle " << k;
  }
  EXPECT_GT(springs, 0u);
}

TEST(PointCheckpoint, ContinuationBranchResumesMidPointAndFromTheLastFinishedFrequency) {
  const auto c = build();
  const std::vector<double> sweep{19.0, 20.0, 21.0};
  std::vector<std::string> reference;
  {
    coupling::CoupledSystem system(c->structure, c->beds, c->setups);
    for (std::size_t j = 0; j < sweep.size(); ++j) reference.push_back(run_point(system, *c, sweep[j], j == 0, 0, nullptr));
  }
  // The first point run, then the state it leaves for the second, then the second stopped mid-way.
  std::string start_state, mid_state;
  {
    coupling::CoupledSystem system(c->structure, c->beds, c->setups);
    EXPECT_EQ(run_point(system, *c, sweep[0], true, 0, nullptr), reference[0]);
    start_state = study::point_start_state(system, sweep[1]);
    EXPECT_TRUE(run_point(system, *c, sweep[1], false, 4, &mid_state).empty());
  }
  for (const std::string* state : {&start_state, &mid_state}) {
    coupling::CoupledSystem fresh(c->structure, c->beds, c->setups);
    EXPECT_EQ(run_point(fresh, *c, sweep[1], false, 0, nullptr, *state), reference[1]);
    EXPECT_EQ(run_point(fresh, *c, sweep[2], false, 0, nullptr), reference[2]);
  }
  // A state is refused for another frequency (the point it belongs to is named by it).
  coupling::CoupledSystem other(c->structure, c->beds, c->setups);
  EXPECT_THROW(run_point(other, *c, sweep[2], false, 0, nullptr, start_state), Error);
}

TEST(PointCheckpoint, BedStateRoundTripsAndRefusesAnotherBed) {
  const auto c = build();
  coupling::CoupledSystem system(c->structure, c->beds, c->setups);
  std::string state;
  run_point(system, *c, 20.0, true, 4, &state);
  StateWriter w;
  system.beds()[0].export_state(w);
  const std::string bytes = w.take();
  // Into the settled bed: exported again, the very same bytes.
  dem::ParticleBed copy = c->beds[0];
  StateReader r(bytes);
  copy.import_state(r);
  EXPECT_TRUE(r.done());
  StateWriter again;
  copy.export_state(again);
  EXPECT_EQ(again.str(), bytes);
  // Truncated, or into a bed of another particle count: refused.
  StateReader cut(std::string_view(bytes).substr(0, bytes.size() / 2));
  dem::ParticleBed other = c->beds[0];
  EXPECT_THROW(other.import_state(cut), Error);
  dem::ParticleBed empty = dem::make_bed(c->setups[0], c->config.run.gravity);
  StateReader full(bytes);
  EXPECT_THROW(empty.import_state(full), Error);
}

}  // namespace
}  // namespace pdamp
