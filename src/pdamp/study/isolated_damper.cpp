#include "pdamp/study/isolated_damper.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pdamp/dem/cavity_overlap.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/study/harmonic.hpp"
#include "pdamp/study/sample_statistics.hpp"

namespace pdamp::study {

namespace {
constexpr double kPi = 3.14159265358979323846;

dem::HarmonicMotion drive_motion(const config::CaseConfig& c, const DrivePoint& p) {
  dem::HarmonicMotion m;
  m.add({false, c.structure.prescribed.direction, p.amplitude, p.frequency, 0.0});
  for (const auto& t : c.structure.prescribed.extra_terms)
    m.add({t.kind == config::MotionTerm::Kind::Rotation, t.axis, t.amplitude, t.frequency, t.phase});
  return m;
}

}  // namespace

double max_drive_velocity(const config::CaseConfig& c, const std::vector<dem::DamperSetup>& setups) {
  const auto& p = c.structure.prescribed;
  double reach = 0.0;  // largest distance from a cavity centre to its walls
  for (const auto& s : setups) reach = std::max(reach, norm(s.geometry.half_extent()));
  double v = 0.0;
  for (const auto& pt : p.points()) v = std::max(v, 2.0 * kPi * pt.frequency * pt.amplitude);
  for (const auto& t : p.extra_terms)
    v += 2.0 * kPi * t.frequency * t.amplitude * (t.kind == config::MotionTerm::Kind::Rotation ? reach : 1.0);
  return v;
}

namespace {

std::uint64_t steps_per_cycle(double dt, double frequency) {
  return static_cast<std::uint64_t>(std::ceil(1.0 / (frequency * dt) - 1e-9));
}

std::uint64_t block_cycles(const SteadyStateRule& rule) {
  return 2 * static_cast<std::uint64_t>(std::ceil(0.5 * rule.block_cycles - 1e-12));
}

std::uint64_t warmup_cycles(const SteadyStateRule& rule) {
  return static_cast<std::uint64_t>(std::ceil(rule.min_cycles - 1e-12));
}

}  // namespace

void require_drive_resolved(const config::CaseConfig& c, double dt) {
  if (!(dt > 0)) return;
  const std::string where = fmt::format("{}: structure.motion", c.source_file);
  for (double f : c.structure.prescribed.frequencies) dem::require_steps_per_cycle(dt, f, where + ".frequency");
  for (const auto& t : c.structure.prescribed.extra_terms) dem::require_steps_per_cycle(dt, t.frequency, where + ".extra.frequency");
}

PreparedDampers prepare_dampers(const config::CaseConfig& c, const std::function<void(const std::string&)>& report) {
  PreparedDampers out;
  out.fill_seed = c.run.seed;
  Rng rng(c.run.seed);
  for (std::size_t k = 0; k < c.dampers.size(); ++k) out.setups.push_back(dem::make_damper_setup(c.dampers[k], k, rng));
  dem::require_separate_cavities(out.setups, c.dampers);
  const double v_max = c.run.max_impact_speed.value_or(
      dem::default_impact_speed(out.setups, max_drive_velocity(c, out.setups), c.run.gravity));
  out.time_step = dem::choose_time_step(c.run, out.setups, v_max, c.source_file);
  require_drive_resolved(c, out.time_step.dt);
  for (const auto& s : out.setups) {
    dem::ParticleBed bed = dem::make_bed(s, c.run.gravity);
    dem::SettleSettings settle{out.time_step.dt, c.run.settle_time_limit, c.run.settle_kinetic_tolerance, report};
    out.fills.push_back(dem::fill_cavity(bed, s.radii, s.density, s.fill, settle, rng,
                                         fmt::format("{}: {}.particles (fill seed {})", c.source_file, s.name, c.run.seed)));
    out.particle_mass += out.fills.back().particle_mass;
    out.beds.push_back(std::move(bed));
  }
  return out;
}

std::uint64_t drive_point_steps(double dt, const DrivePoint& p, const IsolatedDamperOptions& o) {
  return (warmup_cycles(o.rule) + 2 * block_cycles(o.rule)) * steps_per_cycle(dt, p.frequency);
}

std::uint64_t drive_point_max_steps(double dt, const DrivePoint& p, const IsolatedDamperOptions& o) {
  const std::uint64_t b = block_cycles(o.rule), w = warmup_cycles(o.rule);
  const auto max_cycles = static_cast<std::uint64_t>(std::floor(o.rule.max_cycles + 1e-12));
  const std::uint64_t n = max_cycles > w + 2 * b ? (max_cycles - w) / b : 2;
  return (w + n * b) * steps_per_cycle(dt, p.frequency);
}

DamperPointResult run_drive_point(const PreparedDampers& prepared, const config::CaseConfig& c, const DrivePoint& p,
                                  const IsolatedDamperOptions& o, std::size_t point_index,
                                  const std::function<void(std::uint64_t)>& on_steps) {
  DamperPointResult r;
  r.drive = p;
  r.fill_seed = prepared.fill_seed;
  const double gn = norm(c.run.gravity);
  const double w = 2.0 * kPi * p.frequency;
  r.acceleration_ratio = gn > 0 ? p.amplitude * w * w / gn : 0.0;
  r.steps_per_cycle = steps_per_cycle(prepared.time_step.dt, p.frequency);
  const double dt = 1.0 / (p.frequency * static_cast<double>(r.steps_per_cycle));
  r.dt = dt;
  const std::uint64_t spc = r.steps_per_cycle;
  const std::uint64_t warmup_steps = warmup_cycles(o.rule) * spc, block_steps = block_cycles(o.rule) * spc;
  const std::uint64_t max_steps = drive_point_max_steps(prepared.time_step.dt, p, o);
  r.block_cycles = static_cast<double>(block_cycles(o.rule));
  const dem::HarmonicMotion motion = drive_motion(c, p);
  const Vec3 d = c.structure.prescribed.direction;

  std::vector<dem::ParticleBed> beds = prepared.beds;
  const std::size_t nb = beds.size();
  std::vector<Vec3> center0(nb);
  std::vector<Mat3> rot0(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    center0[b] = prepared.setups[b].rest_center;
    rot0[b] = prepared.setups[b].rest_rotation;
    beds[b].prepare(motion.pose(0.0, center0[b], rot0[b]), dt);
  }
  auto ledger_sum = [&] {
    dem::EnergyLedger l;
    for (const auto& b : beds) {
      l.particle_particle += b.ledger().particle_particle;
      l.particle_wall += b.ledger().particle_wall;
      l.wall_work += b.ledger().wall_work;
    }
    return l;
  };
  auto energy_sum = [&] {
    double e = 0.0;
    for (const auto& b : beds) e += b.energy_state().total();
    return e;
  };
  const dem::EnergyLedger ledger_start = ledger_sum();
  const double energy_start = energy_sum();
  HarmonicAccumulator drive_force(p.frequency);
  Vec3 mean_force;

  const std::unique_ptr<DrivePointObserver> observer = o.observer ? o.observer(point_index) : nullptr;
  if (observer && o.vtk_every > 0) observer->snapshot(0, 0.0, beds);

  std::uint64_t k = 0, reported = 0;
  // One step of every bed; `block` (may be null) accumulates the step's wall force.
  auto step = [&](HarmonicAccumulator* block) {
    const double t = static_cast<double>(k + 1) * dt;
    Vec3 wall_force;
    for (std::size_t b = 0; b < nb; ++b) {
      beds[b].step(dt, motion.pose(t, center0[b], rot0[b]));
      wall_force += beds[b].wall_load().force;
      r.max_overlap_ratio = std::max(r.max_overlap_ratio, beds[b].max_overlap_ratio());
    }
    ++k;
    if (block != nullptr) {
      block->add(t, -dot(wall_force, d));
      drive_force.add(t, -dot(wall_force, d));
      mean_force += wall_force;
    }
    if (observer && o.time_history && k % static_cast<std::uint64_t>(o.history_every) == 0) {
      double ke = 0.0;
      for (const auto& bed : beds) ke += bed.energy_state().kinetic_translational + bed.energy_state().kinetic_rotational;
      const double x = p.amplitude * std::sin(w * t);
      observer->history({t, x, p.amplitude * w * std::cos(w * t), -w * w * x, dot(wall_force, d), wall_force.x,
                         wall_force.y, wall_force.z, ke, ledger_sum().dissipated() - ledger_start.dissipated()});
    }
    if (observer && o.vtk_every > 0 && k % static_cast<std::uint64_t>(o.vtk_every) == 0) observer->snapshot(k, t, beds);
    if (on_steps && k % 1000 == 0) {
      on_steps(k - reported);
      reported = k;
    }
  };
  while (k < warmup_steps) step(nullptr);

  // Measuring blocks until two successive ones agree (or max_cycles).
  const dem::EnergyLedger ledger_measure = ledger_sum();
  std::vector<double> block_power, block_force;
  r.relative_change = std::numeric_limits<double>::quiet_NaN();
  while (true) {
    HarmonicAccumulator block(p.frequency);
    const double before = ledger_sum().dissipated();
    for (std::uint64_t i = 0; i < block_steps; ++i) step(&block);
    block_power.push_back((ledger_sum().dissipated() - before) / (static_cast<double>(block_steps) * dt));
    block_force.push_back(block.amplitude());
    const std::size_t n = block_power.size();
    if (n >= 2) {
      r.relative_change = std::max(relative_change(block_power[n - 1], block_power[n - 2]),
                                   relative_change(block_force[n - 1], block_force[n - 2]));
      if (r.relative_change <= o.rule.tolerance) {
        r.settled = true;
        break;
      }
    }
    if (n >= 2 && k + block_steps > max_steps) break;
  }
  if (on_steps) on_steps(k - reported);
  r.blocks = block_power.size();
  r.cycles = static_cast<double>(k) / static_cast<double>(spc);
  r.power_standard_error = sample_statistic(block_power).standard_error();
  r.force_amplitude_standard_error = sample_statistic(block_force).standard_error();

  const dem::EnergyLedger ledger_end = ledger_sum();
  const double window = static_cast<double>(k - warmup_steps) * dt;
  const dem::Dissipation pp = ledger_end.particle_particle - ledger_measure.particle_particle;
  const dem::Dissipation pw = ledger_end.particle_wall - ledger_measure.particle_wall;
  r.dissipation_pp = pp;
  r.dissipation_pw = pw;
  r.dissipated_power = (pp.total() + pw.total()) / window;
  r.drive_power = (ledger_end.wall_work - ledger_measure.wall_work) / window;
  r.effective_mass = -drive_force.sin_part() / (p.amplitude * w * w);
  r.effective_damping = drive_force.cos_part() / (p.amplitude * w);
  r.effective_mass_ratio = prepared.particle_mass > 0 ? r.effective_mass / prepared.particle_mass : 0.0;
  r.loss_factor = r.effective_mass != 0.0 ? r.effective_damping / (w * r.effective_mass) : 0.0;
  // Harmonic of F_bed = -F_drive: same amplitude, phase shifted by pi.
  r.force_amplitude = drive_force.amplitude();
  r.force_phase = std::remainder(drive_force.phase() + kPi, 2.0 * kPi);
  r.mean_force = mean_force / static_cast<double>(std::max<std::uint64_t>(drive_force.samples(), 1));
  const double dissipated = ledger_end.dissipated() - ledger_start.dissipated();
  const double work = ledger_end.wall_work - ledger_start.wall_work;
  const double residual = energy_sum() - energy_start + dissipated - work;
  r.balance_residual = dissipated > 0 ? residual / dissipated : residual;

  if (observer) observer->finished();
  return r;
}

}  // namespace pdamp::study
