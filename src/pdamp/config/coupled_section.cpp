// [excitation], [sweep], [[response]] and [study]: the frequency-response study of a
// finite-element structure carrying particle dampers.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pdamp/config/sections.hpp"
#include "pdamp/core/direction.hpp"

namespace pdamp::config {

namespace {
// The parameters a study may vary, in documentation order.
constexpr KeySpec kCoupledKeys[] = {
    {.path = "excitation", .type = ValueType::Table, .default_toml = "-",
     .doc = "The harmonic drive of a finite-element structure (required for plate, beam, sdof, mesh)."},
    {.path = "excitation.kind", .type = ValueType::String, .default_toml = "\"force\"", .choices = "force|base",
     .doc = "`force`: F sin(2 pi f t) at `point` along `direction`; `base`: the supports (clamps, springs) "
            "move with acceleration a sin(2 pi f t) along `direction`."},
    {.path = "excitation.point", .type = ValueType::Vec3, .unit = "m", .default_toml = "-", .min = -1.0e4, .max = 1.0e4,
     .doc = "Where the force acts (a force needs this or `node_set`); must lie in the material."},
    {.path = "excitation.node_set", .type = ValueType::String, .default_toml = "-",
     .doc = "Instead of `point`: the force is shared equally by the nodes of this named set (a physical point "
            "of a mesh names one node)."},
    {.path = "excitation.direction", .type = ValueType::Vec3, .unit = "1", .default_toml = "[0, 0, 1]",
     .doc = "Direction of the force or of the base motion (normalised)."},
    {.path = "excitation.amplitude", .type = ValueType::RealList, .unit = "N or m/s^2", .default_toml = "",
     .min = 0.0, .max = 1.0e9, .min_exclusive = true,
     .doc = "Force amplitude (N) or base acceleration amplitude (m/s^2); a list adds a study axis."},
    {.path = "sweep", .type = ValueType::Table, .default_toml = "-", .doc = "Stepped-sine frequency sweep, and the steady-state rule of every point: a finite-element "
            "structure gives its frequencies here; a prescribed structure sweeps `structure.motion` and may give "
            "only `min_cycles`, `block_cycles`, `max_cycles` and `tolerance` here."},
    {.path = "sweep.frequencies", .type = ValueType::RealList, .unit = "Hz", .default_toml = "-", .min = 0.0,
     .max = 1.0e6, .min_exclusive = true, .doc = "Frequencies, or give start, stop and count."},
    {.path = "sweep.start", .type = ValueType::Real, .unit = "Hz", .default_toml = "-", .min = 0.0, .max = 1.0e6,
     .min_exclusive = true, .doc = "First frequency of a range."},
    {.path = "sweep.stop", .type = ValueType::Real, .unit = "Hz", .default_toml = "-", .min = 0.0, .max = 1.0e6,
     .min_exclusive = true, .doc = "Last frequency of a range."},
    {.path = "sweep.count", .type = ValueType::Integer, .unit = "1", .default_toml = "-", .min = 1, .max = 100000,
     .doc = "Number of frequencies of a range."},
    {.path = "sweep.spacing", .type = ValueType::String, .default_toml = "\"linear\"", .choices = "linear|log",
     .doc = "Spacing of a range."},
    {.path = "sweep.mode", .type = ValueType::String, .default_toml = "\"independent\"",
     .choices = "independent|up|down",
     .doc = "`independent`: every frequency starts from the settled bed (run in parallel); `up`/`down`: a "
            "continuation sweep carrying the particle and structure state from one frequency to the next."},
    {.path = "sweep.min_cycles", .type = ValueType::Real, .unit = "1", .default_toml = "20", .min = 0.0,
     .max = 1.0e6,
     .doc = "Cycles run before the first measuring block (the transient, not measured; rounded up to whole cycles)."},
    {.path = "sweep.block_cycles", .type = ValueType::Real, .unit = "1", .default_toml = "10", .min = 2.0,
     .max = 1.0e5, .doc = "Cycles per measuring block (rounded up to even: period doubling)."},
    {.path = "sweep.max_cycles", .type = ValueType::Real, .unit = "1", .default_toml = "400", .min = 2.0,
     .max = 1.0e7, .doc = "Most cycles per point; a point not steady by then is flagged unsettled (settled = 0)."},
    {.path = "sweep.tolerance", .type = ValueType::Real, .unit = "1", .default_toml = "0.01", .min = 0.0,
     .max = 1.0, .min_exclusive = true,
     .doc = "Steady when successive blocks change by at most this (relative): finite-element structure, the "
            "first-harmonic displacement at the first response point; prescribed structure, both the dissipated "
            "power and the first-harmonic wall force."},
    {.path = "sweep.refine", .type = ValueType::Boolean, .default_toml = "true",
     .doc = "Adaptive refinement of an independent sweep: after the requested frequencies, each run adds points "
            "(midpoints of its sampled intervals) beside its peak and in the intervals holding its half-power "
            "points, in rounds of 4, until the peak's frequency and amplitude are resolved to `refine_tolerance` "
            "or `refine_points` are spent. A continuation sweep (mode up/down) refines along its branch: while "
            "the branch jumps (a step changing the response 25 % beyond the linear curve's change), the midpoint "
            "of the jump's interval is run from the state after the point before it, halving the interval until "
            "it is narrower than `refine_tolerance` x f or `refine_points` are spent. Refined points are listed "
            "in frequency order (refined = 1)."},
    {.path = "sweep.refine_tolerance", .type = ValueType::Real, .unit = "1", .default_toml = "0.005", .min = 0.0,
     .max = 0.5, .min_exclusive = true,
     .doc = "Resolved when the samples either side of the highest lie within this fraction of the resonance "
            "frequency of it, the interpolated peak amplitude exceeds the highest sample by at most this "
            "fraction, and the intervals holding the half-power points are at most twice this fraction of the "
            "resonance frequency wide. A continuation sweep: its jump's interval narrower than this fraction of "
            "its midpoint frequency."},
    {.path = "sweep.refine_points", .type = ValueType::Integer, .unit = "1", .default_toml = "24", .min = 0,
     .max = 4000,
     .doc = "Most points refinement adds per run (rounded up to a multiple of 4, the points of one round); "
            "those not needed once resolved are recorded as skipped and cost nothing."},
    {.path = "response", .type = ValueType::TableArray, .default_toml = "-",
     .doc = "Response points (at least one for a finite-element structure); the first one defines the peak."},
    {.path = "response.name", .type = ValueType::String, .default_toml = "-", .doc = "Name in the tables (default: r<i>)."},
    {.path = "response.point", .type = ValueType::Vec3, .unit = "m", .default_toml = "-", .min = -1.0e4, .max = 1.0e4,
     .doc = "Where the response is measured (give this or `node_set`); must lie in the material."},
    {.path = "response.node_set", .type = ValueType::String, .default_toml = "-",
     .doc = "Instead of `point`: the mean motion of the nodes of this named set."},
    {.path = "response.direction", .type = ValueType::Vec3, .unit = "1", .default_toml = "[0, 0, 1]",
     .doc = "Direction of the measured motion (normalised)."},
    {.path = "study", .type = ValueType::Table, .default_toml = "-",
     .doc = "Parameter study: each key is a list; their cartesian product makes the cases. Values replace the "
            "corresponding setting of every damper."},
    {.path = "study.fill_ratio", .type = ValueType::RealList, .unit = "1", .default_toml = "-", .min = 0.0,
     .max = 1.0, .doc = "Fill ratios (0: the empty damper, computed from the linear response)."},
    {.path = "study.count", .type = ValueType::RealList, .unit = "1", .default_toml = "-", .min = 0.0,
     .max = 5.0e7, .doc = "Particle counts (whole numbers)."},
    {.path = "study.density", .type = ValueType::RealList, .unit = "kg/m^3", .default_toml = "-", .min = 1.0,
     .max = 1.0e5, .doc = "Particle densities."},
    {.path = "study.diameter", .type = ValueType::RealList, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 1.0, .min_exclusive = true, .doc = "Particle diameters."},
    {.path = "study.youngs_modulus", .type = ValueType::RealList, .unit = "Pa", .default_toml = "-", .min = 1.0e3,
     .max = 2.0e12, .doc = "Particle Young's moduli."},
    {.path = "study.friction", .type = ValueType::RealList, .unit = "1", .default_toml = "-", .min = 0.0,
     .max = 10.0, .doc = "Friction coefficients (particle-particle and particle-wall alike)."},
    {.path = "study.restitution", .type = ValueType::RealList, .unit = "1", .default_toml = "-", .min = 0.05,
     .max = 1.0, .doc = "Restitution coefficients (particle-particle and particle-wall alike)."},
    {.path = "study.cavity_scale", .type = ValueType::RealList, .unit = "1", .default_toml = "-", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Factors on the cavity dimensions (size, or diameter and length)."},
    {.path = "study.amplitude", .type = ValueType::RealList, .unit = "N or m/s^2", .default_toml = "-",
     .min = 0.0, .max = 1.0e9, .min_exclusive = true,
     .doc = "Excitation amplitudes (instead of a list in excitation.amplitude)."},
    {.path = "study.seed", .type = ValueType::RealList, .unit = "1", .default_toml = "-", .min = 0.0,
     .max = 9007199254740992.0,
     .doc = "Seeds of the random filling (whole numbers, no repeats): every case is run on the fill of each "
            "seed, an ensemble; runs.csv keeps one row per seed (`fill_seed`), cases.csv and summary.json give "
            "per case the ensemble mean, the sample standard deviation (`<figure>_sd_<unit>`) and the count "
            "(`seeds`) of every figure. Instead of run.seed and run.fill_seeds (K consecutive seeds)."},
};

// Bounds on what a case file may ask for. A case is at least one DEM run per frequency, seconds
// to hours each: 100 000 cases is beyond any single study, and the bound keeps a mistyped list
// from exhausting memory or the user's patience (docs/user-guide.md, "Limits").
constexpr std::size_t kMaxStudyCases = 100000;
constexpr std::size_t kMaxFrequencies = 100000;

constexpr const char* kStudyNames[] = {"fill_ratio", "count", "density", "diameter", "youngs_modulus",
                                       "friction", "restitution", "cavity_scale", "amplitude"};

bool is_fe_only(const Section& root, std::string_view key) { return root.has(key); }

Vec3 unit(const Section& s, std::string_view key) {
  const Vec3 v = unit_direction(s.vec3(key));  // exact for any components (core/direction.hpp)
  if (norm(v) == 0.0) s.fail(key, "must not be the zero vector");
  return v;
}

// The steady-state rule of [sweep], read for both studies.
void read_steady_rule(const Section& w, SweepConfig& sw) {
  sw.min_cycles = w.real("min_cycles");
  sw.block_cycles = 2.0 * std::ceil(0.5 * w.real("block_cycles"));
  sw.max_cycles = w.real("max_cycles");
  if (sw.max_cycles < sw.min_cycles + 2 * sw.block_cycles)
    w.fail("max_cycles", fmt::format("must allow at least two measuring blocks: >= min_cycles + 2 block_cycles = {}",
                                     sw.min_cycles + 2 * sw.block_cycles));
  sw.tolerance = w.real("tolerance");
}
}  // namespace

std::span<const KeySpec> coupled_keys() { return kCoupledKeys; }

void read_coupled(const Section& root, CaseConfig& c) {
  if (!c.coupled()) {
    for (const char* k : {"excitation", "response", "study"})
      if (is_fe_only(root, k))
        root.fail(k, "belongs to a finite-element structure (structure.kind = plate, beam, sdof or mesh); a "
                     "prescribed structure sweeps structure.motion");
    // [sweep] gives a prescribed structure its steady-state rule only; its points are structure.motion.
    const Section w = root.table("sweep");
    for (const char* k : {"frequencies", "start", "stop", "count", "spacing", "mode", "refine", "refine_tolerance",
                          "refine_points"})
      if (w.has(k))
        w.fail(k, "belongs to a finite-element structure; a prescribed structure sweeps structure.motion (its "
                  "[sweep] holds only min_cycles, block_cycles, max_cycles and tolerance)");
    read_steady_rule(w, c.sweep);
    const Section out = root.table("output");
    // (their defaults are accepted, so that resolved.toml reads back)
    for (const char* k : {"record_run", "record_frequency", "record_cycles"})
      if (out.has(k) && out.real(k) != 0.0)
        out.fail(k, "chooses the recorded point of a finite-element structure; a prescribed structure records "
                    "every point");
    return;
  }
  if (!root.has("excitation")) root.fail("excitation", "a finite-element structure needs an [excitation] table");
  const Section e = root.table("excitation");
  auto& ex = c.excitation;
  ex.origin = e.location("kind");
  ex.kind = e.string("kind") == "base" ? ExcitationConfig::Kind::Base : ExcitationConfig::Kind::Force;
  ex.direction = unit(e, "direction");
  if (ex.kind == ExcitationConfig::Kind::Force) {
    if (e.has("point") == e.has("node_set"))
      e.fail("point", "a force excitation needs either the `point` where it acts or a `node_set`");
    if (e.has("point")) ex.point = e.vec3("point");
    ex.node_set = e.optional_string("node_set");
  } else if (e.has("point") || e.has("node_set")) {
    e.fail(e.has("point") ? "point" : "node_set", "a base excitation moves all supports; it takes no point");
  }
  ex.amplitudes = e.real_list("amplitude");

  if (!root.has("sweep")) root.fail("sweep", "a finite-element structure needs a [sweep] table with frequencies");
  const Section w = root.table("sweep");
  auto& sw = c.sweep;
  sw.origin = w.location("frequencies");
  const bool range = w.has("start") || w.has("stop") || w.has("count");
  if (w.has("frequencies") == range)
    w.fail("frequencies", "give either `frequencies` or `start`, `stop` and `count` (a sweep with no frequencies)");
  if (range) {
    if (!w.has("start") || !w.has("stop") || !w.has("count"))
      w.fail("start", "a frequency range needs all of `start`, `stop` and `count`");
    const double f0 = *w.optional_real("start"), f1 = *w.optional_real("stop");
    const auto n = *w.optional_integer("count");
    const bool log = w.string("spacing") == "log";
    for (std::int64_t k = 0; k < n; ++k) {
      const double s = n == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(n - 1);
      sw.frequencies.push_back(log ? f0 * std::pow(f1 / f0, s) : f0 + (f1 - f0) * s);
    }
  } else {
    if (w.has("spacing")) w.fail("spacing", "is for a range (start, stop, count)");
    sw.frequencies = w.real_list("frequencies");
  }
  const std::string mode = w.string("mode");
  sw.mode = mode == "up" ? SweepConfig::Mode::Up : mode == "down" ? SweepConfig::Mode::Down : SweepConfig::Mode::Independent;
  if (sw.mode == SweepConfig::Mode::Up) std::sort(sw.frequencies.begin(), sw.frequencies.end());
  if (sw.mode == SweepConfig::Mode::Down) std::sort(sw.frequencies.rbegin(), sw.frequencies.rend());
  read_steady_rule(w, sw);
  sw.refine = w.boolean("refine");
  sw.refine_tolerance = w.real("refine_tolerance");
  sw.refine_points = static_cast<int>(4 * ((w.integer("refine_points") + 3) / 4));

  const auto responses = root.table_array("response");
  if (responses.empty()) root.fail("response", "a finite-element structure needs at least one [[response]] point");
  for (std::size_t i = 0; i < responses.size(); ++i) {
    const Section& r = responses[i];
    ResponsePointConfig rp;
    rp.origin = r.location("point");
    rp.name = r.optional_string("name").value_or(fmt::format("r{}", i));
    if (rp.name.empty() || rp.name.find_first_of(", \"") != std::string::npos)
      r.fail("name", "must be non-empty, without commas, spaces or quotes");
    if (r.has("point") == r.has("node_set")) r.fail("point", "give either `point` or `node_set`");
    if (r.has("point")) rp.point = r.vec3("point");
    rp.node_set = r.optional_string("node_set");
    if (rp.node_set) rp.origin = r.location("node_set");
    rp.direction = unit(r, "direction");
    for (const auto& other : c.responses)
      if (other.name == rp.name) r.fail("name", fmt::format("'{}' is used twice", rp.name));
    c.responses.push_back(rp);
  }

  const Section st = root.table("study");
  for (const char* name : kStudyNames) {
    if (!st.has(name)) continue;
    StudyParameter p{name, st.real_list(name)};
    if (p.name == "count")
      for (double v : p.values)
        if (v != std::floor(v)) st.fail(name, "counts must be whole numbers");
    c.study.parameters.push_back(p);
  }
  if (st.has("amplitude") && ex.amplitudes.size() > 1)
    st.fail("amplitude", "give the amplitude list either here or in excitation.amplitude, not both");
  if (st.has("fill_ratio") && st.has("count")) st.fail("count", "vary either fill_ratio or count, not both");
  if (st.has("seed")) {
    // The ensemble axis: explicit seeds instead of run.fill_seeds consecutive ones from run.seed.
    if (c.run.fill_seeds > 1)
      st.fail("seed", fmt::format("give either study.seed (a list of seeds) or run.fill_seeds = {} (consecutive "
                                  "seeds from run.seed), not both",
                                  c.run.fill_seeds));
    if (c.run.seed != 1)
      st.fail("seed", fmt::format("lists the seeds itself; run.seed = {} would not be read (remove run.seed)", c.run.seed));
    const std::vector<double> seeds = st.real_list("seed");
    if (seeds.size() > 1000)
      st.fail("seed", fmt::format("{} seeds; allowed: at most 1000 (as run.fill_seeds)", seeds.size()));
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      if (seeds[k] != std::floor(seeds[k]))
        st.fail("seed", fmt::format("seeds must be whole numbers ({} is not)", seeds[k]));
      for (std::size_t q = 0; q < k; ++q)
        if (seeds[q] == seeds[k])
          st.fail("seed", fmt::format("seed {} is listed twice; allowed: distinct seeds (a repeated seed repeats the "
                                      "same fill and understates the spread)",
                                      static_cast<std::uint64_t>(seeds[k])));
      c.run.seeds.push_back(static_cast<std::uint64_t>(seeds[k]));
    }
    c.run.seed = c.run.seeds.front();
  }

  // The number of cases, the product of the list lengths, without overflow.
  if (sw.frequencies.size() > kMaxFrequencies)
    w.fail("frequencies", fmt::format("{} frequencies; allowed: at most {}", sw.frequencies.size(), kMaxFrequencies));
  std::size_t cases = ex.amplitudes.size();
  if (cases > kMaxStudyCases)
    e.fail("amplitude", fmt::format("{} amplitudes; allowed: at most {} cases", cases, kMaxStudyCases));
  for (const auto& p : c.study.parameters) {
    if (p.values.size() > kMaxStudyCases / cases)
      st.fail(p.name, fmt::format("the study lists make more than {} cases (this list has {} values); allowed: at "
                                  "most {} cases (product of the list lengths)",
                                  kMaxStudyCases, p.values.size(), kMaxStudyCases));
    cases *= p.values.size();
  }
}

}  // namespace pdamp::config
