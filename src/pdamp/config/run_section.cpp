// [run] (time stepping, measuring, seed, output folder) and [output] (what is written).
#include "pdamp/config/sections.hpp"

namespace pdamp::config {

namespace {
constexpr KeySpec kRunKeys[] = {
    {.path = "run", .type = ValueType::Table, .default_toml = "-", .doc = "Time stepping and measuring."},
    {.path = "run.gravity", .type = ValueType::Vec3, .unit = "m/s^2", .default_toml = "[0, 0, -9.81]", .min = -1.0e6,
     .max = 1.0e6,
     .doc = "Gravitational acceleration in the global frame."},
    {.path = "run.dt_fraction", .type = ValueType::Real, .unit = "1", .default_toml = "0.2", .min = 0.0,
     .max = 1.0, .min_exclusive = true,
     .doc = "Time step as a fraction of the Rayleigh critical step (ignored when `dt` is given). When not "
            "given, the default is lowered to the contact-duration limit if that is smaller."},
    {.path = "run.dt", .type = ValueType::Real, .unit = "s", .default_toml = "-", .min = 0.0, .max = 1.0,
     .min_exclusive = true, .doc = "Explicit time step; refused when unsafe unless `force_dt = true`."},
    {.path = "run.force_dt", .type = ValueType::Boolean, .default_toml = "false",
     .doc = "Run with an unsafe `dt` anyway (a warning is printed)."},
    {.path = "run.max_impact_speed", .type = ValueType::Real, .unit = "m/s", .default_toml = "-", .min = 0.0,
     .max = 1000.0, .min_exclusive = true,
     .doc = "Largest expected impact speed for the contact-time check; default: twice the largest drive "
            "velocity amplitude plus the free-fall speed over the cavity height."},
    {.path = "run.settle_time_limit", .type = ValueType::Real, .unit = "s", .default_toml = "2.0", .min = 0.0,
     .max = 1000.0, .min_exclusive = true, .doc = "Longest simulated time allowed for the bed to settle after filling."},
    {.path = "run.settle_kinetic_tolerance", .type = ValueType::Real, .unit = "1", .default_toml = "1.0e-6",
     .min = 0.0, .max = 1.0, .min_exclusive = true,
     .doc = "The bed is settled when its kinetic energy per particle is below this times m g d."},
    {.path = "run.seed", .type = ValueType::Integer, .unit = "1", .default_toml = "1", .min = 0, .max = 9.0e18,
     .doc = "Seed of the random filling (the first of `fill_seeds`); one seed gives bitwise identical serial "
            "runs."},
    {.path = "run.fill_seeds", .type = ValueType::Integer, .unit = "1", .default_toml = "1", .min = 1, .max = 1000,
     .doc = "Number K of fills each case is run on, with fill seeds `seed`, `seed` + 1, ..., `seed` + K - 1; "
            "the tables keep one row per fill (`fill_seed` column) and the summaries give the mean, the sample "
            "standard deviation and K of every figure. An explicit list of seeds: study.seed."},
    {.path = "run.output", .type = ValueType::String, .default_toml = "\"results\"",
     .doc = "Output folder, relative to the working directory."},
    {.path = "run.dem_substeps", .type = ValueType::Integer, .unit = "1", .default_toml = "1", .min = 1,
     .max = 1000,
     .doc = "Coupled runs: DEM steps per structure step (sub-cycling, the structure state interpolated "
            "between its steps); 1 = exchange at every DEM step."},
    {.path = "run.jobs", .type = ValueType::Integer, .unit = "1", .default_toml = "0", .min = 0, .max = 4096,
     .doc = "Worker threads for independent sweep points (0 = all cores); `--jobs` overrides."},
    {.path = "run.checkpoint_cycles", .type = ValueType::Integer, .unit = "1", .default_toml = "0", .min = 0,
     .max = 1.0e9,
     .doc = "Finite-element runs: a point in progress writes a checkpoint (its full state, "
            "<output>/points/p<index>.ckpt.a and .b alternating) at every multiple of this many drive cycles; "
            "0 = not by count. A rerun continues the point from its newest checkpoint, bitwise as if never "
            "stopped. Neither this nor checkpoint_minutes changes the results."},
    {.path = "run.checkpoint_minutes", .type = ValueType::Real, .unit = "min", .default_toml = "10.0", .min = 0.0,
     .max = 1.0e6,
     .doc = "Finite-element runs: a point in progress also writes a checkpoint once this much wall time has "
            "passed since its last one (checked once per drive cycle); 0 = not by time. With both 0 no "
            "checkpoint is written (a stopped or killed point then starts again from its beginning)."},
};

constexpr KeySpec kOutputKeys[] = {
    {.path = "output", .type = ValueType::Table, .default_toml = "-", .doc = "What is written besides the tables."},
    {.path = "output.time_history", .type = ValueType::Boolean, .default_toml = "false",
     .doc = "Write time histories: prescribed runs the cavity motion, wall force and energies of every point "
            "(history_<point>.csv); finite-element runs the response, wall forces and energy ledger of the "
            "recorded point (history.csv, see record_run, record_frequency)."},
    {.path = "output.history_every", .type = ValueType::Integer, .unit = "1", .default_toml = "10", .min = 1,
     .max = 1.0e9, .doc = "Write every n-th step to the time histories."},
    {.path = "output.vtk_every", .type = ValueType::Integer, .unit = "1", .default_toml = "0", .min = 0,
     .max = 1.0e12, .doc = "Write ParaView files every n steps (VTP particles and walls, and for finite-element runs "
                           "the deformed structure as VTU, of the recorded point; a PVD with the times); 0 = none."},
    {.path = "output.record_run", .type = ValueType::Integer, .unit = "1", .default_toml = "0", .min = 0,
     .max = 1.0e9, .doc = "Finite-element runs: the run (row of runs.csv, 0-based) whose point is recorded."},
    {.path = "output.record_frequency", .type = ValueType::Real, .unit = "Hz", .default_toml = "0.0", .min = 0,
     .max = 1.0e9, .doc = "Finite-element runs: the recorded point is the sweep frequency nearest this; 0 = the one "
                          "nearest the empty structure's resonance."},
    {.path = "output.record_cycles", .type = ValueType::Real, .unit = "1", .default_toml = "0.0", .min = 0,
     .max = 1.0e9, .doc = "Finite-element runs: record only the point's last this many cycles; 0 = the whole point."},
    {.path = "output.plot", .type = ValueType::Boolean, .default_toml = "true",
     .doc = "Draw PNG plots of the results (needs python3 with matplotlib)."},
};

constexpr RetiredKey kRetiredKeys[] = {
    {"run.settle_cycles",
     "steady state is detected: [sweep] min_cycles (cycles before measuring), block_cycles, max_cycles and "
     "tolerance (the same rule for prescribed and finite-element structures)"},
    {"run.measure_cycles",
     "steady state is detected: [sweep] block_cycles (cycles per measuring block), max_cycles and tolerance; "
     "every block after min_cycles is measured"},
};
}  // namespace

std::span<const RetiredKey> retired_keys() { return kRetiredKeys; }
std::span<const KeySpec> run_keys() { return kRunKeys; }
std::span<const KeySpec> output_keys() { return kOutputKeys; }

RunConfig read_run(const Section& root) {
  const Section r = root.table("run");
  RunConfig out;
  out.gravity = r.vec3("gravity");
  out.dt_fraction = r.real("dt_fraction");
  out.dt_fraction_given = r.has("dt_fraction");
  out.dt = r.optional_real("dt");
  out.force_dt = r.boolean("force_dt");
  out.max_impact_speed = r.optional_real("max_impact_speed");
  out.settle_time_limit = r.real("settle_time_limit");
  out.settle_kinetic_tolerance = r.real("settle_kinetic_tolerance");
  out.seed = static_cast<std::uint64_t>(r.integer("seed"));
  out.fill_seeds = static_cast<int>(r.integer("fill_seeds"));
  out.output = r.string("output");
  if (out.output.empty()) r.fail("output", "must not be empty");
  out.jobs = static_cast<int>(r.integer("jobs"));
  out.dem_substeps = static_cast<int>(r.integer("dem_substeps"));
  out.checkpoint_cycles = static_cast<std::uint64_t>(r.integer("checkpoint_cycles"));
  out.checkpoint_minutes = r.real("checkpoint_minutes");
  return out;
}

OutputConfig read_output(const Section& root) {
  const Section o = root.table("output");
  OutputConfig out;
  out.time_history = o.boolean("time_history");
  out.history_every = o.integer("history_every");
  out.vtk_every = o.integer("vtk_every");
  out.plot = o.boolean("plot");
  out.record_run = o.integer("record_run");
  out.record_frequency = o.real("record_frequency");
  out.record_cycles = o.real("record_cycles");
  return out;
}

}  // namespace pdamp::config
