#include "pdamp/study/frf_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "pdamp/core/error.hpp"
#include "pdamp/dem/cavity_overlap.hpp"
#include "pdamp/core/parallel.hpp"
#include "pdamp/core/progress.hpp"
#include "pdamp/coupling/coupled_system.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/coupled_recording.hpp"
#include "pdamp/io/frf_plots.hpp"
#include "pdamp/io/run_manifest.hpp"
#include "pdamp/io/table.hpp"

namespace pdamp::study {

namespace {

// Everything a case needs to run its frequency points.
struct PreparedCase {
  std::vector<dem::DamperSetup> setups;
  std::vector<dem::ParticleBed> beds;  // settled
  const coupling::CoupledStructure* structure = nullptr;
  bool empty = true;                   // no particle at all: linear response
};

double cavity_scale_of(const StudyCase& sc) {
  for (const auto& [name, v] : sc.values)
    if (name == "cavity_scale") return v;
  return 1.0;
}


void finish_case(CaseResult& cr, const FrfStudyResult& r) {
  std::vector<double> f, a;
  std::vector<std::size_t> order(cr.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return cr.points[x].frequency < cr.points[y].frequency; });
  for (std::size_t i : order) {
    f.push_back(cr.points[i].frequency);
    a.push_back(cr.points[i].responses.at(0).displacement.amplitude);
    cr.all_settled = cr.all_settled && cr.points[i].settled;
  }
  cr.peak = peak_metrics(f, a);
  // The empty structure sampled at the same frequencies and refined the same way, so that a
  // linear case compares at exactly 0 dB and sweep resolution does not pass for damping.
  std::vector<double> ref;
  for (double fi : f) ref.push_back(std::abs(coupling::linear_response(*r.reference_structure, fi).at(0)));
  cr.reference_peak = peak_metrics(f, ref).amplitude * cr.info.amplitude;
  cr.reduction_db = reduction_db(cr.peak.amplitude, cr.reference_peak);
  cr.reduction_percent = reduction_percent(cr.peak.amplitude, cr.reference_peak);
  cr.exact_reference_peak = r.baseline_peak.amplitude * cr.info.amplitude;
  cr.reduction_exact_db = reduction_db(cr.peak.amplitude, cr.exact_reference_peak);
  double best = 1e300;
  for (std::size_t i = 0; i < cr.points.size(); ++i) {
    const double d = std::abs(cr.points[i].frequency - cr.peak.frequency);
    if (d < best) { best = d; cr.resonance_point = i; }
  }
}

}  // namespace

FrfStudyResult run_frf_study(const config::CaseConfig& c, const FrfStudyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FrfStudyResult r;
  io::write_file_atomic(c.run.output + "/resolved.toml", c.resolved_toml);
  // Runs: every case on every fill seed, case-major. Below, `cases[k]` is run k's case.
  const std::vector<StudyCase> study_cases = expand_study(c);
  const std::vector<std::uint64_t> seeds = fill_seeds(c.run);
  r.fill_seeds = seeds.size();
  std::vector<StudyCase> cases;
  std::vector<std::uint64_t> run_seed;
  for (const auto& sc : study_cases)
    for (std::uint64_t seed : seeds) {
      cases.push_back(sc);
      run_seed.push_back(seed);
    }
  r.parameters = study_parameter_names(c);
  const int jobs = resolve_jobs(options.jobs, c.run.jobs);

  // The structure (one per cavity scale: the cavities' placement depends on their size).
  std::map<double, std::unique_ptr<coupling::CoupledStructure>> structures;
  std::vector<PreparedCase> prepared(cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    Rng rng(run_seed[k]);
    for (std::size_t d = 0; d < cases[k].config.dampers.size(); ++d)
      prepared[k].setups.push_back(dem::make_damper_setup(cases[k].config.dampers[d], d, rng));
    dem::require_separate_cavities(prepared[k].setups, cases[k].config.dampers);
    auto& slot = structures[cavity_scale_of(cases[k])];
    if (!slot)
      slot = std::make_unique<coupling::CoupledStructure>(
          coupling::build_coupled_structure(cases[k].config, prepared[k].setups));
    prepared[k].structure = slot.get();
  }
  const coupling::CoupledStructure& base = *structures.begin()->second;
  r.reference_structure = &base;
  r.notes = base.notes;
  for (int k = 0; k < base.num_modes(); ++k) r.frequencies_hz.push_back(base.modes.omega[k] / (2 * M_PI));

  // The empty structure's linear response over the sweep range (per unit excitation).
  const auto [fmin_it, fmax_it] = std::minmax_element(c.sweep.frequencies.begin(), c.sweep.frequencies.end());
  const double fmin = *fmin_it, fmax = *fmax_it;
  const int grid = fmax > fmin ? 4001 : 1;
  for (int i = 0; i < grid; ++i) {
    const double f = grid == 1 ? fmin : fmin + (fmax - fmin) * i / (grid - 1);
    r.baseline_frequencies.push_back(f);
    r.baseline_amplitude.push_back(std::abs(coupling::linear_response(base, f).at(0)));
  }
  r.baseline_peak = exact_peak_metrics([&](double f) { return std::abs(coupling::linear_response(base, f).at(0)); },
                                       fmin, fmax, r.frequencies_hz);

  // Fill, settle and choose the step of every case (in parallel).
  r.cases.resize(cases.size());
  parallel_for(cases.size(), jobs, [&](std::size_t k) {
    const StudyCase& sc = cases[k];
    PreparedCase& pc = prepared[k];
    CaseResult& cr = r.cases[k];
    cr.info = sc;
    cr.fill_seed = run_seed[k];
    cr.seed_index = k % seeds.size();
    for (const auto& s : pc.setups) pc.empty = pc.empty && s.radii.empty();
    if (pc.empty) return;
    double v_cavity = 0.0;
    for (std::size_t d = 0; d < pc.setups.size(); ++d)
      for (double f : c.sweep.frequencies)
        v_cavity = std::max(v_cavity, coupling::linear_cavity_speed(*pc.structure, d, f) * sc.amplitude);
    const double v_max = sc.config.run.max_impact_speed.value_or(
        dem::default_impact_speed(pc.setups, v_cavity, sc.config.run.gravity));
    cr.time_step = dem::choose_time_step(sc.config.run, pc.setups, v_max, c.source_file);
    for (double f : c.sweep.frequencies)  // the structure's step: dem_substeps DEM steps
      dem::require_steps_per_cycle(cr.time_step.dt * sc.config.run.dem_substeps, f, c.sweep.origin);
    Rng rng(run_seed[k] + 1);
    for (const auto& s : pc.setups) {
      dem::ParticleBed bed = dem::make_bed(s, sc.config.run.gravity);
      dem::SettleSettings settle{cr.time_step.dt, sc.config.run.settle_time_limit,
                                 sc.config.run.settle_kinetic_tolerance, {}};
      if (!options.quiet)  // status lines of long fills
        settle.report = [](const std::string& line) { std::fprintf(stderr, "pdamp: filling %s\n", line.c_str()); };
      cr.fills.push_back(dem::fill_cavity(bed, s.radii, s.density, s.fill, settle, rng,
                                          fmt::format("{}: {}.particles (case {})", c.source_file, s.name, k)));
      cr.particles += cr.fills.back().count;
      cr.particle_mass += cr.fills.back().particle_mass;
      pc.beds.push_back(std::move(bed));
    }
  });

  // The frequency points: (case, frequency) tasks, or one task per case for a continuation sweep.
  const SteadyStateRule rule = steady_state_rule(c.sweep);
  const bool continuation = c.sweep.mode != config::SweepConfig::Mode::Independent;
  const std::size_t nf = c.sweep.frequencies.size();
  std::uint64_t expected = 0;
  for (std::size_t k = 0; k < cases.size(); ++k)
    if (!prepared[k].empty)
      for (double f : c.sweep.frequencies) expected += expected_point_steps(f, r.cases[k].time_step.dt, rule);
  Progress progress("pdamp run", expected, "steps");
  progress.set_enabled(!options.quiet);
  for (auto& cr : r.cases) cr.points.assign(nf, {});
  std::vector<std::vector<char>> done(cases.size(), std::vector<char>(nf, 0));
  std::mutex mutex;
  auto record = [&](std::size_t k, std::size_t i, FrequencyPointResult res) {
    std::lock_guard lock(mutex);
    r.cases[k].points[i] = std::move(res);
    done[k][i] = 1;
    // Results so far, written atomically: a killed run keeps every finished point.
    FrfStudyResult partial;
    partial.parameters = r.parameters;
    partial.baseline_peak = r.baseline_peak;
    for (std::size_t q = 0; q < r.cases.size(); ++q) {
      CaseResult cr = r.cases[q];
      cr.points.clear();
      for (std::size_t j = 0; j < nf; ++j)
        if (done[q][j]) cr.points.push_back(r.cases[q].points[j]);
      if (!cr.points.empty()) partial.cases.push_back(std::move(cr));
    }
    io::write_file_atomic(c.run.output + "/frf.csv", frf_csv(partial, c));
    io::write_file_atomic(c.run.output + "/energy.csv", energy_csv(partial, c));
  };
  // The recorded point (output.time_history, output.vtk_every): one run, one frequency.
  const RecordingRequest request{c.output.time_history, static_cast<std::uint64_t>(c.output.history_every),
                                 static_cast<std::uint64_t>(c.output.vtk_every), c.output.record_cycles};
  const auto record_run = static_cast<std::size_t>(c.output.record_run);
  std::size_t record_point = 0;
  if (request.any()) {
    if (record_run >= cases.size())
      throw InputError(fmt::format("{}: output.record_run = {}: the study has {} run(s), allowed 0 .. {}", c.source_file,
                                   record_run, cases.size(), cases.size() - 1));
    const double target = c.output.record_frequency > 0 ? c.output.record_frequency : r.baseline_peak.frequency;
    for (std::size_t i = 1; i < nf; ++i)
      if (std::abs(c.sweep.frequencies[i] - target) < std::abs(c.sweep.frequencies[record_point] - target))
        record_point = i;
    r.recording_note = prepared[record_run].empty
                           ? fmt::format("output: run {} holds no particles (a linear point): nothing to record; "
                                         "choose another with output.record_run", record_run)
                           : fmt::format("output: recording run {} at {:.6g} Hz", record_run,
                                         c.sweep.frequencies[record_point]);
  }
  auto run_point = [&](std::size_t k, std::size_t i, coupling::CoupledSystem* system, bool start_linear) {
    const double f = c.sweep.frequencies[i];
    if (prepared[k].empty) {
      record(k, i, linear_frequency_point(*prepared[k].structure, f, cases[k].amplitude));
      return;
    }
    std::optional<PointRecorder> recorder;
    if (request.any() && k == record_run && i == record_point) {
      const auto spc = static_cast<std::uint64_t>(std::ceil(1.0 / (f * r.cases[k].time_step.dt * c.run.dem_substeps) - 1e-9));
      recorder.emplace(request, f, spc);
    }
    // A point that needs more blocks than expected extends the total as it goes (honest ETA).
    const std::uint64_t budget = expected_point_steps(f, r.cases[k].time_step.dt, rule);
    std::uint64_t used = 0;
    record(k, i, run_frequency_point(*system, f, cases[k].amplitude, r.cases[k].time_step.dt, rule, start_linear,
                                     [&](std::uint64_t n) {
                                       if (used + n > budget) progress.add_total(used + n - std::max(used, budget));
                                       used += n;
                                       progress.advance(n);
                                     },
                                     c.run.dem_substeps, recorder ? &*recorder : nullptr));
    if (recorder) {
      PointRecording rec = recorder->take();
      rec.run = k;
      for (const auto& q : c.responses) rec.response_names.push_back(q.name);
      std::lock_guard lock(mutex);
      r.recording = std::move(rec);
    }
  };
  if (continuation) {
    parallel_for(cases.size(), jobs, [&](std::size_t k) {
      coupling::CoupledSystem system(*prepared[k].structure, prepared[k].beds, prepared[k].setups);
      for (std::size_t i = 0; i < nf; ++i) run_point(k, i, &system, i == 0);
    });
  } else {
    parallel_for(cases.size() * nf, jobs, [&](std::size_t t) {
      const std::size_t k = t / nf, i = t % nf;
      if (prepared[k].empty) return run_point(k, i, nullptr, true);
      coupling::CoupledSystem system(*prepared[k].structure, prepared[k].beds, prepared[k].setups);
      run_point(k, i, &system, true);
    });
  }
  progress.finish();
  for (auto& cr : r.cases) finish_case(cr, r);
  r.summaries = summarise_cases(r.cases, seeds.size());
  r.reference_structure = nullptr;  // the structures live only during the run
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  io::write_file_atomic(c.run.output + "/frf.csv", frf_csv(r, c));
  io::write_file_atomic(c.run.output + "/energy.csv", energy_csv(r, c));
  io::write_file_atomic(c.run.output + "/cases.csv", cases_csv(r, c));
  io::write_file_atomic(c.run.output + "/runs.csv", runs_csv(r, c));
  io::write_file_atomic(c.run.output + "/summary.json", frf_summary_json(r, c));
  {
    io::Table b({"frequency_Hz", "frf_displacement_per_unit_load"});
    for (std::size_t i = 0; i < r.baseline_frequencies.size(); ++i)
      b.add_row({io::Table::number(r.baseline_frequencies[i]), io::Table::number(r.baseline_amplitude[i])});
    io::write_file_atomic(c.run.output + "/baseline.csv", b.csv());
  }
  double particle_steps = 0.0;
  std::uint64_t steps = 0;
  for (const auto& cr : r.cases)
    for (const auto& p : cr.points) {
      steps += p.steps;
      particle_steps += static_cast<double>(p.steps) * static_cast<double>(cr.particles);
    }
  io::write_file_atomic(c.run.output + "/manifest.json",
                        io::run_manifest(c, r.wall_seconds, steps, particle_steps, jobs));
  if (!r.recording.empty()) io::write_recording(c.run.output, r.recording);
  if (options.plot && c.output.plot) io::plot_frf(c.run.output, r.parameters, options.quiet);
  return r;
}

}  // namespace pdamp::study
