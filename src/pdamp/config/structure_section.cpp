// [structure]: what carries the dampers. kind = "prescribed" drives the cavities with a given
// rigid-body motion (the isolated-damper study); the finite-element kinds ("plate", "beam",
// "sdof", "mesh") describe a model that pdamp::fem builds or reads and reduces to its modes.
#include <cctype>
#include <filesystem>
#include <string>

#include "pdamp/config/sections.hpp"
#include "pdamp/core/direction.hpp"
#include "pdamp/core/error.hpp"

#include <fmt/format.h>

namespace pdamp::config {

namespace {
constexpr KeySpec kStructureKeys[] = {
    {.path = "structure", .type = ValueType::Table, .default_toml = "",
     .doc = "What carries the dampers."},
    {.path = "structure.kind", .type = ValueType::String, .default_toml = "\"prescribed\"",
     .choices = "prescribed|plate|beam|sdof|mesh",
     .doc = "`prescribed`: the cavities move with the motion below (isolated-damper study); `plate`: a "
            "rectangular MITC4 shell plate; `beam`: a straight 3-D beam; `sdof`: one mass on a spring; `mesh`: "
            "a finite-element mesh read from a file ([structure.mesh])."},
    {.path = "structure.motion", .type = ValueType::Table, .default_toml = "-",
     .doc = "The drive of a prescribed structure: x(t) = A sin(2 pi f t) along `direction`; lists "
            "of amplitude (or acceleration) and frequency sweep over their cartesian product."},
    {.path = "structure.motion.direction", .type = ValueType::Vec3, .unit = "1", .default_toml = "[0, 0, 1]",
     .doc = "Direction of the drive (normalised by the program; must not be zero)."},
    {.path = "structure.motion.amplitude", .type = ValueType::RealList, .unit = "m", .default_toml = "-",
     .min = 0.0, .max = 1.0, .min_exclusive = true,
     .doc = "Displacement amplitude A of the drive, or a list of them (give this or `acceleration`)."},
    {.path = "structure.motion.acceleration", .type = ValueType::RealList, .unit = "m/s^2", .default_toml = "-",
     .min = 0.0, .max = 1.0e7, .min_exclusive = true,
     .doc = "Peak acceleration a of the drive, or a list: A = a / (2 pi f)^2 at each frequency "
            "(give this or `amplitude`)."},
    {.path = "structure.motion.frequency", .type = ValueType::RealList, .unit = "Hz", .default_toml = "",
     .min = 0.0, .max = 1.0e6, .min_exclusive = true, .doc = "Drive frequency f, or a list of them."},
    {.path = "structure.motion.extra", .type = ValueType::TableArray, .default_toml = "-",
     .doc = "Further harmonic terms added to the drive at every sweep point (sums of sines on any axis)."},
    {.path = "structure.motion.extra.kind", .type = ValueType::String, .default_toml = "\"translation\"",
     .choices = "translation|rotation",
     .doc = "Translation along `axis` (m) or small rotation about it through the cavity centre (rad)."},
    {.path = "structure.motion.extra.axis", .type = ValueType::Vec3, .unit = "1", .default_toml = "[0, 0, 1]",
     .doc = "Axis of the term (normalised)."},
    {.path = "structure.motion.extra.amplitude", .type = ValueType::Real, .unit = "m or rad", .default_toml = "",
     .min = 0.0, .max = 1.0, .doc = "Amplitude of the term (rotations are small: at most 1 rad)."},
    {.path = "structure.motion.extra.frequency", .type = ValueType::Real, .unit = "Hz", .default_toml = "",
     .min = 0.0, .max = 1.0e6, .min_exclusive = true, .doc = "Frequency of the term."},
    {.path = "structure.motion.extra.phase", .type = ValueType::Real, .unit = "rad", .default_toml = "0.0",
     .min = -10.0, .max = 10.0, .doc = "Phase of the term."},
    // Finite-element kinds.
    {.path = "structure.material", .type = ValueType::Table, .default_toml = "-",
     .doc = "Elastic material of a plate or beam, and of the mesh groups that give none (default: steel)."},
    {.path = "structure.material.youngs_modulus", .type = ValueType::Real, .unit = "Pa", .default_toml = "2.1e11",
     .min = 1.0e3, .max = 2.0e12, .doc = "Young's modulus E."},
    {.path = "structure.material.poisson_ratio", .type = ValueType::Real, .unit = "1", .default_toml = "0.3",
     .min = 0.0, .max = 0.5, .max_exclusive = true, .doc = "Poisson ratio nu."},
    {.path = "structure.material.density", .type = ValueType::Real, .unit = "kg/m^3", .default_toml = "7850.0",
     .min = 1.0, .max = 1.0e5, .doc = "Density rho."},
    {.path = "structure.plate", .type = ValueType::Table, .default_toml = "-",
     .doc = "Rectangular plate in the x-y plane, [x0, x0 + length] x [y0, y0 + width] (kind = \"plate\")."},
    {.path = "structure.plate.length", .type = ValueType::Real, .unit = "m", .default_toml = "", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Edge length along x."},
    {.path = "structure.plate.width", .type = ValueType::Real, .unit = "m", .default_toml = "", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Edge length along y."},
    {.path = "structure.plate.thickness", .type = ValueType::Real, .unit = "m", .default_toml = "", .min = 0.0,
     .max = 10.0, .min_exclusive = true, .doc = "Plate thickness h."},
    {.path = "structure.plate.elements_x", .type = ValueType::Integer, .unit = "1", .default_toml = "20", .min = 1,
     .max = 2000, .doc = "Elements along x."},
    {.path = "structure.plate.elements_y", .type = ValueType::Integer, .unit = "1", .default_toml = "6", .min = 1,
     .max = 2000, .doc = "Elements along y."},
    {.path = "structure.plate.clamped_edge", .type = ValueType::String, .default_toml = "\"x_min\"",
     .choices = "x_min|x_max|y_min|y_max|none", .doc = "Edge whose nodes are clamped (all six DOFs fixed)."},
    {.path = "structure.plate.origin", .type = ValueType::Vec3, .unit = "m", .default_toml = "[0, 0, 0]", .min = -1.0e4, .max = 1.0e4,
     .doc = "Corner (x0, y0, z0) of the plate's mid-surface."},
    {.path = "structure.beam", .type = ValueType::Table, .default_toml = "-",
     .doc = "Straight beam from `start` along `direction` (kind = \"beam\")."},
    {.path = "structure.beam.length", .type = ValueType::Real, .unit = "m", .default_toml = "", .min = 0.0,
     .max = 1000.0, .min_exclusive = true, .doc = "Beam length."},
    {.path = "structure.beam.elements", .type = ValueType::Integer, .unit = "1", .default_toml = "20", .min = 1,
     .max = 100000, .doc = "Number of beam elements."},
    {.path = "structure.beam.section", .type = ValueType::String, .default_toml = "\"rectangle\"",
     .choices = "rectangle|circle", .doc = "Cross-section shape."},
    {.path = "structure.beam.width", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Rectangle: side along the local y axis (required for a rectangle)."},
    {.path = "structure.beam.height", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Rectangle: side along the local z axis = `orientation` (required for a rectangle)."},
    {.path = "structure.beam.diameter", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Circle: diameter (required for a circle)."},
    {.path = "structure.beam.theory", .type = ValueType::String, .default_toml = "\"euler_bernoulli\"",
     .choices = "euler_bernoulli|timoshenko", .doc = "Beam theory (Timoshenko adds shear deformation and rotary inertia)."},
    {.path = "structure.beam.start", .type = ValueType::Vec3, .unit = "m", .default_toml = "[0, 0, 0]", .min = -1.0e4, .max = 1.0e4,
     .doc = "First end of the beam axis."},
    {.path = "structure.beam.direction", .type = ValueType::Vec3, .unit = "1", .default_toml = "[1, 0, 0]",
     .doc = "Direction of the beam axis (normalised)."},
    {.path = "structure.beam.orientation", .type = ValueType::Vec3, .unit = "1", .default_toml = "[0, 0, 1]",
     .doc = "Local z axis of the section (the `height` direction); must not be parallel to the axis."},
    {.path = "structure.beam.clamped_end", .type = ValueType::String, .default_toml = "\"start\"",
     .choices = "start|end|both|none", .doc = "Clamped end(s)."},
    {.path = "structure.sdof", .type = ValueType::Table, .default_toml = "-",
     .doc = "Single-degree-of-freedom oscillator: one node, mass on a spring along `axis` (kind = \"sdof\")."},
    {.path = "structure.sdof.mass", .type = ValueType::Real, .unit = "kg", .default_toml = "", .min = 0.0,
     .max = 1.0e9, .min_exclusive = true, .doc = "Mass m."},
    {.path = "structure.sdof.stiffness", .type = ValueType::Real, .unit = "N/m", .default_toml = "", .min = 0.0,
     .max = 1.0e15, .min_exclusive = true, .doc = "Spring stiffness k (omega_n = sqrt(k/m))."},
    {.path = "structure.sdof.damping_ratio", .type = ValueType::Real, .unit = "1", .default_toml = "-", .min = 0.0,
     .max = 10.0, .doc = "Damping ratio zeta (same as structure.damping.ratio; give one of them)."},
    {.path = "structure.sdof.axis", .type = ValueType::String, .default_toml = "\"z\"", .choices = "x|y|z",
     .doc = "Direction of motion."},
    {.path = "structure.sdof.position", .type = ValueType::Vec3, .unit = "m", .default_toml = "[0, 0, 0]", .min = -1.0e4, .max = 1.0e4,
     .doc = "Where the mass is."},
    {.path = "structure.mesh", .type = ValueType::Table, .default_toml = "-",
     .doc = "A finite-element mesh read from a file (kind = \"mesh\"): shells (quadrangles, triangles), beams, "
            "springs, point masses, rigid links and constraints as the file defines them, converted to SI."},
    {.path = "structure.mesh.file", .type = ValueType::String, .default_toml = "",
     .doc = "The mesh file, relative to the case file's folder (or absolute)."},
    {.path = "structure.mesh.format", .type = ValueType::String, .default_toml = "-", .choices = "nastran|gmsh",
     .doc = "File format; default from the extension: .bdf, .dat, .nas, .blk -> `nastran` (bulk data), .msh -> "
            "`gmsh` (.msh 4.1, ASCII or binary)."},
    {.path = "structure.mesh.units", .type = ValueType::String, .default_toml = "\"SI\"", .choices = "SI|mm-t-s",
     .doc = "Units the file is written in: `SI` (m, kg, s, N, Pa) or `mm-t-s` (mm, tonne, s, N, MPa, t/mm^3, as "
            "most pre-processors write); converted to SI on reading. Values in this case file are always SI."},
    {.path = "structure.mesh.group", .type = ValueType::TableArray, .default_toml = "-",
     .doc = "Properties per physical group (Gmsh, which carries none): a `thickness` makes the group's triangles "
            "and quadrangles shells, a beam `section` makes its lines beams; lines of a group without a section "
            "only name nodes (a clamped edge)."},
    {.path = "structure.mesh.group.name", .type = ValueType::String, .default_toml = "",
     .doc = "Name of the physical group."},
    {.path = "structure.mesh.group.thickness", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 10.0, .min_exclusive = true, .doc = "Shell thickness of the group's surfaces."},
    {.path = "structure.mesh.group.material", .type = ValueType::Table, .default_toml = "-",
     .doc = "Material of the group; default: [structure.material]."},
    {.path = "structure.mesh.group.material.youngs_modulus", .type = ValueType::Real, .unit = "Pa",
     .default_toml = "-", .min = 1.0e3, .max = 2.0e12, .doc = "Young's modulus E (default: structure.material's)."},
    {.path = "structure.mesh.group.material.poisson_ratio", .type = ValueType::Real, .unit = "1", .default_toml = "-",
     .min = 0.0, .max = 0.5, .max_exclusive = true, .doc = "Poisson ratio nu (default: structure.material's)."},
    {.path = "structure.mesh.group.material.density", .type = ValueType::Real, .unit = "kg/m^3", .default_toml = "-",
     .min = 1.0, .max = 1.0e5, .doc = "Density rho (default: structure.material's)."},
    {.path = "structure.mesh.group.section", .type = ValueType::String, .default_toml = "-",
     .choices = "rectangle|circle", .doc = "Beam cross-section of the group's lines (as structure.beam.section)."},
    {.path = "structure.mesh.group.width", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Rectangle: side along the local y axis."},
    {.path = "structure.mesh.group.height", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Rectangle: side along the local z axis = `orientation`."},
    {.path = "structure.mesh.group.diameter", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Circle: diameter."},
    {.path = "structure.mesh.group.theory", .type = ValueType::String, .default_toml = "\"euler_bernoulli\"",
     .choices = "euler_bernoulli|timoshenko", .doc = "Beam theory of the group's beams."},
    {.path = "structure.mesh.group.orientation", .type = ValueType::Vec3, .unit = "1", .default_toml = "[0, 0, 1]",
     .doc = "Local z axis of the section; must not be parallel to any of the group's lines."},
    {.path = "structure.clamp", .type = ValueType::TableArray, .default_toml = "-",
     .doc = "Further clamps (all six DOFs fixed): the nodes of a named set, of a box or of a sphere."},
    {.path = "structure.clamp.node_set", .type = ValueType::String, .default_toml = "-",
     .doc = "Named node set: plate x_min | x_max | y_min | y_max | all, beam start | end | all; a mesh: "
            "its physical group names (Gmsh), spc<id> (Nastran SPC/SPC1 set id) and all."},
    {.path = "structure.clamp.box_min", .type = ValueType::Vec3, .unit = "m", .default_toml = "-",
     .doc = "Lower corner of a box; every node inside [box_min, box_max] is clamped."},
    {.path = "structure.clamp.box_max", .type = ValueType::Vec3, .unit = "m", .default_toml = "-",
     .doc = "Upper corner of the box."},
    {.path = "structure.clamp.sphere_center", .type = ValueType::Vec3, .unit = "m", .default_toml = "-",
     .doc = "Centre of a sphere; every node within `sphere_radius` of it is clamped."},
    {.path = "structure.clamp.sphere_radius", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 100.0, .min_exclusive = true, .doc = "Radius of the sphere (required with `sphere_center`)."},
    {.path = "structure.point_mass", .type = ValueType::TableArray, .default_toml = "-",
     .doc = "Point masses (an empty cavity, a sensor, a bolt) on the structure."},
    {.path = "structure.point_mass.position", .type = ValueType::Vec3, .unit = "m", .default_toml = "", .min = -1.0e4, .max = 1.0e4,
     .doc = "Centre of the mass."},
    {.path = "structure.point_mass.mass", .type = ValueType::Real, .unit = "kg", .default_toml = "", .min = 0.0,
     .max = 1.0e9, .doc = "Mass."},
    {.path = "structure.point_mass.rotary_inertia", .type = ValueType::Vec3, .unit = "kg m^2",
     .default_toml = "[0, 0, 0]", .min = 0.0, .doc = "Moments of inertia about its centre, global axes."},
    {.path = "structure.point_mass.attach", .type = ValueType::String, .default_toml = "\"nearest\"",
     .choices = "nearest|distributed",
     .doc = "`nearest`: rigid link to the nearest node (offset kept); `distributed`: over the nodes of the "
            "element containing the point, by its shape functions."},
    {.path = "structure.point_mass.max_distance", .type = ValueType::Real, .unit = "m", .default_toml = "-",
     .min = 0.0, .max = 100.0,
     .doc = "Largest allowed distance from the structure's mid-surface/axis; default: half the local thickness "
            "(the point must be in the material)."},
    {.path = "structure.spring", .type = ValueType::TableArray, .default_toml = "-",
     .doc = "Linear springs from the node nearest to `position` to the ground."},
    {.path = "structure.spring.position", .type = ValueType::Vec3, .unit = "m", .default_toml = "", .min = -1.0e4, .max = 1.0e4,
     .doc = "A point on the structure; the spring acts at the nearest node."},
    {.path = "structure.spring.stiffness", .type = ValueType::Vec3, .unit = "N/m", .default_toml = "[0, 0, 0]",
     .min = 0.0, .doc = "Translational stiffness along global x, y, z."},
    {.path = "structure.spring.rotational_stiffness", .type = ValueType::Vec3, .unit = "N m/rad",
     .default_toml = "[0, 0, 0]", .min = 0.0, .doc = "Rotational stiffness about global x, y, z."},
    {.path = "structure.spring.max_distance", .type = ValueType::Real, .unit = "m", .default_toml = "-",
     .min = 0.0, .max = 100.0, .doc = "As for point masses."},
    {.path = "structure.modes", .type = ValueType::Table, .default_toml = "-", .doc = "Modal reduction."},
    {.path = "structure.modes.count", .type = ValueType::Integer, .unit = "1", .default_toml = "10", .min = 1,
     .max = 10000, .doc = "Number of modes kept (the lowest ones); at most the number of free DOFs (1 for kind = \"sdof\", its default)."},
    {.path = "structure.modes.mass", .type = ValueType::String, .default_toml = "\"consistent\"",
     .choices = "consistent|lumped", .doc = "Element mass matrices: consistent or HRZ-lumped."},
    {.path = "structure.damping", .type = ValueType::Table, .default_toml = "-", .doc = "Structural damping."},
    {.path = "structure.damping.kind", .type = ValueType::String, .default_toml = "\"modal\"",
     .choices = "modal|rayleigh", .doc = "`modal`: damping ratios per mode; `rayleigh`: C = alpha M + beta K."},
    {.path = "structure.damping.ratio", .type = ValueType::Real, .unit = "1", .default_toml = "0.002", .min = 0.0,
     .max = 10.0, .doc = "Damping ratio of every mode (modal damping)."},
    {.path = "structure.damping.ratios", .type = ValueType::RealList, .unit = "1", .default_toml = "-", .min = 0.0,
     .max = 10.0, .doc = "Damping ratios of modes 1, 2, ...; modes beyond the list take `ratio`."},
    {.path = "structure.damping.alpha", .type = ValueType::Real, .unit = "1/s", .default_toml = "0.0", .min = 0.0,
     .max = 1.0e6, .doc = "Rayleigh mass coefficient alpha."},
    {.path = "structure.damping.beta", .type = ValueType::Real, .unit = "s", .default_toml = "0.0", .min = 0.0,
     .max = 1.0, .doc = "Rayleigh stiffness coefficient beta."},
};


constexpr std::pair<std::string_view, StructureKind> kKinds[] = {{"prescribed", StructureKind::Prescribed},
                                                                  {"plate", StructureKind::Plate},
                                                                  {"beam", StructureKind::Beam},
                                                                  {"sdof", StructureKind::Sdof},
                                                                  {"mesh", StructureKind::Mesh}};
using Shape = BeamSectionConfig::Shape;
using Theory = BeamSectionConfig::Theory;
constexpr std::pair<std::string_view, Shape> kShapes[] = {{"rectangle", Shape::Rectangle}, {"circle", Shape::Circle}};
constexpr std::pair<std::string_view, Theory> kTheories[] = {{"euler_bernoulli", Theory::EulerBernoulli},
                                                             {"timoshenko", Theory::Timoshenko}};
constexpr std::pair<std::string_view, PlateConfig::Edge> kEdges[] = {
    {"x_min", PlateConfig::Edge::XMin}, {"x_max", PlateConfig::Edge::XMax}, {"y_min", PlateConfig::Edge::YMin},
    {"y_max", PlateConfig::Edge::YMax}, {"none", PlateConfig::Edge::None}};
constexpr std::pair<std::string_view, BeamConfig::End> kEnds[] = {{"start", BeamConfig::End::Start},
                                                                 {"end", BeamConfig::End::End},
                                                                 {"both", BeamConfig::End::Both},
                                                                 {"none", BeamConfig::End::None}};
constexpr std::pair<std::string_view, FeModalConfig::Damping> kDampings[] = {
    {"modal", FeModalConfig::Damping::Modal}, {"rayleigh", FeModalConfig::Damping::Rayleigh}};
constexpr std::pair<std::string_view, MeshConfig::Format> kFormats[] = {{"nastran", MeshConfig::Format::Nastran},
                                                                       {"gmsh", MeshConfig::Format::Gmsh}};
constexpr std::pair<std::string_view, MeshConfig::Format> kExtensions[] = {
    {".bdf", MeshConfig::Format::Nastran}, {".dat", MeshConfig::Format::Nastran}, {".nas", MeshConfig::Format::Nastran},
    {".blk", MeshConfig::Format::Nastran}, {".msh", MeshConfig::Format::Gmsh}};
constexpr std::pair<std::string_view, MeshConfig::Units> kUnits[] = {{"SI", MeshConfig::Units::SI},
                                                                    {"mm-t-s", MeshConfig::Units::MmTonneSecond}};

// The dimensions of a rectangle or circle section (`shape` read by the caller), theory and
// orientation: shared by kind = "beam" and the beam groups of a mesh.
void read_section_dims(const Section& b, BeamSectionConfig& c) {
  if (c.shape == Shape::Rectangle) {
    if (!b.has("width") || !b.has("height")) b.fail("section", "a rectangle needs `width` and `height`");
    if (b.has("diameter")) b.fail("diameter", "is for section = \"circle\"");
    c.width = *b.optional_real("width");
    c.height = *b.optional_real("height");
  } else {
    if (!b.has("diameter")) b.fail("section", "a circle needs `diameter`");
    if (b.has("width") || b.has("height")) b.fail(b.has("width") ? "width" : "height", "is for section = \"rectangle\"");
    c.diameter = *b.optional_real("diameter");
  }
  c.theory = choice(b, "theory", kTheories);
  c.orientation = b.vec3("orientation");
  if (norm(c.orientation) == 0.0) b.fail("orientation", "must not be the zero vector");
}

void read_mesh(const Section& s, const FeMaterialConfig& material, MeshConfig& c) {
  const Section m = s.table("mesh");
  c.origin = m.location("file");
  c.file = m.string("file");
  if (c.file.empty()) m.fail("file", "must name the mesh file");
  std::filesystem::path path(c.file);
  if (path.is_relative()) path = std::filesystem::path(m.file()).parent_path() / path;
  c.path = path.lexically_normal().string();
  if (m.has("format")) {
    c.format = choice(m, "format", kFormats);
  } else {
    std::string ext = path.extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    bool found = false;
    for (const auto& [e, f] : kExtensions)
      if (e == ext) c.format = f, found = true;
    if (!found)
      m.fail("file", fmt::format("the extension '{}' names no format: give `format` (nastran | gmsh) or use .bdf, .dat, "
                                 ".nas, .blk (nastran) or .msh (gmsh)", ext));
  }
  c.units = choice(m, "units", kUnits);
  for (const Section& g : m.table_array("group")) {
    MeshGroupConfig mg;
    mg.origin = g.location("name");
    mg.name = g.string("name");
    if (mg.name.empty()) g.fail("name", "must name a physical group");
    for (const auto& other : c.groups)
      if (other.name == mg.name) g.fail("name", fmt::format("group '{}' is given twice (also at {})", mg.name, other.origin));
    mg.thickness = g.optional_real("thickness");
    if (g.has("material")) {
      const Section gm = g.table("material");
      mg.material = FeMaterialConfig{gm.optional_real("youngs_modulus").value_or(material.youngs_modulus),
                                     gm.optional_real("poisson_ratio").value_or(material.poisson_ratio),
                                     gm.optional_real("density").value_or(material.density)};
    }
    if (g.has("section")) {
      BeamSectionConfig b;
      b.shape = choice(g, "section", kShapes);
      read_section_dims(g, b);
      mg.beam = b;
    } else {
      for (const char* k : {"width", "height", "diameter", "theory", "orientation"})
        if (g.has(k)) g.fail(k, "belongs to a beam section: give `section` (rectangle | circle) too");
    }
    if (!mg.thickness && !mg.beam)
      g.fail("name", "a group gives a `thickness` (shells) or a beam `section` (beams), or both");
    if (c.format == MeshConfig::Format::Nastran)
      g.fail("name", "groups are for Gmsh meshes; a Nastran file carries its own properties (PSHELL, PBAR, MAT1, ...)");
    c.groups.push_back(mg);
  }
}

void read_fe(const Section& s, StructureConfig& out) {
  FeModelConfig& fe = out.fe;
  const Section mat = s.table("material");
  fe.material = {mat.real("youngs_modulus"), mat.real("poisson_ratio"), mat.real("density")};
  const std::string kind(structure_kind_name(out.kind));
  for (const char* k : {"plate", "beam", "sdof", "mesh"})
    if (s.has(k) && kind != k) s.fail(k, fmt::format("is read only when kind = \"{}\" (kind is \"{}\")", k, kind));
  if (!s.has(kind)) s.fail(kind, fmt::format("kind = \"{}\" needs a [structure.{}] table", kind, kind));
  if (out.kind == StructureKind::Plate) {
    const Section p = s.table("plate");
    fe.plate.length = p.real("length");
    fe.plate.width = p.real("width");
    fe.plate.thickness = p.real("thickness");
    fe.plate.elements_x = static_cast<int>(p.integer("elements_x"));
    fe.plate.elements_y = static_cast<int>(p.integer("elements_y"));
    fe.plate.clamped_edge = choice(p, "clamped_edge", kEdges);
    fe.plate.origin = p.vec3("origin");
  } else if (out.kind == StructureKind::Beam) {
    const Section b = s.table("beam");
    BeamConfig& c = fe.beam;
    c.length = b.real("length");
    c.elements = static_cast<int>(b.integer("elements"));
    c.section.shape = choice(b, "section", kShapes);
    read_section_dims(b, c.section);
    c.start = b.vec3("start");
    // Unit vectors from here on, however large or small the components given (core/direction.hpp).
    c.direction = unit_direction(b.vec3("direction"));
    if (norm(c.direction) == 0.0) b.fail("direction", "must not be the zero vector");
    c.section.orientation = unit_direction(c.section.orientation);
    const Vec3& o = c.section.orientation;
    if (norm(o) == 0.0 || norm(cross(c.direction, o)) < 1e-6)
      b.fail("orientation", "must not be zero or parallel to `direction`");
    c.clamped_end = choice(b, "clamped_end", kEnds);
  } else if (out.kind == StructureKind::Mesh) {
    read_mesh(s, fe.material, fe.mesh);
  } else {
    const Section d = s.table("sdof");
    fe.sdof.mass = d.real("mass");
    fe.sdof.stiffness = d.real("stiffness");
    const std::string axis = d.string("axis");
    fe.sdof.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
    fe.sdof.position = d.vec3("position");
    if (const auto z = d.optional_real("damping_ratio")) {
      if (s.has("damping")) d.fail("damping_ratio", "give the damping either here or in [structure.damping], not both");
      fe.modes.damping_ratio = *z;
    }
  }
  for (const Section& c : s.table_array("clamp")) {
    FeClampConfig cl;
    cl.origin = c.location(c.has("node_set") ? "node_set" : c.has("sphere_center") ? "sphere_center" : "box_min");
    cl.node_set = c.optional_string("node_set");
    cl.box_min = c.optional_vec3("box_min");
    cl.box_max = c.optional_vec3("box_max");
    cl.sphere_center = c.optional_vec3("sphere_center");
    const bool box = cl.box_min.has_value() || cl.box_max.has_value();
    const bool sphere = cl.sphere_center.has_value() || c.has("sphere_radius");
    if (int(cl.node_set.has_value()) + int(box) + int(sphere) != 1)
      c.fail("give one of `node_set`, a box (`box_min`, `box_max`) or a sphere (`sphere_center`, `sphere_radius`)");
    if (box && !(cl.box_min && cl.box_max)) c.fail("a box needs both `box_min` and `box_max`");
    if (sphere) {
      if (!cl.sphere_center || !c.has("sphere_radius")) c.fail("a sphere needs both `sphere_center` and `sphere_radius`");
      cl.sphere_radius = *c.optional_real("sphere_radius");
    }
    fe.clamps.push_back(cl);
  }
  for (const Section& p : s.table_array("point_mass")) {
    FePointMassConfig pm;
    pm.origin = p.location("position");
    pm.position = p.vec3("position");
    pm.mass = p.real("mass");
    pm.rotary_inertia = p.vec3("rotary_inertia");
    pm.distributed = p.string("attach") == "distributed";
    pm.max_distance = p.optional_real("max_distance");
    fe.point_masses.push_back(pm);
  }
  for (const Section& p : s.table_array("spring")) {
    FeSpringConfig sp;
    sp.origin = p.location("position");
    sp.position = p.vec3("position");
    sp.stiffness = p.vec3("stiffness");
    sp.rotational_stiffness = p.vec3("rotational_stiffness");
    sp.max_distance = p.optional_real("max_distance");
    fe.springs.push_back(sp);
  }
  const Section m = s.table("modes");
  // An SDOF model has one mode: asking for the default ten would only be an error.
  fe.modes.count = out.kind == StructureKind::Sdof && !m.has("count") ? 1 : static_cast<int>(m.integer("count"));
  fe.modes.count_origin = m.location("count");
  fe.modes.lumped_mass = m.string("mass") == "lumped";
  if (s.has("damping") || out.kind != StructureKind::Sdof || !s.table("sdof").has("damping_ratio")) {
    const Section d = s.table("damping");
    fe.modes.damping_kind = choice(d, "kind", kDampings);
    if (fe.modes.damping_kind == FeModalConfig::Damping::Modal) {
      if (d.has("alpha") || d.has("beta")) d.fail(d.has("alpha") ? "alpha" : "beta", "is for kind = \"rayleigh\"");
      fe.modes.damping_ratio = d.real("ratio");
      if (const auto r = d.optional_real_list("ratios")) fe.modes.damping_ratios = *r;
    } else {
      if (d.has("ratio") || d.has("ratios")) d.fail(d.has("ratio") ? "ratio" : "ratios", "is for kind = \"modal\"");
      fe.modes.rayleigh_alpha = d.real("alpha");
      fe.modes.rayleigh_beta = d.real("beta");
      if (fe.modes.rayleigh_alpha == 0.0 && fe.modes.rayleigh_beta == 0.0)
        d.fail("Rayleigh damping needs alpha > 0 or beta > 0");
    }
  }
}

}  // namespace

std::span<const KeySpec> structure_keys() { return kStructureKeys; }

std::string_view structure_kind_name(StructureKind kind) {
  for (const auto& [name, k] : kKinds)
    if (k == kind) return name;
  return "?";
}

StructureConfig read_structure(const Section& root) {
  const Section s = root.table("structure");
  StructureConfig out;
  out.kind = choice(s, "kind", kKinds);
  if (out.kind == StructureKind::Prescribed) {
    if (!s.has("motion")) s.fail("motion", "a prescribed structure needs a motion table {direction, amplitude, frequency}");
    const Section m = s.table("motion");
    auto& p = out.prescribed;
    p.direction = unit_direction(m.vec3("direction"));
    if (norm(p.direction) == 0.0) m.fail("direction", "must not be the zero vector");
    if (m.has("amplitude") == m.has("acceleration"))
      m.fail("amplitude", "give exactly one of `amplitude` (m) or `acceleration` (m/s^2)");
    if (m.has("amplitude")) p.amplitudes = m.real_list("amplitude");
    else p.accelerations = m.real_list("acceleration");
    p.frequencies = m.real_list("frequency");
    // As the cases of a study (coupled_section.cpp): a bound on the points, products without overflow.
    constexpr std::size_t kMaxDrivePoints = 100000;
    const std::size_t levels = p.amplitudes.size() + p.accelerations.size();
    if (levels > kMaxDrivePoints || p.frequencies.size() > kMaxDrivePoints / levels)
      m.fail("frequency", fmt::format("{} amplitudes x {} frequencies make more than {} drive points; allowed: at most {}",
                                      levels, p.frequencies.size(), kMaxDrivePoints, kMaxDrivePoints));
    for (const Section& e : m.table_array("extra")) {
      MotionTerm t;
      t.kind = e.string("kind") == "rotation" ? MotionTerm::Kind::Rotation : MotionTerm::Kind::Translation;
      t.axis = unit_direction(e.vec3("axis"));
      if (norm(t.axis) == 0.0) e.fail("axis", "must not be the zero vector");
      t.amplitude = e.real("amplitude");
      t.frequency = e.real("frequency");
      t.phase = e.real("phase");
      p.extra_terms.push_back(t);
    }
    for (const char* k : {"material", "plate", "beam", "sdof", "mesh", "clamp", "point_mass", "spring", "modes", "damping"})
      if (s.has(k)) s.fail(k, "belongs to a finite-element structure (kind = \"plate\", \"beam\", \"sdof\" or \"mesh\")");
  } else {
    if (s.has("motion"))
      s.fail("motion", fmt::format("is read only when kind = \"prescribed\" (kind is \"{}\")", structure_kind_name(out.kind)));
    read_fe(s, out);
  }
  return out;
}

}  // namespace pdamp::config
