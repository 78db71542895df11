#include "pdamp/dem/bed_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pdamp/core/error.hpp"

namespace pdamp::dem {

DamperSetup make_damper_setup(const config::DamperConfig& d, std::size_t index, Rng& rng) {
  DamperSetup s;
  s.name = fmt::format("damper[{}]", index);
  const auto& c = d.cavity;
  s.geometry = c.shape == config::CavityConfig::Shape::Box ? CavityGeometry::box(c.size)
                                                           : CavityGeometry::cylinder(c.diameter, c.length);
  s.rest_center = c.center;
  s.rest_rotation = cavity_orientation(c.axis, c.roll);
  const auto& p = d.particles;
  const double pi = 3.14159265358979323846;
  const double dmean = p.diameter, spread = p.diameter_spread;
  // Mean sphere volume of diameters uniform in [d(1-s), d(1+s)]: pi/6 d^3 (1 + s^2).
  const double v_mean = pi / 6.0 * dmean * dmean * dmean * (1.0 + spread * spread);
  if (p.count) {
    s.requested_count = static_cast<std::size_t>(*p.count);
  } else {
    s.requested_count =
        static_cast<std::size_t>(std::llround(*p.fill_ratio * p.packing_fraction * s.geometry.volume() / v_mean));
  }
  s.radii.resize(s.requested_count);
  for (double& r : s.radii) r = 0.5 * dmean * (spread > 0 ? 1.0 + spread * rng.uniform(-1.0, 1.0) : 1.0);
  const double d_max = dmean * (1.0 + spread);
  const double smallest_extent = 2.0 * std::min({s.geometry.half_extent().x, s.geometry.half_extent().y,
                                                 s.geometry.half_extent().z});
  if (d_max >= smallest_extent)
    throw InputError(fmt::format("{}.diameter: {:.4g} m spheres do not fit in the cavity ({}); allowed: a largest "
                                 "diameter below the cavity's smallest dimension, {:.4g} m",
                                 p.origin.empty() ? s.name + ".particles" : p.origin, d_max, s.geometry.describe(),
                                 smallest_extent));
  s.density = p.density;
  s.fill = p.fill == config::ParticleConfig::Fill::Lattice ? FillMethod::Lattice : FillMethod::Poured;
  s.particle_material = {p.youngs_modulus, p.poisson_ratio};
  s.wall_material = {d.wall.youngs_modulus, d.wall.poisson_ratio};
  const config::ContactLawConfig& law = d.contact_law;
  const TangentialLaw tangential{law.coulomb_spring_only ? CoulombTest::kSpring : CoulombTest::kSpringAndDashpot,
                                 law.history_keep_length ? HistoryTurn::kKeepLength : HistoryTurn::kProject};
  s.contacts.particle_particle = make_pair_params(s.particle_material, s.particle_material, d.contact.restitution,
                                                  d.contact.friction, d.contact.rolling_friction, tangential);
  s.contacts.particle_wall = make_pair_params(s.particle_material, s.wall_material, d.wall_contact.restitution,
                                              d.wall_contact.friction, d.wall_contact.rolling_friction, tangential);
  s.contacts.velocities = law.half_step_velocities ? ContactVelocities::kHalfStep : ContactVelocities::kPredicted;
  return s;
}

ParticleBed make_bed(const DamperSetup& s, const Vec3& gravity) {
  RigidPose pose;
  pose.center = s.rest_center;
  pose.rotation = s.rest_rotation;
  return ParticleBed(s.geometry, pose, s.contacts, gravity);
}

double default_impact_speed(const std::vector<DamperSetup>& dampers, double max_drive_velocity, const Vec3& gravity) {
  // Free fall over the cavity's height along gravity.
  double height = 0.0;
  const double gn = norm(gravity);
  for (const auto& d : dampers) {
    const Vec3 down_local = gn > 0 ? d.rest_rotation.transposed() * (gravity / gn) : Vec3{};
    height = std::max(height, 2.0 * d.geometry.support(down_local));
  }
  return 2.0 * max_drive_velocity + std::sqrt(2.0 * norm(gravity) * height);
}

TimeStepReport choose_time_step(const config::RunConfig& run, const std::vector<DamperSetup>& dampers,
                                double v_max, const std::string& file) {
  TimeStepReport r;
  r.max_impact_speed = v_max;
  r.rayleigh = 1e300;
  r.contact_duration = 1e300;
  for (const auto& d : dampers) {
    if (d.radii.empty()) continue;
    const double r_min = *std::min_element(d.radii.begin(), d.radii.end());
    r.rayleigh = std::min(r.rayleigh, rayleigh_time_step(r_min, d.density, d.particle_material.youngs_modulus,
                                                         d.particle_material.poisson_ratio));
    // Shortest contacts: the smallest spheres; against the wall (m* = m, R* = R) and each other.
    const double m_min = d.density * 4.0 / 3.0 * 3.14159265358979323846 * r_min * r_min * r_min;
    if (v_max > 0) {
      r.contact_duration = std::min(
          {r.contact_duration,
           hertz_contact_duration(0.5 * m_min, 0.5 * r_min, d.contacts.particle_particle.effective_youngs, v_max),
           hertz_contact_duration(m_min, r_min, d.contacts.particle_wall.effective_youngs, v_max)});
    }
  }
  if (r.rayleigh == 1e300) {  // no particles at all
    r.dt = run.dt.value_or(0.0);
    return r;
  }
  const double rayleigh_limit = kMaxRayleighFraction * r.rayleigh;
  const double contact_limit = r.contact_duration / kMinStepsPerContact;
  r.limit = std::min(rayleigh_limit, contact_limit);
  r.limiting_rule = rayleigh_limit <= contact_limit
                        ? fmt::format("{} x Rayleigh step", kMaxRayleighFraction)
                        : fmt::format("contact duration / {} at {:.3g} m/s", kMinStepsPerContact, v_max);
  r.dt = run.dt ? *run.dt : run.dt_fraction * r.rayleigh;
  // The default fraction is only a default: lower it to the safe limit rather than refuse it.
  if (!run.dt && !run.dt_fraction_given && r.dt > r.limit) {
    r.dt = r.limit;
    r.limiting_rule += " (default dt_fraction lowered to it)";
  }
  r.safe = r.dt <= r.limit * (1.0 + 1e-12);
  if (!r.safe && !run.force_dt) {
    throw InputError(fmt::format(
        "{}: run.{}: time step {:.4g} s is unsafe; allowed: <= {:.4g} s ({}; Rayleigh step {:.4g} s, "
        "contact duration {:.4g} s); lower it or set run.force_dt = true",
        file, run.dt ? "dt" : "dt_fraction", r.dt, r.limit, r.limiting_rule, r.rayleigh, r.contact_duration));
  }
  return r;
}

}  // namespace pdamp::dem
