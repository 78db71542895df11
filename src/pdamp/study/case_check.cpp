#include "pdamp/study/case_check.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <thread>

#include <unistd.h>

#include "pdamp/dem/cavity_overlap.hpp"
#include "pdamp/core/progress.hpp"
#include "pdamp/coupling/coupled_structure.hpp"
#include "pdamp/study/frequency_point.hpp"
#include "pdamp/study/isolated_damper.hpp"
#include "pdamp/study/study_cases.hpp"
#include "pdamp/study/sweep_warnings.hpp"

namespace pdamp::study {

namespace {

// "1, 2, 3" (or "1 .. 8" for many consecutive seeds, "3, 17, 40, 41, ..., 99" for a long list).
std::string seed_list(const config::RunConfig& run) {
  const auto seeds = fill_seeds(run);
  if (seeds.size() > 4 && seeds.back() - seeds.front() == seeds.size() - 1)
    return fmt::format("{} .. {}", seeds.front(), seeds.back());
  if (seeds.size() > 5)
    return fmt::format("{}, ..., {}", fmt::join(seeds.begin(), seeds.begin() + 4, ", "), seeds.back());
  return fmt::format("{}", fmt::join(seeds, ", "));
}

// The trial that measures the speed is bounded in size and time whatever the case asks for: at
// most kTrialSpheres spheres (trial_setup; the rate per particle-step hardly depends on the count,
// the cost of a step being linear in it), a fall into contact of at most
// 30 ms simulated, 20000 steps or 2 s of wall time, then 200 timed steps or 2 s. `pdamp check` on
// 5e7 spheres took minutes and gigabytes when the whole bed was built.
constexpr std::size_t kTrialSpheres = 4000;
constexpr double kTrialWallSeconds = 2.0;

// Memory of a run: a sphere costs about kBytesPerSphere while it is stepped (its arrays, the
// neighbour list with its contact histories, the cell grid), measured as the growth of the peak
// resident size from 5 000 to 20 000 spheres (1.55 kB a sphere, release build); every worker
// thread steps its own copy of the bed.
constexpr double kBytesPerSphere = 1600.0;
constexpr double kBaseBytes = 16.0e6;

// The damper as the trial builds it: at most kTrialSpheres of its spheres in its cavity scaled
// down by the same volume ratio, so that the trial bed has the real one's fill fraction (and the
// lattice the spheres are inserted on is small: for 1e6 spheres, building it took minutes). A
// dimension is not scaled below three of the largest spheres; the count then shrinks with the
// volume instead.
dem::DamperSetup trial_setup(const dem::DamperSetup& d) {
  if (d.radii.size() <= kTrialSpheres) return d;
  dem::DamperSetup t;  // every field but the radii (5e7 of them are 400 MB)
  t.name = d.name;
  t.rest_center = d.rest_center;
  t.rest_rotation = d.rest_rotation;
  t.density = d.density;
  t.particle_material = d.particle_material;
  t.wall_material = d.wall_material;
  t.contacts = d.contacts;
  t.fill = d.fill;
  const double d_max = 2.0 * *std::max_element(d.radii.begin(), d.radii.end());
  const double s = std::cbrt(static_cast<double>(kTrialSpheres) / static_cast<double>(d.radii.size()));
  const Vec3 h = d.geometry.half_extent();
  auto scaled = [&](double x) { return std::max(x * s, std::min(x, 1.5 * d_max)); };
  const Vec3 h2{scaled(h.x), scaled(h.y), scaled(h.z)};
  t.geometry = d.geometry.shape() == dem::CavityShape::Box ? dem::CavityGeometry::box(2.0 * h2)
                                                            : dem::CavityGeometry::cylinder(2.0 * h2.x, 2.0 * h2.z);
  const double ratio = t.geometry.volume() / d.geometry.volume();
  const auto n = static_cast<std::size_t>(std::min(static_cast<double>(kTrialSpheres),
                                                   std::floor(ratio * static_cast<double>(d.radii.size()))));
  t.radii.assign(d.radii.begin(), d.radii.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(n, 1)));
  t.requested_count = t.radii.size();
  return t;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Particle-steps per second of one bed, from a short timed trial after the freshly inserted bed
// has fallen into contact (untimed); both phases bounded as above.
double trial_rate(dem::ParticleBed& bed, double dt) {
  if (bed.particles().size() == 0) return 0.0;
  bed.prepare(bed.pose(), dt);
  const auto fall = static_cast<int>(std::min(20000.0, 0.03 / dt));
  const auto t_fall = std::chrono::steady_clock::now();
  for (int k = 0; k < fall && (k % 64 != 0 || seconds_since(t_fall) < kTrialWallSeconds); ++k) bed.step(dt, bed.pose());
  const auto t0 = std::chrono::steady_clock::now();
  int n = 0;
  for (; n < 200 && (n % 16 != 0 || seconds_since(t0) < kTrialWallSeconds); ++n) bed.step(dt, bed.pose());
  const double sec = seconds_since(t0);
  return sec > 0 ? static_cast<double>(n) * static_cast<double>(bed.particles().size()) / sec : 0.0;
}

// "about 1.2 GB of memory (...)", with a warning when above this machine's memory.
std::string memory_line(std::size_t largest_bed, std::size_t workers) {
  const double bytes = kBaseBytes + kBytesPerSphere * static_cast<double>(largest_bed) * static_cast<double>(workers);
  const double phys = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  std::string s = fmt::format("peak memory about {:.3g} GB ({} spheres in the largest case x {} worker(s) x {:.2g} kB a "
                              "sphere)",
                              bytes * 1e-9, largest_bed, workers, kBytesPerSphere * 1e-3);
  if (phys > 0 && bytes > phys)
    s += fmt::format(" -- WARNING: more than this machine's {:.3g} GB; lower run.jobs or the sphere count", phys * 1e-9);
  return s + "\n";
}

std::string check_coupled(const config::CaseConfig& c) {
  std::string s = fmt::format("{}: valid\n", c.source_file);
  const auto cases = expand_study(c);
  Rng rng0(c.run.seed);
  std::vector<dem::DamperSetup> base_setups;
  for (std::size_t k = 0; k < c.dampers.size(); ++k) base_setups.push_back(dem::make_damper_setup(cases[0].config.dampers[k], k, rng0));
  const coupling::CoupledStructure st = coupling::build_coupled_structure(cases[0].config, base_setups);
  s += fmt::format("structure: {}\n", st.source);
  for (const auto& w : st.warnings) s += fmt::format("  warning: {}\n", w);
  for (const auto& line : st.summary) s += fmt::format("  {}\n", line);
  s += st.quality;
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
  if (c.sweep.refine && c.sweep.mode == config::SweepConfig::Mode::Independent && c.sweep.refine_points > 0)
    s += fmt::format("refinement: up to {} more points per run around its peak and half-power points (sweep.refine_points, "
                     "to sweep.refine_tolerance = {:g}); the run-time estimate below counts the requested frequencies "
                     "only, each added point costs about as much as one of them\n",
                     c.sweep.refine_points, c.sweep.refine_tolerance);
  const SteadyStateRule rule = steady_state_rule(c.sweep);
  double particle_steps = 0.0, particle_steps_max = 0.0, rate = 0.0, settle_particle_steps = 0.0;
  std::size_t largest_case = 0;
  for (const auto& sc : cases) {
    Rng rng(c.run.seed);
    std::vector<dem::DamperSetup> setups;
    for (std::size_t k = 0; k < sc.config.dampers.size(); ++k)
      setups.push_back(dem::make_damper_setup(sc.config.dampers[k], k, rng));
    dem::require_separate_cavities(setups, sc.config.dampers);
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
    for (double f : c.sweep.frequencies) dem::require_steps_per_cycle(ts.dt * sc.config.run.dem_substeps, f, c.sweep.origin);
    double steps = 0.0, steps_max = 0.0;  // in double: a sum over 1e5 frequencies need not fit 64 bits
    for (double f : c.sweep.frequencies) {
      steps += static_cast<double>(expected_point_steps(f, ts.dt, rule));
      steps_max += std::ceil(rule.max_cycles) * std::ceil(1.0 / (f * ts.dt));
    }
    particle_steps += static_cast<double>(steps) * static_cast<double>(seeds) * static_cast<double>(n);
    settle_particle_steps += std::ceil(sc.config.run.settle_time_limit / ts.dt) * static_cast<double>(seeds * n);
    largest_case = std::max(largest_case, n);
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
      const dem::DamperSetup t = trial_setup(setups[0]);
      dem::ParticleBed bed = dem::make_bed(t, sc.config.run.gravity);
      dem::insert_particles(bed, t.radii, t.density, sc.config.run.gravity, rng,
                            fmt::format("{}: {}.particles", c.source_file, t.name));
      rate = trial_rate(bed, ts.dt);
    }
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const double est = rate > 0 ? particle_steps / rate : 0.0, est_max = rate > 0 ? particle_steps_max / rate : 0.0;
  s += fmt::format("estimated run time on {} cores: about {} if every point is steady after two blocks, at most {} "
                   "(every point to sweep.max_cycles); {:.3g} particle-steps/s per core\n",
                   cores, Progress::format_duration(est / cores), Progress::format_duration(est_max / cores), rate);
  // Filling and settling: each case and fill seed pours and settles its beds once, for at most
  // run.settle_time_limit of simulated time each.
  s += fmt::format("filling and settling: at most {:.0f} particle-steps in all (run.settle_time_limit = {:g} s per fill): "
                   "at most {} on {} cores\n",
                   settle_particle_steps, c.run.settle_time_limit,
                   Progress::format_duration(rate > 0 ? settle_particle_steps / rate / cores : 0.0), cores);
  const std::size_t jobs = c.run.jobs > 0 ? static_cast<std::size_t>(c.run.jobs) : cores;
  s += memory_line(largest_case, std::max<std::size_t>(1, std::min(jobs, cases.size() * seeds)));
  return s;
}

}  // namespace

std::string check_case(const config::CaseConfig& c) {
  if (c.coupled()) return check_coupled(c);
  std::string s = fmt::format("{}: valid\n", c.source_file);
  Rng rng(c.run.seed);
  std::vector<dem::DamperSetup> setups;
  for (std::size_t k = 0; k < c.dampers.size(); ++k) setups.push_back(dem::make_damper_setup(c.dampers[k], k, rng));
  dem::require_separate_cavities(setups, c.dampers);
  const double v_drive = max_drive_velocity(c, setups);
  const double v_max = c.run.max_impact_speed.value_or(dem::default_impact_speed(setups, v_drive, c.run.gravity));
  const dem::TimeStepReport ts = dem::choose_time_step(c.run, setups, v_max, c.source_file);
  require_drive_resolved(c, ts.dt);
  std::size_t particles = 0, largest_bed = 0;
  double rate = 0.0;  // particle-steps per second
  for (const auto& d : setups) {
    double mass = 0.0;
    for (double r : d.radii) mass += d.density * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
    s += fmt::format("{}: {}, volume {:.4g} m^3; {} spheres, particle mass {:.4g} kg\n", d.name, d.geometry.describe(),
                     d.geometry.volume(), d.radii.size(), mass);
    dem::require_capacity(d.geometry, d.radii, d.fill, fmt::format("{}: {}.particles", c.source_file, d.name));
    if (!d.radii.empty()) s += fmt::format("  {}\n", dem::describe_planned_fill(d.geometry, d.radii, d.fill));
    const dem::DamperSetup t = trial_setup(d);
    dem::ParticleBed bed = dem::make_bed(t, c.run.gravity);
    dem::insert_particles(bed, t.radii, t.density, c.run.gravity, rng, fmt::format("{}: {}.particles", c.source_file, d.name));
    particles += d.radii.size();
    largest_bed = std::max(largest_bed, d.radii.size());
    if (!d.radii.empty()) {
      bed.prepare(bed.pose(), ts.dt);
      const auto t0 = std::chrono::steady_clock::now();
      int n = 0;
      for (; n < 200 && (n % 16 != 0 || seconds_since(t0) < kTrialWallSeconds); ++n) bed.step(ts.dt, bed.pose());
      const double sec = seconds_since(t0);
      rate = sec > 0 ? static_cast<double>(n) * static_cast<double>(bed.particles().size()) / sec : 0.0;
    }
  }
  s += fmt::format("Rayleigh step {:.4g} s; Hertz contact duration {:.4g} s at {:.3g} m/s; dt {:.4g} s "
                   "(safe limit {:.4g} s: {}){}\n",
                   ts.rayleigh, ts.contact_duration, ts.max_impact_speed, ts.dt, ts.limit, ts.limiting_rule,
                   ts.safe ? "" : " -- UNSAFE, forced");
  if (c.structure.kind == config::StructureKind::Prescribed && ts.dt > 0) {
    IsolatedDamperOptions o;
    o.rule = steady_state_rule(c.sweep);
    const std::size_t seeds = fill_seeds(c.run).size(), points = c.structure.prescribed.points().size();
    // Sums in double: one point's count is below 1e16 (dem::kMaxStepsPerCycle), their sum over
    // points and seeds need not fit 64 bits.
    double steps = 0, steps_max = 0;
    for (const auto& pt : c.structure.prescribed.points()) {
      steps += static_cast<double>(drive_point_steps(ts.dt, {pt.amplitude, pt.frequency}, o));
      steps_max += static_cast<double>(drive_point_max_steps(ts.dt, {pt.amplitude, pt.frequency}, o));
    }
    steps *= static_cast<double>(seeds);
    steps_max *= static_cast<double>(seeds);
    for (double f : c.structure.prescribed.frequencies)
      s += fmt::format("  {:8.4g} Hz: {:.0f} steps per cycle\n", f, std::ceil(1.0 / (f * ts.dt)));
    s += fmt::format("steady state: {:g} cycles, then blocks of {:g} cycles until power and |F1| change by at most "
                     "{:g} between blocks, at most {:g} cycles\n",
                     o.rule.min_cycles, o.rule.block_cycles, o.rule.tolerance, o.rule.max_cycles);
    s += fmt::format("{} drive points x {} fill seed(s) ({}) = {} runs\n", points, seeds, seed_list(c.run),
                     points * seeds);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    auto time = [&](double n) {
      return rate > 0 ? n * static_cast<double>(particles) / rate : 0.0;
    };
    s += fmt::format("{:.0f} steps if every point is steady after two blocks, at most {:.0f}; estimated run time {} on one "
                     "core, about {} on {} cores, at most {} (settling not included)\n",
                     steps, steps_max, Progress::format_duration(time(steps)),
                     Progress::format_duration(time(steps) / cores), cores,
                     Progress::format_duration(time(steps_max) / cores));
    // Filling and settling: every fill seed pours and settles its bed once, for at most
    // run.settle_time_limit of simulated time (pouring batches included).
    const double settle_steps = std::ceil(c.run.settle_time_limit / ts.dt);
    s += fmt::format("filling and settling: at most {:.0f} steps per fill (run.settle_time_limit = {:g} s), x {} fill(s): "
                     "at most {} on one core\n",
                     settle_steps, c.run.settle_time_limit, seeds,
                     Progress::format_duration(time(settle_steps * static_cast<double>(seeds))));
    const std::size_t jobs = c.run.jobs > 0 ? static_cast<std::size_t>(c.run.jobs) : cores;
    s += memory_line(largest_bed, std::max<std::size_t>(1, std::min(jobs, points * seeds)));
  }
  return s;
}

}  // namespace pdamp::study
