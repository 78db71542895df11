// Poured fill: batches of random sequential insertion, each settled under gravity (pouring.hpp).
#include "pdamp/dem/pouring.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "pdamp/core/error.hpp"
#include "pdamp/dem/sphere_grid.hpp"

namespace pdamp::dem {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Raw candidates drawn per sphere before it is given up, counting those outside the open region
// (a bound, so that insertion always ends).
constexpr int kPourRawCandidates = 200000;

// Random sequential insertion of spheres first, first + 1, ... into the bed's free volume, in the
// cavity frame. `floor`: the lowest admissible height of a centre along `up` (no floor without
// gravity). Returns the index of the first sphere that found no place.
std::size_t insert_batch(ParticleBed& bed, const std::vector<double>& radii, std::size_t first, double density,
                         const Vec3& up, double floor, Rng& rng) {
  const CavityGeometry& g = bed.geometry();
  const RigidPose pose = bed.pose();
  Particles& p = bed.particles();
  const double r_max = *std::max_element(radii.begin(), radii.end());
  const double clearance = kPourClearance * 2.0 * r_max;
  SphereGrid grid(2.0 * r_max + clearance);
  std::vector<Vec3> local(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) grid.insert(local[i] = pose.to_local(p.position[i]), static_cast<std::uint32_t>(i));
  const Vec3 h = g.half_extent();
  std::size_t k = first;
  for (; k < radii.size(); ++k) {
    const double r = radii[k];
    bool placed = false;
    int attempts = 0;
    for (int raw = 0; raw < kPourRawCandidates && attempts < kPourAttempts && !placed; ++raw) {
      const Vec3 q{rng.uniform(-h.x + r, h.x - r), rng.uniform(-h.y + r, h.y - r), rng.uniform(-h.z + r, h.z - r)};
      if (dot(up, q) < floor || !g.fits(q, r + clearance)) continue;
      ++attempts;
      bool free = true;
      grid.near(q, [&](std::uint32_t j) {
        const double reach = r + p.radius[j] + clearance;
        free = free && norm2(q - local[j]) >= reach * reach;
      });
      if (!free) continue;
      const std::size_t id = p.add(pose.to_global(q), r, density);
      local.push_back(q);
      grid.insert(q, static_cast<std::uint32_t>(id));
      placed = true;
    }
    if (!placed) break;
  }
  return k;
}

// Steps the bed with its cavity at rest for at least `min_time` and until the kinetic energy per
// sphere is below kPourBatchTolerance m g d (or `time_limit`). Returns the steps taken.
std::uint64_t settle_batch(ParticleBed& bed, double dt, double min_time, double time_limit) {
  const RigidPose pose = bed.pose();
  bed.prepare(pose, dt);
  const Particles& p = bed.particles();
  double mean_d = 0.0;
  for (double r : p.radius) mean_d += 2.0 * r;
  mean_d /= static_cast<double>(p.size());
  const double scale = p.total_mass() * norm(bed.gravity()) * mean_d;
  const auto check_every = static_cast<std::uint64_t>(std::max(1.0, 1e-3 / dt));  // each ms
  const auto min_steps = static_cast<std::uint64_t>(std::ceil(min_time / dt));
  const auto max_steps = std::max(min_steps, static_cast<std::uint64_t>(std::ceil(time_limit / dt)));
  std::uint64_t k = 0;
  while (k < max_steps) {
    bed.step(dt, pose);
    ++k;
    if (k >= min_steps && k % check_every == 0) {
      const EnergyState e = bed.energy_state();
      if (e.kinetic_translational + e.kinetic_rotational < kPourBatchTolerance * scale) break;
    }
  }
  return k;
}

// Highest sphere top along `up` in the cavity frame, or the cavity's lowest point when empty.
double bed_top(const ParticleBed& bed, const Vec3& up) {
  const Particles& p = bed.particles();
  double top = -bed.geometry().support(-up);
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, dot(up, bed.pose().to_local(p.position[i])) + p.radius[i]);
  return top;
}

// The spheres of `from` copied into `to` (empty, same cavity), numbered cell by cell in the cavity
// frame (layers along z, rows along y, then x), at rest when `at_rest`.
void copy_in_cell_order(const ParticleBed& from, ParticleBed& to, double cell, double density, bool at_rest) {
  const Particles& p = from.particles();
  std::vector<std::array<std::int64_t, 3>> key(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 q = from.pose().to_local(p.position[i]);
    key[i] = {static_cast<std::int64_t>(std::floor(q.z / cell)), static_cast<std::int64_t>(std::floor(q.y / cell)),
              static_cast<std::int64_t>(std::floor(q.x / cell))};
  }
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  Particles& q = to.particles();
  for (std::size_t i : order) {
    const std::size_t id = q.add(p.position[i], p.radius[i], density);
    if (!at_rest) {
      q.velocity[id] = p.velocity[i];
      q.angular_velocity[id] = p.angular_velocity[i];
    }
  }
}

}  // namespace

void relax_to_rest(ParticleBed& bed, double dt, int steps) {
  Particles& p = bed.particles();
  const RigidPose rest = bed.pose();
  for (int k = 0; k < steps; ++k) {
    bed.step(dt, rest);
    double power = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      power += dot(p.force[i], p.velocity[i]) + dot(p.torque[i], p.angular_velocity[i]);
    if (power < 0.0)
      for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = p.angular_velocity[i] = {};
  }
}

PourReport pour_particles(ParticleBed& bed, const std::vector<double>& radii, double density, double dt,
                          double time_limit, Rng& rng, const std::string& where,
                          const std::function<void(std::size_t, std::size_t, double)>& on_batch) {
  PourReport report;
  if (radii.empty()) return report;
  if (bed.particles().size() != 0) throw Error("pour_particles: the bed must be empty");
  const CavityGeometry& g = bed.geometry();
  const double r_max = *std::max_element(radii.begin(), radii.end());
  const Vec3 gravity = bed.gravity();
  const double gn = norm(gravity);

  // Without gravity: random sequential insertion in the whole cavity, if that takes them all.
  if (gn == 0.0) {
    ParticleBed cloud = bed;
    if (insert_batch(cloud, radii, 0, density, {}, -1e300, rng) == radii.size()) {
      report.batches = 1;
      copy_in_cell_order(cloud, bed, 2.0 * r_max, density, true);
      return report;
    }
    report.auxiliary_gravity = true;
  }
  const Vec3 pour_gravity = gn > 0 ? gravity : bed.pose().rotation * Vec3{0.0, 0.0, -kAuxiliaryGravity};
  const Vec3 up = bed.pose().rotation.transposed() * (-pour_gravity / norm(pour_gravity));
  // Stiff materials poured soft (pouring.hpp): E* and G* scaled by s, the step by s^(-2/5).
  BedContacts soft = bed.contacts();
  const double s = std::min(1.0, kPourModulus / soft.particle_particle.effective_youngs);
  for (ContactPairParams* law : {&soft.particle_particle, &soft.particle_wall}) {
    law->effective_youngs *= s;
    law->effective_shear *= s;
  }
  const double pour_dt = dt * std::pow(s, -0.4);
  ParticleBed work(g, bed.pose(), soft, pour_gravity);
  // Free fall over the cavity's height along gravity.
  const double fall_time = std::sqrt(2.0 * (g.support(up) + g.support(-up)) / norm(pour_gravity));
  std::size_t placed = 0;
  while (placed < radii.size()) {
    const double floor = bed_top(work, up) - 2.0 * r_max;
    const std::size_t next = insert_batch(work, radii, placed, density, up, floor, rng);
    if (next == placed) {
      double solid = 0.0;
      for (std::size_t i = 0; i < placed; ++i) solid += 4.0 / 3.0 * kPi * radii[i] * radii[i] * radii[i];
      throw InputError(fmt::format(
          "{}: {} spheres do not fit in the cavity ({}) as a poured bed: {} did (a solid volume fraction of "
          "{:.3f}); lower fill_ratio or count, or use particles.fill = \"lattice\" (an ordered bed)",
          where, radii.size(), g.describe(), placed, solid / g.volume()));
    }
    placed = next;
    ++report.batches;
    const std::uint64_t steps = settle_batch(work, pour_dt, fall_time, time_limit);
    report.steps += steps;
    report.time += static_cast<double>(steps) * pour_dt;
    if (on_batch) on_batch(placed, report.batches, report.time);
  }
  copy_in_cell_order(work, bed, 2.0 * r_max, density, report.auxiliary_gravity || s < 1.0);
  if (s < 1.0) {
    bed.prepare(bed.pose(), dt);
    relax_to_rest(bed, dt, kRelaxSteps);
    report.steps += kRelaxSteps;
    report.time += kRelaxSteps * dt;
  }
  return report;
}

}  // namespace pdamp::dem
