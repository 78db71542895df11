#pragma once
// A case file as plain structs (SI units). Filled by read_case() from the schema-checked TOML;
// every field's meaning, unit, default and range is in the schema (see docs/config-reference.md).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdamp/core/vec3.hpp"

namespace pdamp::config {

// One harmonic term of a prescribed rigid-body motion: value(t) = amplitude sin(2 pi f t + phase)
// along (translation, m) or about (rotation, rad) the unit `axis`.
struct MotionTerm {
  enum class Kind { Translation, Rotation } kind = Kind::Translation;
  Vec3 axis{0, 0, 1};
  double amplitude = 0.0;  // m or rad
  double frequency = 0.0;  // Hz
  double phase = 0.0;      // rad
};

// [structure] kind = "prescribed": the cavity is driven sinusoidally; lists sweep.
struct PrescribedMotionConfig {
  // The (amplitude, frequency) points of the sweep, amplitude-major.
  struct Point {
    double amplitude, frequency;
  };
  std::vector<Point> points() const;

  Vec3 direction{0, 0, 1};
  std::vector<double> amplitudes;     // m (displacement amplitude of the drive), or
  std::vector<double> accelerations;  // m/s^2 (peak acceleration: A = a / w^2 per frequency)
  std::vector<double> frequencies;  // Hz
  std::vector<MotionTerm> extra_terms;  // added to the drive at every point of the sweep
};

// What carries the dampers: structure.kind. A new structure source is one entry here, one in the
// schema's choices (structure_section.cpp) and one builder or reader that fem::build_structure
// dispatches to.
enum class StructureKind { Prescribed, Plate, Beam, Sdof, Mesh };
std::string_view structure_kind_name(StructureKind kind);

// [structure] kind = "plate" | "beam" | "sdof" | "mesh": a finite-element model reduced to its modes.
// `origin` strings are "file:line: key" of the table they came from, for messages about
// problems found when the model is built (a point mass off the structure, ...).
struct FeMaterialConfig {
  double youngs_modulus = 2.1e11;  // Pa
  double poisson_ratio = 0.3;
  double density = 7850.0;         // kg/m^3
};

struct PlateConfig {
  double length = 0.0;     // along x, m
  double width = 0.0;      // along y, m
  double thickness = 0.0;  // m
  int elements_x = 20;
  int elements_y = 6;
  enum class Edge { XMin, XMax, YMin, YMax, None } clamped_edge = Edge::XMin;
  Vec3 origin{0, 0, 0};
};

// A beam cross-section (kind = "beam", and the beam groups of a mesh).
struct BeamSectionConfig {
  enum class Shape { Rectangle, Circle } shape = Shape::Rectangle;
  double width = 0.0, height = 0.0;   // rectangle, along local y and z, m
  double diameter = 0.0;              // circle, m
  enum class Theory { EulerBernoulli, Timoshenko } theory = Theory::EulerBernoulli;
  Vec3 orientation{0, 0, 1};          // local z (height direction)
};

struct BeamConfig {
  double length = 0.0;  // m
  int elements = 20;
  BeamSectionConfig section;
  Vec3 start{0, 0, 0};
  Vec3 direction{1, 0, 0};
  enum class End { Start, End, Both, None } clamped_end = End::Start;
};

// [structure.mesh]: a finite-element mesh read from a file (kind = "mesh").
struct MeshGroupConfig {
  std::string name;  // physical group (Gmsh) or property set (Nastran) the values apply to
  std::optional<double> thickness;  // m: the group's surfaces are shells
  std::optional<FeMaterialConfig> material;  // absent: [structure.material]
  std::optional<BeamSectionConfig> beam;     // the group's lines are beams
  std::string origin;
};

struct MeshConfig {
  std::string file;  // as written in the case file
  std::string path;  // resolved against the case file's folder
  enum class Format { Nastran, Gmsh } format = Format::Gmsh;
  enum class Units { SI, MmTonneSecond } units = Units::SI;
  std::vector<MeshGroupConfig> groups;
  std::string origin;  // "file:line: structure.mesh.file"
};

struct SdofConfig {
  double mass = 1.0;       // kg
  double stiffness = 0.0;  // N/m
  int axis = 2;            // 0 x, 1 y, 2 z
  Vec3 position{0, 0, 0};
};

struct FePointMassConfig {
  Vec3 position{0, 0, 0};
  double mass = 0.0;                // kg
  Vec3 rotary_inertia{0, 0, 0};     // kg m^2 about its centre, global axes
  bool distributed = false;         // false: rigid link to the nearest node
  std::optional<double> max_distance;  // m; absent: must lie in the material
  std::string origin;
};

struct FeSpringConfig {
  Vec3 position{0, 0, 0};
  Vec3 stiffness{0, 0, 0};             // N/m
  Vec3 rotational_stiffness{0, 0, 0};  // N m/rad
  std::optional<double> max_distance;
  std::string origin;
};

struct FeClampConfig {
  std::optional<std::string> node_set;
  std::optional<Vec3> box_min, box_max;  // all nodes inside the box
  std::optional<Vec3> sphere_center;     // all nodes within sphere_radius of the centre
  double sphere_radius = 0.0;
  std::string origin;
};

struct FeModalConfig {
  int count = 10;
  bool lumped_mass = false;
  std::string count_origin;
  // Damping: modal uses ratio / ratios, Rayleigh alpha / beta.
  enum class Damping { Modal, Rayleigh } damping_kind = Damping::Modal;
  double damping_ratio = 0.0;
  std::vector<double> damping_ratios;
  double rayleigh_alpha = 0.0;  // 1/s
  double rayleigh_beta = 0.0;   // s
};

struct FeModelConfig {
  FeMaterialConfig material;
  PlateConfig plate;
  BeamConfig beam;
  SdofConfig sdof;
  MeshConfig mesh;
  std::vector<FePointMassConfig> point_masses;
  std::vector<FeSpringConfig> springs;
  std::vector<FeClampConfig> clamps;
  FeModalConfig modes;
};

struct StructureConfig {
  StructureKind kind = StructureKind::Prescribed;
  PrescribedMotionConfig prescribed;
  FeModelConfig fe;  // kinds plate, beam, sdof, mesh
};

struct CavityConfig {
  enum class Shape { Box, Cylinder } shape = Shape::Box;
  Vec3 size{0.02, 0.02, 0.02};  // box edge lengths along its local x, y, z, m
  double diameter = 0.0;        // cylinder, m
  double length = 0.0;          // cylinder, along its axis, m
  Vec3 center{0, 0, 0};         // m, at rest
  Vec3 axis{0, 0, 1};           // direction of the local z axis (cylinder axis)
  double roll = 0.0;            // rotation about `axis`, rad
  // How it is fixed to a finite-element structure: on its surface, or bored into its material
  // (Auto: bored when the centre lies in the material, else on the surface).
  enum class Mount { Auto, Surface, Bored } mount = Mount::Auto;
  double mount_tolerance = 1.0e-4;  // m, allowed gap / overlap / overhang of a surface mount
  double wall_thickness = 5.0e-4;   // m, least material around a bore
  bool remove_stiffness = false;    // a bore also scales the cut elements' modulus
  std::string origin;           // "file:line: damper[i].cavity.center", for later messages
};

struct ParticleConfig {
  double diameter = 0.002;          // m (mean when polydisperse)
  double diameter_spread = 0.0;     // relative half-width of a uniform size distribution
  double density = 7800.0;          // kg/m^3
  double youngs_modulus = 2.0e11;   // Pa
  double poisson_ratio = 0.3;
  std::optional<std::int64_t> count;
  std::optional<double> fill_ratio;
  double packing_fraction = 0.6;
  enum class Fill { Poured, Lattice } fill = Fill::Poured;  // how the cavity is filled
  std::string origin;  // "file:line: damper[i].particles", for later messages
};

struct ContactConfig {
  double restitution = 0.6;
  double friction = 0.3;
  double rolling_friction = 0.0;
};

// The variant of the contact law for all contacts of a damper (docs/theory/contact.md).
struct ContactLawConfig {
  bool coulomb_spring_only = false;      // coulomb_test = "spring" (else "spring_and_dashpot")
  bool history_keep_length = true;       // history_turn = "keep_length" (else "project")
  bool half_step_velocities = false;     // velocities = "half_step" (else "predicted")
};

struct WallMaterialConfig {
  double youngs_modulus = 2.0e11;
  double poisson_ratio = 0.3;
};

// How a cavity is fixed to a finite-element structure (ignored for a prescribed structure).
struct AttachmentConfig {
  std::optional<Vec3> point;     // m; absent: the cavity centre
  std::optional<std::string> node_set;  // instead of point/region: the mean motion of a named node set
  double region_radius = 0.0;    // m; 0: rigid link to the nearest node, > 0: mean of the nodes within
  double mass = 0.0;             // empty cavity, kg (a point mass of the structure at the cavity centre)
  Vec3 rotary_inertia{0, 0, 0};  // kg m^2 about the cavity centre, global axes
  std::string origin;            // "file:line: damper[i].attachment" for later messages
};

struct DamperConfig {
  CavityConfig cavity;
  AttachmentConfig attachment;
  ParticleConfig particles;
  ContactConfig contact;       // particle-particle
  ContactConfig wall_contact;  // particle-wall
  ContactLawConfig contact_law;
  WallMaterialConfig wall;
};

struct RunConfig {
  Vec3 gravity{0, 0, -9.81};
  double dt_fraction = 0.2;
  bool dt_fraction_given = false;  // false: the default, lowered to the safe limit when needed
  std::optional<double> dt;
  bool force_dt = false;
  std::optional<double> max_impact_speed;
  double settle_time_limit = 2.0;     // s of simulated time for settling after filling
  double settle_kinetic_tolerance = 1e-6;  // settled when KE < tol * m g d (per particle)
  std::uint64_t seed = 1;
  int fill_seeds = 1;  // K: every case is run on the fills of seeds seed .. seed + K - 1
  // study.seed: the seeds every case is run on, when given as a list (then seed is its first and
  // fill_seeds is 1); empty: seed .. seed + fill_seeds - 1.
  std::vector<std::uint64_t> seeds;
  std::string output = "results";
  int jobs = 0;  // 0 = all cores
  int dem_substeps = 1;  // DEM steps per structure step (coupled runs)
  std::uint64_t checkpoint_cycles = 0;  // a point in progress checkpoints every this many cycles (0: not by count)
  double checkpoint_minutes = 10.0;     // and every this many minutes of wall time (0: not by time)
  bool checkpoints() const { return checkpoint_cycles > 0 || checkpoint_minutes > 0.0; }
};

struct OutputConfig {
  bool time_history = false;
  std::int64_t history_every = 10;
  std::int64_t vtk_every = 0;  // 0 = no ParaView output
  bool plot = true;
  // Coupled runs: which point records (run index, frequency in Hz; 0 = nearest the empty
  // structure's resonance) and over how many of its last cycles (0 = all).
  std::int64_t record_run = 0;
  double record_frequency = 0.0;
  double record_cycles = 0.0;
};

// [excitation]: what drives a finite-element structure.
struct ExcitationConfig {
  enum class Kind { Force, Base } kind = Kind::Force;
  Vec3 point{0, 0, 0};             // force: where it acts, m
  std::optional<std::string> node_set;  // force: instead of `point`, shared equally by the set's nodes
  Vec3 direction{0, 0, 1};         // unit
  std::vector<double> amplitudes;  // N (force) or m/s^2 (base acceleration); a list is a study axis
  std::string origin;
};

// [sweep]: the stepped-sine frequencies (finite-element structures) and the steady-state rule
// (both studies).
struct SweepConfig {
  std::vector<double> frequencies;  // Hz, in the order they are run
  enum class Mode { Independent, Up, Down } mode = Mode::Independent;
  double min_cycles = 20;    // cycles before the first measuring block
  double block_cycles = 10;  // cycles per measuring block (even)
  double max_cycles = 400;   // give up (and flag the point) after this many
  double tolerance = 0.01;   // relative change of the first-harmonic amplitude between blocks
  // Adaptive refinement (study/sweep_refinement.hpp): after the requested frequencies, up to
  // refine_points more per run around the peak and the half-power points, in rounds of 4, until
  // the peak's frequency and amplitude are resolved to refine_tolerance (relative).
  bool refine = true;
  double refine_tolerance = 0.005;
  int refine_points = 24;    // a multiple of the round size (rounded up when read)
  std::string origin;
};

// [[response]]: where the response is measured.
struct ResponsePointConfig {
  std::string name;
  Vec3 point{0, 0, 0};
  std::optional<std::string> node_set;  // instead of `point`: the mean motion of the set's nodes
  Vec3 direction{0, 0, 1};
  std::string origin;
};

// [study]: lists of parameter values whose cartesian product makes the cases.
struct StudyParameter {
  std::string name;            // fill_ratio, density, diameter, count, amplitude, friction, ...
  std::vector<double> values;
};
struct StudyConfig {
  std::vector<StudyParameter> parameters;  // in documentation order
};

struct CaseConfig {
  std::string source_file;
  StructureConfig structure;
  std::vector<DamperConfig> dampers;
  RunConfig run;
  OutputConfig output;
  ExcitationConfig excitation;               // finite-element structures only
  SweepConfig sweep;                         // finite-element structures only
  std::vector<ResponsePointConfig> responses;
  StudyConfig study;
  std::string resolved_toml;  // every value used, defaults included

  bool coupled() const { return structure.kind != StructureKind::Prescribed; }
};

// Reads and validates a case file; throws InputError with one clear line on any problem.
// `overrides`: "dotted.key=value" settings applied over the file (see reader.hpp).
CaseConfig read_case_file(const std::string& filename, const std::vector<std::string>& overrides = {});
CaseConfig read_case_text(const std::string& text, const std::string& filename,
                          const std::vector<std::string>& overrides = {});

// A file read for its structure only (`pdamp modes`): [structure] and [run] are read, [[damper]]
// tables are optional (checked against the schema when present, not required).
struct StructureCase {
  std::string source_file;
  StructureConfig structure;
  RunConfig run;
  std::string resolved_toml;
};
StructureCase read_structure_file(const std::string& filename);
StructureCase read_structure_text(const std::string& text, const std::string& filename);

}  // namespace pdamp::config
