#include "pdamp/coupling/cavity_placement.hpp"

#include <fmt/format.h>

#include <cmath>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/placement.hpp"

namespace pdamp::coupling {

namespace {

fem::CavityBody body_of(const dem::DamperSetup& d) {
  fem::CavityBody b;
  b.shape = d.geometry.shape() == dem::CavityShape::Box ? fem::CavityBody::Shape::Box : fem::CavityBody::Shape::Cylinder;
  b.center = {d.rest_center.x, d.rest_center.y, d.rest_center.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b.rotation(i, j) = d.rest_rotation.m[i][j];
  const Vec3 h = d.geometry.half_extent();
  b.half = {h.x, h.y, h.z};
  return b;
}

// Millimetres, with round-off (below 1e-12 m, far below any tolerance) shown as 0.
double mm(double m) { return std::abs(m) < 1e-12 ? 0.0 : 1e3 * m; }
double unit(double c) { return std::abs(c) < 1e-12 ? 0.0 : c; }
std::string point(const fem::Vector3& p) {
  return fmt::format("({:.4g}, {:.4g}, {:.4g}) m", unit(p.x()), unit(p.y()), unit(p.z()));
}

std::vector<std::string> place_on_surface(const fem::Model& model, const config::CavityConfig& cav,
                                          const fem::CavityBody& body, const std::string& name) {
  const fem::SurfaceMount m = fem::measure_surface_mount(model, body);
  const double tol = cav.mount_tolerance;
  const char* noun = body.noun();
  const std::string hint = "move cavity.center (or set cavity.mount = \"bored\" for a hole in the material)";
  if (cav.mount == config::CavityConfig::Mount::Surface && m.centre_in_material)
    throw InputError(fmt::format("{}: cavity.mount = \"surface\" but the {}'s centre lies in the material ({:.3g} mm "
                                 "from the mid-surface, half thickness {:.3g} mm); {}",
                                 cav.origin, noun, mm(m.centre_distance), mm(m.half_thickness), hint));
  if (m.overhang > tol)
    throw InputError(fmt::format("{}: the {}'s footprint leaves the structure by {:.1f} mm beyond its edge at {} "
                                 "({:.0f} % of its area over nothing; allowed <= {:.3g} mm, cavity.mount_tolerance); "
                                 "move cavity.center inwards",
                                 cav.origin, noun, mm(m.overhang), point(m.edge_point),
                                 100.0 * m.area_over_nothing / m.footprint_area, mm(tol)));
  // Where a flat face sitting on the surface would put the centre, for the messages.
  const double seat = body.support(-m.normal) + m.half_thickness;
  if (m.penetration > tol)
    throw InputError(fmt::format("{}: the {} enters the structure's material by {:.3g} mm at {} (allowed <= {:.3g} mm, "
                                 "cavity.mount_tolerance): its centre is {:.4g} mm from the mid-surface, a {} seated on "
                                 "the surface has it at {:.4g} mm (half its extent along the normal plus half the "
                                 "thickness); {}",
                                 cav.origin, noun, mm(m.penetration), point(m.penetration_point), mm(tol),
                                 mm(m.centre_distance), noun, mm(seat), hint));
  if (m.gap > tol)
    throw InputError(fmt::format("{}: the {} does not sit on the structure: {:.3g} mm between it and the surface under "
                                 "it (allowed <= {:.3g} mm, cavity.mount_tolerance): its centre is {:.4g} mm from the "
                                 "mid-surface, seated on the surface it would be {:.4g} mm; {}",
                                 cav.origin, noun, mm(m.gap), mm(tol), mm(m.centre_distance), mm(seat), hint));
  return {fmt::format("{}: {} on the structure's surface (normal ({:.3g}, {:.3g}, {:.3g})): footprint {:.4g} mm^2, all "
                      "over the structure; nearest-surface distance {:.3g} mm (tolerance {:.3g} mm)",
                      name, noun, unit(m.normal.x()), unit(m.normal.y()), unit(m.normal.z()), 1e6 * m.footprint_area, mm(m.gap),
                      mm(tol))};
}

std::vector<std::string> bore(fem::Model& model, const config::CavityConfig& cav, const fem::CavityBody& body,
                              const std::string& name) {
  const fem::BoreFit fit = fem::measure_bore_fit(model, body);
  const double wall = cav.wall_thickness;
  const char* noun = body.noun();
  if (fit.clearance < wall - 1e-9 * body.half.norm()) {
    if (fit.clearance < 0)
      throw InputError(fmt::format("{}: the bored {} does not fit in the material: it breaks out by {:.3g} mm at {} "
                                   "(nearest material {}); with cavity.wall_thickness = {:.3g} mm it misses by {:.3g} mm",
                                   cav.origin, noun, mm(-fit.clearance), point(fit.where), point(fit.boundary),
                                   mm(wall), mm(wall - fit.clearance)));
    throw InputError(fmt::format("{}: the bored {} leaves only {:.3g} mm of material at {} (to the boundary at {}), less "
                                 "than cavity.wall_thickness = {:.3g} mm: it misses by {:.3g} mm",
                                 cav.origin, noun, mm(fit.clearance), point(fit.where), point(fit.boundary), mm(wall),
                                 mm(wall - fit.clearance)));
  }
  const fem::BoreRemoval removal = fem::remove_bore_material(model, body, cav.remove_stiffness);
  return {fmt::format("{}: {} bored in the material, thinnest wall {:.3g} mm at {} (cavity.wall_thickness {:.3g} mm)",
                      name, noun, mm(fit.clearance), point(fit.where), mm(wall)),
          fmt::format("{}: the bore {}", name, removal.describe())};
}

}  // namespace

std::vector<std::string> place_cavity(fem::Model& model, const config::CavityConfig& cavity,
                                      const dem::DamperSetup& damper) {
  if (model.shells.empty() && model.triangles.empty() && model.beams.empty())
    return {fmt::format("{}: the structure has no elements: the cavity's placement is not checked", damper.name)};
  const fem::CavityBody body = body_of(damper);
  config::CavityConfig::Mount mount = cavity.mount;
  if (mount == config::CavityConfig::Mount::Auto)
    mount = fem::in_material(model, body.center) ? config::CavityConfig::Mount::Bored
                                                 : config::CavityConfig::Mount::Surface;
  if (mount == config::CavityConfig::Mount::Bored) return bore(model, cavity, body, damper.name);
  return place_on_surface(model, cavity, body, damper.name);
}

}  // namespace pdamp::coupling
