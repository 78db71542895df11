#include "pdamp/dem/filling.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "pdamp/core/error.hpp"
#include "pdamp/dem/pouring.hpp"

namespace pdamp::dem {

namespace {

// FCC sites of nearest-neighbour spacing d (1 + gap), the lattice shifted by `offset` (in cube
// edges), kept where a sphere of radius d (1 + gap) / 2 fits in the cavity.
std::vector<Vec3> lattice_sites(const CavityGeometry& g, double d, double gap, const Vec3& offset) {
  const double spacing = d * (1.0 + gap), clear = 0.5 * spacing;
  const double cube = spacing * std::sqrt(2.0);
  const Vec3 h = g.half_extent();
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = static_cast<int>(std::ceil(2.0 * h[a] / cube)) + 1;
  std::vector<Vec3> sites;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const Vec3& b : basis) {
          const Vec3 p{-h.x + clear + (i + b.x + offset.x) * cube, -h.y + clear + (j + b.y + offset.y) * cube,
                       -h.z + clear + (k + b.z + offset.z) * cube};
          if (g.fits(p, clear)) sites.push_back(p);
        }
  return sites;
}

// The lattice that holds the most spheres: gaps from kInsertionGap down to kMinInsertionGap and
// shifts by quarters of a cube edge (how layers meet the walls matters in small cavities); ties
// go to the larger gap (more room for the random displacement).
struct Lattice {
  double gap = kInsertionGap;
  std::vector<Vec3> sites;
};

Lattice best_lattice(const CavityGeometry& g, double d) {
  Lattice best;
  for (int step = 0; step <= 4; ++step) {
    const double gap = kInsertionGap - (kInsertionGap - kMinInsertionGap) * step / 4.0;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int c = 0; c < 4; ++c) {
          std::vector<Vec3> sites = lattice_sites(g, d, gap, {a / 4.0, b / 4.0, c / 4.0});
          if (sites.size() > best.sites.size()) best = {gap, std::move(sites)};
        }
  }
  return best;
}

}  // namespace

std::size_t insertion_capacity(const CavityGeometry& geometry, double d_max) {
  return best_lattice(geometry, d_max).sites.size();
}

namespace {
[[noreturn]] void refuse_overfill(const CavityGeometry& g, std::size_t count, double d_max, std::size_t capacity,
                                  const std::string& where) {
  const double v_sphere = 3.14159265358979323846 / 6.0 * d_max * d_max * d_max;
  throw InputError(fmt::format(
      "{}: {} spheres of diameter {:.4g} m do not fit in the cavity ({}); it holds at most {} (a solid "
      "volume fraction of {:.3f}: lower fill_ratio or count)",
      where, count, d_max, g.describe(), capacity, static_cast<double>(capacity) * v_sphere / g.volume()));
}
}  // namespace

const char* fill_method_name(FillMethod m) { return m == FillMethod::Poured ? "poured" : "lattice"; }

void require_capacity(const CavityGeometry& geometry, const std::vector<double>& radii, FillMethod method,
                      const std::string& where) {
  if (radii.empty()) return;
  if (method == FillMethod::Poured) {
    double solid = 0.0;
    for (double r : radii) solid += 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
    if (solid > kPouredSolidLimit * geometry.volume())
      throw InputError(fmt::format(
          "{}: {} spheres fill {:.3f} of the cavity ({}) with solid, more than a random packing holds ({}); lower "
          "fill_ratio or count",
          where, radii.size(), solid / geometry.volume(), geometry.describe(), kPouredSolidLimit));
    return;
  }
  const double d_max = 2.0 * *std::max_element(radii.begin(), radii.end());
  const std::size_t capacity = insertion_capacity(geometry, d_max);
  if (capacity < radii.size()) refuse_overfill(geometry, radii.size(), d_max, capacity, where);
}

void insert_particles(ParticleBed& bed, const std::vector<double>& radii, double density, const Vec3& gravity,
                      Rng& rng, const std::string& where) {
  if (radii.empty()) return;
  const double d_max = 2.0 * *std::max_element(radii.begin(), radii.end());
  Lattice lattice = best_lattice(bed.geometry(), d_max);
  std::vector<Vec3>& sites = lattice.sites;
  const double jitter = 0.5 * lattice.gap * d_max;
  if (sites.size() < radii.size()) refuse_overfill(bed.geometry(), radii.size(), d_max, sites.size(), where);
  const RigidPose& pose = bed.pose();
  // Order sites by height against gravity, ties broken at random; random order without gravity.
  const double gn = norm(gravity);
  const Vec3 up = gn > 0 ? -gravity / gn : Vec3{};
  std::vector<double> key(sites.size());
  for (std::size_t s = 0; s < sites.size(); ++s) {
    const double tie = rng.uniform();
    key[s] = gn > 0 ? dot(up, pose.rotation * sites[s]) + 1e-9 * d_max * tie : tie;
  }
  std::vector<std::size_t> order(sites.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  // The chosen sites are then numbered in lattice order (rows, then layers of the cavity frame),
  // so that spheres close in space are close in memory: the contact loops then find a sphere's
  // neighbours in the cache.
  order.resize(radii.size());
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Vec3 &u = sites[a], &v = sites[b];
    return u.z != v.z ? u.z < v.z : (u.y != v.y ? u.y < v.y : u.x < v.x);
  });
  Particles& p = bed.particles();
  for (std::size_t i = 0; i < radii.size(); ++i) {
    // A random displacement inside a ball of radius `jitter` (rejection from the cube).
    Vec3 shift;
    do {
      shift = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    } while (norm2(shift) > 1.0);
    p.add(pose.to_global(sites[order[i]] + shift * jitter), radii[i], density);
  }
}

FillReport fill_cavity(ParticleBed& bed, const std::vector<double>& radii, double density, FillMethod method,
                       const SettleSettings& settings, Rng& rng, const std::string& where) {
  PourReport pour;
  auto last = std::chrono::steady_clock::now();
  auto due = [&] {  // at most one status line every 2 s
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last).count() < 2.0) return false;
    last = now;
    return true;
  };
  if (method == FillMethod::Poured) {
    std::function<void(std::size_t, std::size_t, double)> on_batch;
    if (settings.report)
      on_batch = [&](std::size_t placed, std::size_t batches, double t) {
        if (due())
          settings.report(fmt::format("{}: poured {} of {} spheres ({} batch(es), {:.3g} s simulated)", where, placed,
                                      radii.size(), batches, t));
      };
    pour = pour_particles(bed, radii, density, settings.dt, settings.time_limit, rng, where, on_batch);
  }
  else
    insert_particles(bed, radii, density, bed.gravity(), rng, where);
  SettleSettings s = settings;
  if (settings.report)
    s.report = [&](const std::string& line) {
      if (due()) settings.report(fmt::format("{}: {}", where, line));
    };
  FillReport r = settle(bed, s);
  r.method = method;
  r.batches = pour.batches;
  r.auxiliary_gravity = pour.auxiliary_gravity;
  r.settle_steps += pour.steps;
  r.settle_time += pour.time;
  return r;
}

FillReport settle(ParticleBed& bed, const SettleSettings& s) {
  FillReport r;
  const Particles& p = bed.particles();
  r.count = p.size();
  r.particle_mass = p.total_mass();
  bed.prepare(bed.pose(), s.dt);
  const double g = norm(bed.gravity());
  if (r.count == 0) return r;
  double mean_d = 0.0;
  for (double rad : p.radius) mean_d += 2.0 * rad;
  mean_d /= static_cast<double>(r.count);
  const double scale = r.particle_mass * std::max(g, 1e-12) * mean_d;  // N m g d
  const RigidPose pose = bed.pose();
  const auto check_every = static_cast<std::uint64_t>(std::max(1.0, 1e-3 / s.dt));  // each ms
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(s.time_limit / s.dt));
  // Settle: at least 10 ms of fall, then until the kinetic energy is negligible.
  const auto min_steps = g > 0 ? static_cast<std::uint64_t>(std::ceil(0.01 / s.dt)) : 0;
  std::uint64_t k = 0;
  bool settled = g == 0.0;
  while (!settled && k < max_steps) {
    bed.step(s.dt, pose);
    ++k;
    if (k >= min_steps && k % check_every == 0) {
      const EnergyState e = bed.energy_state();
      r.final_kinetic_ratio = (e.kinetic_translational + e.kinetic_rotational) / scale;
      settled = r.final_kinetic_ratio < s.kinetic_tolerance;
      if (s.report)
        s.report(fmt::format("settling, {:.3g} s of at most {:g} s simulated, kinetic energy {:.2g} N m g d (settled "
                             "below {:g})",
                             static_cast<double>(k) * s.dt, s.time_limit, r.final_kinetic_ratio, s.kinetic_tolerance));
    }
  }
  r.settled = settled;
  r.settle_steps = k;
  r.settle_time = static_cast<double>(k) * s.dt;
  r.max_overlap_ratio = bed.max_overlap_ratio();
  measure_bed(bed, r);
  return r;
}

std::string describe_planned_fill(const CavityGeometry& geometry, const std::vector<double>& radii, FillMethod method) {
  double solid = 0.0;
  for (double r : radii) solid += 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
  const double fraction = solid / geometry.volume();
  std::string s = fmt::format("{} fill, solid volume fraction {:.3f} of the cavity", fill_method_name(method), fraction);
  if (method == FillMethod::Poured && fraction > kPouredTypicalSolid)
    s += fmt::format(" (NOTE: above the {:.2f} a poured bed typically holds below its top in a small cavity; the run "
                     "refuses the fill if it does not fit)",
                     kPouredTypicalSolid);
  return s;
}

std::string describe_fill(const FillReport& f) {
  std::string s = fmt::format("  {} fill", fill_method_name(f.method));
  if (f.method == FillMethod::Poured)
    s += fmt::format(" ({} batch{}{})", f.batches, f.batches == 1 ? "" : "es",
                     f.auxiliary_gravity ? ", poured along the cavity's -z without gravity" : "");
  s += fmt::format(", settled bed: height {:.4g} m, packing fraction {:.3f} below its top, largest overlap {:.2e} R, "
                   "settling {:.3g} s{}\n",
                   f.bed_height, f.packing_fraction, f.max_overlap_ratio, f.settle_time,
                   f.settled ? "" : " (NOT settled within run.settle_time_limit)");
  if (f.order.interior_spheres > 0)
    s += fmt::format("  interior ({} spheres): packing fraction {:.3f}, {:.2f} bonds per sphere, order Q6 local {:.3f} "
                     "global {:.3f} (FCC 0.575; random about 0.4 local, near 0 global)",
                     f.order.interior_spheres, f.order.interior_packing_fraction, f.order.mean_bonds,
                     f.order.local_q6, f.order.global_q6);
  else
    s += "  interior: no sphere a diameter away from the walls and the bed top (no order statistics)";
  return s;
}

void measure_bed(const ParticleBed& bed, FillReport& r) {
  const Particles& p = bed.particles();
  const Vec3 g = bed.gravity();
  const double gn = norm(g);
  const CavityGeometry& geo = bed.geometry();
  const RigidPose& pose = bed.pose();
  if (p.size() == 0) return;
  double solid = 0.0;
  for (double rad : p.radius) solid += 4.0 / 3.0 * 3.14159265358979323846 * rad * rad * rad;
  std::vector<Vec3> local(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) local[i] = pose.to_local(p.position[i]);
  const Vec3 up_local = gn > 0 ? pose.rotation.transposed() * (-g / gn) : Vec3{};
  r.order = bed_packing_order(geo, local, p.radius, up_local);
  if (gn == 0.0) {
    r.bed_height = 0.0;
    r.packing_fraction = solid / geo.volume();
    return;
  }
  const double bottom = -geo.support(-up_local);
  double top = bottom;
  for (std::size_t i = 0; i < p.size(); ++i)
    top = std::max(top, dot(up_local, pose.to_local(p.position[i])) + p.radius[i]);
  r.bed_height = top - bottom;
  // Cavity volume below the bed top, by a regular sample of the cavity (64^3 cells).
  std::size_t inside = 0, below = 0;
  for_each_sample_point(geo, 64, [&](const Vec3& q) {
    ++inside;
    if (dot(up_local, q) <= top) ++below;
  });
  const double v_below = geo.volume() * static_cast<double>(below) / static_cast<double>(std::max<std::size_t>(inside, 1));
  r.packing_fraction = v_below > 0 ? solid / v_below : 0.0;
}

}  // namespace pdamp::dem
