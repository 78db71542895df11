#include "pdamp/study/case_check.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <thread>

#include "pdamp/core/progress.hpp"
#include "pdamp/coupling/coupled_structure.hpp"
#include "pdamp/study/frequency_point.hpp"
#include "pdamp/study/isolated_damper.hpp"
#include "pdamp/study/study_cases.hpp"
#include "pdamp/study/sweep_warnings.hpp"

namespace pdamp::study {

namespace {

// "1, 2, 3" (or "1 .. 8" for many).
std::string seed_list(const config::RunConfig& run) {
  const auto seeds = fill_seeds(run);
  if (seeds.size() > 4) return fmt::format("{} .. {}", seeds.front(), seeds.back());
  return fmt::format("{}", fmt::join(seeds, ", "));
}

// Particle-steps per second of one bed, from a short timed trial (200 steps) after the freshly
// inserted bed has fallen into contact (up to 30 ms, at most 20000 steps, untimed).
double trial_rate(dem::ParticleBed& bed, double dt) {
  if (bed.particles().size() == 0) return 0.0;
  bed.prepare(bed.pose(), dt);
  const auto fall = static_cast<int>(std::min(20000.0, 0.03 / dt));
  for (int k = 0; k < fall; ++k) bed.step(dt, bed.pose());
  const auto t0 = std::chrono::steady_clock::now();
  const int n = 200;
  for (int k = 0; k < n; ++k) bed.step(dt, bed.pose());
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sec > 0 ? static_cast<double>(n) * static_cast<double>(bed.particles().size()) / sec : 0.0;
}

std::string check_coupled(const config::CaseConfig& c) {
  std::string s = fmt::format("{}: valid\n", c.source_file);
  const auto cases = expand_study(c);
  Rng rng0(c.run.seed);
  std::vector<dem::DamperSetup> base_setups;
  for (std::size_t k = 0; k < c.dampers.size(); ++k) base_setups.push_back(dem::make_damper_setup(cases[0].config.dampers[k], k, rng0));
  const coupling::CoupledStructure st = coupling::build_coupled_structure(cases[0].config, base_setups);
  for (const auto& n : st.notes) s += n + "\n";
  s += fmt::format("structure: {} nodes, {} modes kept:", st.model.num_nodes(), st.num_modes());
  for (int k = 0; k < st.num_modes(); ++k) s += fmt::format(" {:.5g}", st.modes.omega[k] / (2 * 3.14159265358979323846));
  s += " Hz\n";
  double max_amplitude = 0.0;
  for (const auto& sc : cases) max_amplitude = std::max(max_amplitude, std::abs(sc.amplitude));
  for (const auto& w : sweep_warnings(c, st, max_amplitude)) s += w + "\n";
  const std::size_t seeds = fill_seeds(c.run).size();
  s += fmt::format("{} case(s) x {} fill seed(s) ({}) = {} runs, x {} frequencies ({}), {} response point(s)\n",
                   cases.size(), seeds, seed_list(c.run), cases.size() * seeds, c.sweep.frequencies.size(),
                   c.sweep.mode == config::SweepConfig::Mode::Independent ? "independent points" : "continuation sweep",
                   c.responses.size());
  const SteadyStateRule rule = steady_state_rule(c.sweep);
  double particle_steps = 0.0, particle_steps_max = 0.0, rate = 0.0;
  for (const auto& sc : cases) {
    Rng rng(c.run.seed);
    std::vector<dem::DamperSetup> setups;
    for (std::size_t k = 0; k < sc.config.dampers.size(); ++k)
      setups.push_back(dem::make_damper_setup(sc.config.dampers[k], k, rng));
    std::size_t n = 0;
    for (const auto& d : setups) {
      dem::require_capacity(d.geometry, d.radii, d.fill, fmt::format("{}: {}.particles (case {})", c.source_file, d.name, sc.index));
      n += d.radii.size();
    }
    std::string params;
    for (const auto& [name, v] : sc.values) params += fmt::format("{} = {:.4g}, ", name, v);
    if (n == 0) {
      s += fmt::format("  case {}: {}no particles: linear response\n", sc.index, params);
      continue;
    }
    double v_cav = 0.0;
    for (std::size_t d = 0; d < setups.size(); ++d)
      for (double f : c.sweep.frequencies) v_cav = std::max(v_cav, coupling::linear_cavity_speed(st, d, f) * sc.amplitude);
    const double v_max = sc.config.run.max_impact_speed.value_or(dem::default_impact_speed(setups, v_cav, sc.config.run.gravity));
    const dem::TimeStepReport ts = dem::choose_time_step(sc.config.run, setups, v_max, c.source_file);
    std::uint64_t steps = 0;
    double steps_max = 0.0;
    for (double f : c.sweep.frequencies) {
      steps += expected_point_steps(f, ts.dt, rule);
      steps_max += std::ceil(rule.max_cycles) * std::ceil(1.0 / (f * ts.dt));
    }
    particle_steps += static_cast<double>(steps * seeds) * static_cast<double>(n);
    particle_steps_max += steps_max * static_cast<double>(seeds * n);
    std::string fills;
    for (const auto& d : setups)
      if (!d.radii.empty()) fills += fmt::format("    {}: {}\n", d.name, dem::describe_planned_fill(d.geometry, d.radii, d.fill));
    s += fmt::format("  case {}: {}{} spheres, dt {:.4g} s (Rayleigh {:.4g} s, contact {:.4g} s at {:.3g} m/s), "
                     "{:.0f}-{:.0f} steps per cycle\n",
                     sc.index, params, n, ts.dt, ts.rayleigh, ts.contact_duration, ts.max_impact_speed,
                     std::ceil(1.0 / (*std::max_element(c.sweep.frequencies.begin(), c.sweep.frequencies.end()) * ts.dt)),
                     std::ceil(1.0 / (*std::min_element(c.sweep.frequencies.begin(), c.sweep.frequencies.end()) * ts.dt)));
    s += fills;
    if (rate == 0.0) {
      dem::ParticleBed bed = dem::make_bed(setups[0], sc.config.run.gravity);
      dem::insert_particles(bed, setups[0].radii, setups[0].density, sc.config.run.gravity, rng,
                            fmt::format("{}: {}.particles", c.source_file, setups[0].name));
      rate = trial_rate(bed, ts.dt);
    }
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const double est = rate > 0 ? particle_steps / rate : 0.0, est_max = rate > 0 ? particle_steps_max / rate : 0.0;
  s += fmt::format("estimated run time on {} cores: about {} if every point is steady after two blocks, at most {} "
                   "(every point to sweep.max_cycles); {:.3g} particle-steps/s per core\n",
                   cores, Progress::format_duration(est / cores), Progress::format_duration(est_max / cores), rate);
  return s;
}

}  // namespace

std::string check_case(const config::CaseConfig& c) {
  if (c.coupled()) return check_coupled(c);
  std::string s = fmt::format("{}: valid\n", c.source_file);
  Rng rng(c.run.seed);
  std::vector<dem::DamperSetup> setups;
  for (std::size_t k = 0; k < c.dampers.size(); ++k) setups.push_back(dem::make_damper_setup(c.dampers[k], k, rng));
  const double v_drive = max_drive_velocity(c, setups);
  const double v_max = c.run.max_impact_speed.value_or(dem::default_impact_speed(setups, v_drive, c.run.gravity));
  const dem::TimeStepReport ts = dem::choose_time_step(c.run, setups, v_max, c.source_file);
  std::size_t particles = 0;
  double trial_rate = 0.0;  // particle-steps per second
  for (const auto& d : setups) {
    double mass = 0.0;
    for (double r : d.radii) mass += d.density * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
    s += fmt::format("{}: {}, volume {:.4g} m^3; {} spheres, particle mass {:.4g} kg\n", d.name, d.geometry.describe(),
                     d.geometry.volume(), d.radii.size(), mass);
    dem::require_capacity(d.geometry, d.radii, d.fill, fmt::format("{}: {}.particles", c.source_file, d.name));
    if (!d.radii.empty()) s += fmt::format("  {}\n", dem::describe_planned_fill(d.geometry, d.radii, d.fill));
    dem::ParticleBed bed = dem::make_bed(d, c.run.gravity);
    dem::insert_particles(bed, d.radii, d.density, c.run.gravity, rng, fmt::format("{}: {}.particles", c.source_file, d.name));
    particles += d.radii.size();
    if (!d.radii.empty()) {
      bed.prepare(bed.pose(), ts.dt);
      const auto t0 = std::chrono::steady_clock::now();
      const int n = 200;
      for (int k = 0; k < n; ++k) bed.step(ts.dt, bed.pose());
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      trial_rate = sec > 0 ? static_cast<double>(n) * static_cast<double>(d.radii.size()) / sec : 0.0;
    }
  }
  s += fmt::format("Rayleigh step {:.4g} s; Hertz contact duration {:.4g} s at {:.3g} m/s; dt {:.4g} s "
                   "(safe limit {:.4g} s: {}){}\n",
                   ts.rayleigh, ts.contact_duration, ts.max_impact_speed, ts.dt, ts.limit, ts.limiting_rule,
                   ts.safe ? "" : " -- UNSAFE, forced");
  if (c.structure.kind == "prescribed" && ts.dt > 0) {
    IsolatedDamperOptions o;
    o.rule = steady_state_rule(c.sweep);
    const std::size_t seeds = fill_seeds(c.run).size(), points = c.structure.prescribed.points().size();
    std::uint64_t steps = 0, steps_max = 0;
    for (const auto& pt : c.structure.prescribed.points()) {
      steps += drive_point_steps(ts.dt, {pt.amplitude, pt.frequency}, o);
      steps_max += drive_point_max_steps(ts.dt, {pt.amplitude, pt.frequency}, o);
    }
    steps *= seeds;
    steps_max *= seeds;
    for (double f : c.structure.prescribed.frequencies)
      s += fmt::format("  {:8.4g} Hz: {:.0f} steps per cycle\n", f, std::ceil(1.0 / (f * ts.dt)));
    s += fmt::format("steady state: {:g} cycles, then blocks of {:g} cycles until power and |F1| change by at most "
                     "{:g} between blocks, at most {:g} cycles\n",
                     o.rule.min_cycles, o.rule.block_cycles, o.rule.tolerance, o.rule.max_cycles);
    s += fmt::format("{} drive points x {} fill seed(s) ({}) = {} runs\n", points, seeds, seed_list(c.run),
                     points * seeds);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    auto time = [&](std::uint64_t n) {
      return trial_rate > 0 ? static_cast<double>(n) * static_cast<double>(particles) / trial_rate : 0.0;
    };
    s += fmt::format("{} steps if every point is steady after two blocks, at most {}; estimated run time {} on one "
                     "core, about {} on {} cores, at most {} (settling not included)\n",
                     steps, steps_max, Progress::format_duration(time(steps)),
                     Progress::format_duration(time(steps) / cores), cores,
                     Progress::format_duration(time(steps_max) / cores));
  }
  return s;
}

}  // namespace pdamp::study
