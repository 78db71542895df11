// [[damper]]: a cavity, the spheres in it, and the contact properties.
#include <cmath>

#include "pdamp/config/sections.hpp"

namespace pdamp::config {

namespace {
constexpr KeySpec kDamperKeys[] = {
    {.path = "damper", .type = ValueType::TableArray, .default_toml = "",
     .doc = "One block per particle damper (cavity with its particles)."},
    // cavity
    {.path = "damper.cavity", .type = ValueType::Table, .default_toml = "", .doc = "The cavity's shape and place."},
    {.path = "damper.cavity.shape", .type = ValueType::String, .default_toml = "\"box\"", .choices = "box|cylinder",
     .doc = "`box` (rectangular cavity) or `cylinder` (a bored hole, capped at both ends)."},
    {.path = "damper.cavity.size", .type = ValueType::Vec3, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 10.0, .min_exclusive = true, .doc = "Box edge lengths along its local x, y, z (required for a box)."},
    {.path = "damper.cavity.diameter", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 10.0, .min_exclusive = true, .doc = "Cylinder inner diameter (required for a cylinder)."},
    {.path = "damper.cavity.length", .type = ValueType::Real, .unit = "m", .default_toml = "-", .min = 0.0,
     .max = 10.0, .min_exclusive = true, .doc = "Cylinder inner length along its axis (required for a cylinder)."},
    {.path = "damper.cavity.center", .type = ValueType::Vec3, .unit = "m", .default_toml = "[0, 0, 0]",
     .doc = "Centre of the cavity at rest, in the global frame."},
    {.path = "damper.cavity.axis", .type = ValueType::Vec3, .unit = "1", .default_toml = "[0, 0, 1]",
     .doc = "Direction of the cavity's local z axis (the cylinder axis), normalised; any orientation."},
    {.path = "damper.cavity.roll", .type = ValueType::Real, .unit = "rad", .default_toml = "0.0", .min = -7.0,
     .max = 7.0, .doc = "Rotation of the cavity about its axis."},
    {.path = "damper.cavity.mount", .type = ValueType::String, .default_toml = "\"auto\"",
     .choices = "auto|surface|bored",
     .doc = "How the cavity is fixed to a finite-element structure. `surface`: a housing on the outside; its "
            "footprint (its projection on the structure along the local normal) must lie over the structure and "
            "its face nearest the structure must touch the outer surface without entering the material (for a flat "
            "box on a plate: centre half the box height plus half the thickness from the mid-surface, within "
            "`mount_tolerance`). `bored`: a hole in the material, which must lie inside it with at least "
            "`wall_thickness` of material all round; its volume times the structure's density is taken out of the "
            "cut elements' mass. `auto`: `bored` when the cavity centre lies in the material, `surface` otherwise. "
            "Not read for kind = \"prescribed\"."},
    {.path = "damper.cavity.mount_tolerance", .type = ValueType::Real, .unit = "m", .default_toml = "1.0e-4",
     .min = 0.0, .max = 0.01,
     .doc = "Surface mount: the largest gap between the cavity and the surface, overlap with the material and "
            "overhang of the footprint beyond the structure's edge that are accepted (a curved or faceted surface "
            "under a flat box needs more)."},
    {.path = "damper.cavity.wall_thickness", .type = ValueType::Real, .unit = "m", .default_toml = "5.0e-4",
     .min = 0.0, .max = 0.1,
     .doc = "Bored cavity: the least material left around the hole in every direction (to the outer surfaces "
            "and the free edges of the structure)."},
    {.path = "damper.cavity.remove_stiffness", .type = ValueType::Boolean, .default_toml = "false",
     .doc = "Bored cavity: also scale the Young's modulus of the elements the hole cuts by their solid fraction "
            "(their mass always is); false keeps their stiffness."},
    // attachment to a finite-element structure
    {.path = "damper.attachment", .type = ValueType::Table, .default_toml = "-",
     .doc = "How the cavity is fixed to a finite-element structure (not read for kind = \"prescribed\")."},
    {.path = "damper.attachment.point", .type = ValueType::Vec3, .unit = "m", .default_toml = "-",
     .doc = "Point of the structure the cavity is fixed to (default: the cavity centre); must lie in the material."},
    {.path = "damper.attachment.region_radius", .type = ValueType::Real, .unit = "m", .default_toml = "0.0",
     .min = 0.0, .max = 10.0,
     .doc = "0: the cavity moves rigidly with the node nearest to `point`; > 0: with the mean motion of the "
            "nodes within this radius (a bonded patch)."},
    {.path = "damper.attachment.mass", .type = ValueType::Real, .unit = "kg", .default_toml = "0.0", .min = 0.0,
     .max = 1.0e6, .doc = "Mass of the empty cavity (housing), added to the structure at the cavity centre."},
    {.path = "damper.attachment.rotary_inertia", .type = ValueType::Vec3, .unit = "kg m^2",
     .default_toml = "[0, 0, 0]", .min = 0.0, .doc = "Rotary inertia of the empty cavity about its centre."},
    // particles
    {.path = "damper.particles", .type = ValueType::Table, .default_toml = "", .doc = "The spheres."},
    {.path = "damper.particles.diameter", .type = ValueType::Real, .unit = "m", .default_toml = "", .min = 0.0,
     .max = 1.0, .min_exclusive = true, .doc = "Sphere diameter (the mean one when `diameter_spread` > 0)."},
    {.path = "damper.particles.diameter_spread", .type = ValueType::Real, .unit = "1", .default_toml = "0.0",
     .min = 0.0, .max = 0.5, .max_exclusive = true,
     .doc = "Polydispersity: diameters uniform in [d (1 - s), d (1 + s)]."},
    {.path = "damper.particles.density", .type = ValueType::Real, .unit = "kg/m^3", .default_toml = "7800.0",
     .min = 0.0, .max = 1.0e5, .min_exclusive = true, .doc = "Particle material density."},
    {.path = "damper.particles.youngs_modulus", .type = ValueType::Real, .unit = "Pa", .default_toml = "2.0e11",
     .min = 1.0e3, .max = 2.0e12, .doc = "Particle Young's modulus E."},
    {.path = "damper.particles.poisson_ratio", .type = ValueType::Real, .unit = "1", .default_toml = "0.3",
     .min = 0.0, .max = 0.5, .max_exclusive = true, .doc = "Particle Poisson ratio nu."},
    {.path = "damper.particles.count", .type = ValueType::Integer, .unit = "1", .default_toml = "-", .min = 1,
     .max = 5.0e7, .doc = "Number of spheres (give either `count` or `fill_ratio`)."},
    {.path = "damper.particles.fill_ratio", .type = ValueType::Real, .unit = "1", .default_toml = "-", .min = 0.0,
     .max = 1.0, .doc = "Bulk volume of the particles over the cavity volume: N = round(fill phi V / V_sphere)."},
    {.path = "damper.particles.packing_fraction", .type = ValueType::Real, .unit = "1", .default_toml = "0.6",
     .min = 0.05, .max = 0.74, .min_exclusive = true, .doc = "Packing fraction phi of the bulk used with `fill_ratio`."},
    {.path = "damper.particles.fill", .type = ValueType::String, .default_toml = "\"poured\"", .choices = "poured|lattice",
     .doc = "How the cavity is filled before the run: `poured` (spheres rained in by random sequential insertion in "
            "batches, each settled under gravity: a random bed like a real poured damper) or `lattice` (a jittered "
            "FCC lattice, settled: an ordered bed, which stays ordered under shaking when there is friction)."},
    // contacts
    {.path = "damper.contact", .type = ValueType::Table, .default_toml = "-",
     .doc = "Particle-particle contact properties."},
    {.path = "damper.contact.restitution", .type = ValueType::Real, .unit = "1", .default_toml = "0.6", .min = 0.05,
     .max = 1.0, .doc = "Normal coefficient of restitution e that a binary collision produces (1 = elastic)."},
    {.path = "damper.contact.friction", .type = ValueType::Real, .unit = "1", .default_toml = "0.3", .min = 0.0,
     .max = 10.0, .doc = "Coulomb sliding friction coefficient mu."},
    {.path = "damper.contact.rolling_friction", .type = ValueType::Real, .unit = "1", .default_toml = "0.0",
     .min = 0.0, .max = 1.0, .doc = "Rolling resistance coefficient mu_r (constant directional torque mu_r R* F_n)."},
    {.path = "damper.wall_contact", .type = ValueType::Table, .default_toml = "-",
     .doc = "Particle-wall contact properties."},
    {.path = "damper.wall_contact.restitution", .type = ValueType::Real, .unit = "1", .default_toml = "0.6",
     .min = 0.05, .max = 1.0, .doc = "Normal coefficient of restitution against the walls."},
    {.path = "damper.wall_contact.friction", .type = ValueType::Real, .unit = "1", .default_toml = "0.3",
     .min = 0.0, .max = 10.0, .doc = "Coulomb friction coefficient against the walls."},
    {.path = "damper.wall_contact.rolling_friction", .type = ValueType::Real, .unit = "1", .default_toml = "0.0",
     .min = 0.0, .max = 1.0, .doc = "Rolling resistance coefficient against the walls."},
    {.path = "damper.contact_law", .type = ValueType::Table, .default_toml = "-",
     .doc = "Variant of the tangential contact law, for particle-particle and particle-wall contacts alike "
            "(docs/theory/contact.md). The defaults are the energy-consistent law; LIGGGHTS' and LAMMPS' rule is "
            "coulomb_test = \"spring\", history_turn = \"project\", velocities = \"half_step\" (both give the "
            "same dissipation on shaken beds within a few per cent)."},
    {.path = "damper.contact_law.coulomb_test", .type = ValueType::String, .default_toml = "\"spring_and_dashpot\"",
     .choices = "spring|spring_and_dashpot",
     .doc = "What the Coulomb cap mu F_n bounds: `spring` (the tangential spring alone; the dashpot is dropped "
            "while sliding) or `spring_and_dashpot` (spring plus dashpot, both kept and capped together)."},
    {.path = "damper.contact_law.history_turn", .type = ValueType::String, .default_toml = "\"keep_length\"",
     .choices = "project|keep_length",
     .doc = "How the stored tangential displacement is turned into the new tangent plane each step: `project` "
            "(its normal part dropped) or `keep_length` (the projection rescaled to the old length)."},
    {.path = "damper.contact_law.velocities", .type = ValueType::String, .default_toml = "\"predicted\"",
     .choices = "half_step|predicted",
     .doc = "Velocities the contact forces see: `half_step` (v_{n+1/2} of the velocity-Verlet step) or "
            "`predicted` (v_{n+1/2} + F_n/m dt/2, centred on the positions' time)."},
    {.path = "damper.wall", .type = ValueType::Table, .default_toml = "-", .doc = "Cavity wall material."},
    {.path = "damper.wall.youngs_modulus", .type = ValueType::Real, .unit = "Pa", .default_toml = "2.0e11",
     .min = 1.0e3, .max = 2.0e12, .doc = "Wall Young's modulus."},
    {.path = "damper.wall.poisson_ratio", .type = ValueType::Real, .unit = "1", .default_toml = "0.3", .min = 0.0,
     .max = 0.5, .max_exclusive = true, .doc = "Wall Poisson ratio."},
};

ContactConfig read_contact(const Section& c) {
  ContactConfig out;
  out.restitution = c.real("restitution");
  out.friction = c.real("friction");
  out.rolling_friction = c.real("rolling_friction");
  return out;
}
}  // namespace

std::span<const KeySpec> damper_keys() { return kDamperKeys; }

std::vector<DamperConfig> read_dampers(const Section& root) {
  std::vector<DamperConfig> out;
  for (const Section& d : root.table_array("damper")) {
    DamperConfig dc;
    const Section c = d.table("cavity");
    auto& cav = dc.cavity;
    cav.shape = c.string("shape") == "cylinder" ? CavityConfig::Shape::Cylinder : CavityConfig::Shape::Box;
    if (cav.shape == CavityConfig::Shape::Box) {
      if (!c.has("size")) c.fail("size", "a box cavity needs size = [lx, ly, lz] in m");
      if (c.has("diameter") || c.has("length")) c.fail("diameter", "a box cavity takes `size`, not diameter/length");
      cav.size = c.vec3("size");
    } else {
      if (c.has("size")) c.fail("size", "a cylinder cavity takes diameter and length, not `size`");
      if (!c.has("diameter") || !c.has("length"))
        c.fail("diameter", "a cylinder cavity needs `diameter` and `length` in m");
      cav.diameter = *c.optional_real("diameter");
      cav.length = *c.optional_real("length");
    }
    cav.origin = c.location("center");
    cav.center = c.vec3("center");
    cav.axis = c.vec3("axis");
    if (norm(cav.axis) == 0.0) c.fail("axis", "must not be the zero vector");
    cav.axis = normalized(cav.axis);
    cav.roll = c.real("roll");
    const std::string mount = c.string("mount");
    cav.mount = mount == "surface" ? CavityConfig::Mount::Surface
                : mount == "bored" ? CavityConfig::Mount::Bored
                                   : CavityConfig::Mount::Auto;
    cav.mount_tolerance = c.real("mount_tolerance");
    cav.wall_thickness = c.real("wall_thickness");
    cav.remove_stiffness = c.boolean("remove_stiffness");

    const Section p = d.table("particles");
    auto& pc = dc.particles;
    pc.diameter = p.real("diameter");
    pc.diameter_spread = p.real("diameter_spread");
    pc.density = p.real("density");
    pc.youngs_modulus = p.real("youngs_modulus");
    pc.poisson_ratio = p.real("poisson_ratio");
    pc.count = p.optional_integer("count");
    pc.fill_ratio = p.optional_real("fill_ratio");
    pc.packing_fraction = p.real("packing_fraction");
    pc.fill = p.string("fill") == "lattice" ? ParticleConfig::Fill::Lattice : ParticleConfig::Fill::Poured;
    if (pc.count.has_value() == pc.fill_ratio.has_value())
      p.fail("count", "give exactly one of `count` (>= 1) or `fill_ratio` (in [0, 1])");

    const Section a = d.table("attachment");
    dc.attachment.origin = a.location("point");
    dc.attachment.point = a.optional_vec3("point");
    dc.attachment.region_radius = a.real("region_radius");
    dc.attachment.mass = a.real("mass");
    dc.attachment.rotary_inertia = a.vec3("rotary_inertia");

    dc.contact = read_contact(d.table("contact"));
    dc.wall_contact = read_contact(d.table("wall_contact"));
    const Section law = d.table("contact_law");
    dc.contact_law.coulomb_spring_only = law.string("coulomb_test") == "spring";
    dc.contact_law.history_keep_length = law.string("history_turn") == "keep_length";
    dc.contact_law.half_step_velocities = law.string("velocities") == "half_step";
    const Section w = d.table("wall");
    dc.wall.youngs_modulus = w.real("youngs_modulus");
    dc.wall.poisson_ratio = w.real("poisson_ratio");
    out.push_back(dc);
  }
  return out;
}

}  // namespace pdamp::config
