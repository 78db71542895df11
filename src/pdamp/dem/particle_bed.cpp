#include "pdamp/dem/particle_bed.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "pdamp/core/error.hpp"

namespace pdamp::dem {

namespace {
// An array of Vec3 seen as 3n doubles (x0, y0, z0, x1, ...), for loops that treat every
// component alike.
static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_standard_layout_v<Vec3>);
double* flat(std::vector<Vec3>& a) { return reinterpret_cast<double*>(a.data()); }
}  // namespace

ParticleBed::ParticleBed(CavityGeometry geometry, const RigidPose& pose, BedContacts contacts, const Vec3& gravity)
    : geometry_(geometry), pose_(pose), contacts_(contacts), gravity_(gravity) {}

void ParticleBed::prepare(const RigidPose& pose, [[maybe_unused]] double dt) {
  pose_ = pose;
  const std::size_t n = particles_.size();
  derive_particle_constants();
  // Skin: a fifth of the smallest radius keeps rebuilds rare at typical speeds while the list
  // stays short (about 1.6 candidate pairs per contact in a settled bed).
  neighbours_.set_skin(0.2 * r_min_);
  neighbours_.rebuild(particles_.position, particles_.radius);
  // Wall-contact histories survive a re-preparation (a new drive point starting from the settled
  // bed keeps its wall friction state); they are created when the particle set changes size.
  if (wall_history_.size() != n * static_cast<std::size_t>(geometry_.face_count())) {
    wall_history_.assign(n * static_cast<std::size_t>(geometry_.face_count()), ContactHistory{});
    wall_touching_.assign(n, 0);
  }
  check_contained();
  start_forces(0.0);  // F_n is not known yet: v* = v
  near_wall_.assign(n, 1);  // not tested yet: the wall loop tests every sphere
  // The forces of the current state, evaluated with a step of zero: the histories are only turned
  // into the current tangent planes (not advanced) and no damping is booked, so preparing a bed
  // again (each new drive point from the settled bed) leaves its state as it was, but for a spring
  // that the forces seen now cap (its slip is booked). `dt` is not needed for that.
  contact_forces(0.0);
}

// r_min, whether all spheres are equal (then R*, m* shared), 1/m and 1/I.
void ParticleBed::derive_particle_constants() {
  const std::size_t n = particles_.size();
  r_min_ = n ? *std::min_element(particles_.radius.begin(), particles_.radius.end()) : 0.0;
  // Equal spheres (the usual bed): R*, m* shared by all pairs, computed once.
  const auto& r = particles_.radius;
  const auto& m = particles_.mass;
  equal_spheres_ = n > 0 && std::all_of(r.begin(), r.end(), [&](double ri) { return ri == r[0]; }) &&
                   std::all_of(m.begin(), m.end(), [&](double mi) { return mi == m[0]; });
  if (equal_spheres_) uniform_pairs_ = {r[0] * r[0] / (r[0] + r[0]), m[0] * m[0] / (m[0] + m[0]), r[0]};
  // 1/m and 1/I for the kicks (multiplications in the step instead of divisions).
  inverse_mass_.resize(n);
  inverse_inertia_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    inverse_mass_[i] = 1.0 / particles_.mass[i];
    inverse_inertia_[i] = 1.0 / particles_.inertia[i];
  }
}

// Inside the cavity (a non-finite position is not: it fails every comparison of contains()).
inline bool ParticleBed::inside(const Vec3& local) const { return geometry_.contains(local); }

// One central-difference step, in the order the physics happens (advance() does the kick, drift,
// predictor and the tests at the new positions).
void ParticleBed::step(double dt, const RigidPose& pose_next) {
  pose_ = pose_next;                          // walls at t_{n+1}, for the containment test
  const Advance a = advance(dt);              // v_{n+1/2}, x_{n+1}, v*, w*; containment, displacement
  if (a.lost < particles_.size()) throw lost_particle(a.lost);  // a lost sphere stops the run
  neighbours_.update(particles_.position, particles_.radius, a.moved);  // rebuild past skin/2
  contact_forces(dt);                         // F_{n+1}, wall load, ledger
  kick(0.5 * dt);                             // v_{n+1}, w_{n+1}
  ++steps_;
}

// Per sphere: the kick to v_{n+1/2} = v_n + F_n/m dt/2, the drift x_{n+1} = x_n + v_{n+1/2} dt,
// the predictor v* = v_{n+1/2} + F_n/m dt/2 (w, w* likewise), F and T reset to gravity for the
// contact loops (advance_motion); then the containment test at the pose of t_{n+1}, the
// neighbour list's displacement test and the near-wall marks (advance_tests).
ParticleBed::Advance ParticleBed::advance(double dt) {
  const std::size_t n = particles_.size();
  predicted_velocity_.resize(n);
  predicted_angular_velocity_.resize(n);
  near_wall_.resize(n);
  const bool predict = forces_valid_;  // else F_n is not known: v* = v_{n+1/2}
  forces_valid_ = true;
  const bool tracked = neighbours_.tracks(n);  // else the list is rebuilt anyway
  Advance a{n, !tracked};
  if (equal_spheres_)
    advance_motion<true>(dt, predict);
  else
    advance_motion<false>(dt, predict);
  const bool outside = tracked ? advance_tests<true>(a.moved) : advance_tests<false>(a.moved);
  if (outside)  // rare: find the first sphere outside, by the same test
    for (std::size_t i = 0; i < n && a.lost == n; ++i)
      if (!inside(pose_.rotation.transposed() * (particles_.position[i] - pose_.center))) a.lost = i;
  return a;
}

// The kinematics of advance(): kick, drift, predictor, forces reset to the weight. With equal
// spheres (kUniform) 1/m and 1/I are the same for all, and the arrays are run through as flat
// arrays of 3n doubles: every component takes the same arithmetic, so the loop vectorises with
// no shuffling of x, y, z between lanes.
template <bool kUniform>
void ParticleBed::advance_motion(double dt, bool predict) {
  Particles& p = particles_;
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  const double predict_scale = predict ? 1.0 : 0.0;
  Vec3* __restrict f = p.force.data();
  Vec3* __restrict t = p.torque.data();
  const double* __restrict mass = p.mass.data();
  const Vec3 g = gravity_;
  if constexpr (kUniform) {
    double* __restrict xf = flat(p.position);
    double* __restrict vf = flat(p.velocity);
    double* __restrict wf = flat(p.angular_velocity);
    double* __restrict ff = flat(p.force);
    double* __restrict tf = flat(p.torque);
    double* __restrict vpf = flat(predicted_velocity_);
    double* __restrict wpf = flat(predicted_angular_velocity_);
    const double hm = n ? h * inverse_mass_[0] : 0.0, hi = n ? h * inverse_inertia_[0] : 0.0;
    const double hm_p = hm * predict_scale, hi_p = hi * predict_scale;
    const std::size_t m = 3 * n;
#pragma GCC ivdep
    for (std::size_t q = 0; q < m; ++q) {
      const double fq = ff[q], tq = tf[q];
      const double vq = vf[q] + fq * hm, wq = wf[q] + tq * hi;
      vf[q] = vq;
      wf[q] = wq;
      xf[q] += vq * dt;
      vpf[q] = vq + fq * hm_p;
      wpf[q] = wq + tq * hi_p;
      tf[q] = 0.0;
    }
    const Vec3 weight = g * (n ? mass[0] : 0.0);
    for (std::size_t i = 0; i < n; ++i) f[i].x = weight.x, f[i].y = weight.y, f[i].z = weight.z;
  } else {
    Vec3* __restrict x = p.position.data();
    Vec3* __restrict v = p.velocity.data();
    Vec3* __restrict w = p.angular_velocity.data();
    Vec3* __restrict vp = predicted_velocity_.data();
    Vec3* __restrict wp = predicted_angular_velocity_.data();
    const double* __restrict inv_m = inverse_mass_.data();
    const double* __restrict inv_i = inverse_inertia_.data();
#pragma GCC ivdep  // the arrays are distinct (restrict on locals is not enough for GCC's alias test)
    for (std::size_t i = 0; i < n; ++i) {
      const double hm = h * inv_m[i], hi = h * inv_i[i];
      const Vec3 fi = f[i], ti = t[i];
      const Vec3 vi = v[i] + fi * hm;
      const Vec3 wi = w[i] + ti * hi;
      const Vec3 xi = x[i] + vi * dt;
      const Vec3 vpi = vi + fi * (hm * predict_scale), wpi = wi + ti * (hi * predict_scale);
      const Vec3 gi = g * mass[i];
      // Component stores (a whole-struct store is one statement the vectoriser does not split).
      v[i].x = vi.x, v[i].y = vi.y, v[i].z = vi.z;
      w[i].x = wi.x, w[i].y = wi.y, w[i].z = wi.z;
      x[i].x = xi.x, x[i].y = xi.y, x[i].z = xi.z;
      vp[i].x = vpi.x, vp[i].y = vpi.y, vp[i].z = vpi.z;
      wp[i].x = wpi.x, wp[i].y = wpi.y, wp[i].z = wpi.z;
      f[i].x = gi.x, f[i].y = gi.y, f[i].z = gi.z;
      t[i].x = 0.0, t[i].y = 0.0, t[i].z = 0.0;
    }
  }
}

// The tests of advance() at the new positions, free of branches on the sphere so that the loop
// vectorises: containment and displacement are or-ed over all spheres. Returns whether any sphere
// is outside the cavity; sets `moved` when one moved past the neighbour list's limit (kTrack);
// marks the spheres that may touch a wall (near_wall_) for the wall loop.
template <bool kTrack>
bool ParticleBed::advance_tests(bool& moved) {
  const Particles& p = particles_;
  const std::size_t n = p.size();
  const Vec3* __restrict x = p.position.data();
  const double* __restrict radius = p.radius.data();
  std::uint8_t* __restrict near_wall = near_wall_.data();
  const Vec3* __restrict reference = kTrack ? neighbours_.reference_positions() : nullptr;
  const double limit2 = neighbours_.displacement_limit2();
  const Mat3 to_local = pose_.rotation.transposed();
  const Vec3 center = pose_.center;
  const CavityGeometry geometry = geometry_;
  int outside = 0, too_far = 0;
#pragma GCC ivdep
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = x[i];
    const Vec3 local = to_local * (xi - center);
    outside |= !geometry.contains(local);
    near_wall[i] = !geometry.clear_of_faces(local, radius[i]);
    if constexpr (kTrack) too_far |= norm2(xi - reference[i]) > limit2;
  }
  moved = moved || too_far != 0;
  return outside != 0;
}

// v_{n+1} = v_{n+1/2} + F_{n+1}/m h, w likewise (vectorised; flat, as in advance_motion, for
// equal spheres).
void ParticleBed::kick(double h) {
  Particles& p = particles_;
  const std::size_t n = p.size();
  if (equal_spheres_) {
    double* __restrict vf = flat(p.velocity);
    double* __restrict wf = flat(p.angular_velocity);
    const double* __restrict ff = flat(p.force);
    const double* __restrict tf = flat(p.torque);
    const double hm = n ? h * inverse_mass_[0] : 0.0, hi = n ? h * inverse_inertia_[0] : 0.0;
#pragma GCC ivdep
    for (std::size_t q = 0; q < 3 * n; ++q) {
      vf[q] += ff[q] * hm;
      wf[q] += tf[q] * hi;
    }
    return;
  }
  Vec3* __restrict v = p.velocity.data();
  Vec3* __restrict w = p.angular_velocity.data();
  const Vec3* __restrict f = p.force.data();
  const Vec3* __restrict t = p.torque.data();
  const double* __restrict inv_m = inverse_mass_.data();
  const double* __restrict inv_i = inverse_inertia_.data();
#pragma GCC ivdep
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 vi = v[i] + f[i] * (h * inv_m[i]), wi = w[i] + t[i] * (h * inv_i[i]);
    v[i].x = vi.x, v[i].y = vi.y, v[i].z = vi.z;
    w[i].x = wi.x, w[i].y = wi.y, w[i].z = wi.z;
  }
}

SimulationError ParticleBed::lost_particle(std::size_t i) const {
  const Particles& p = particles_;
  const Vec3 local = pose_.to_local(p.position[i]);
  const Vec3 x = p.position[i];
  if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z) || !std::isfinite(pose_.center.x) ||
      !std::isfinite(pose_.center.y) || !std::isfinite(pose_.center.z))
    // Not a particle that flew out: the state overflowed (a force or acceleration beyond double
    // range), which only extreme inputs produce.
    return SimulationError(fmt::format(
        "particle {} of the cavity ({}) has a non-finite position at step {} (cavity centre ({:.6g}, {:.6g}, "
        "{:.6g}) m): the state overflowed; the inputs are outside what double precision can simulate (check "
        "this damper's density, diameter, Young's modulus, cavity centre and size, and the drive amplitude and "
        "frequency for extreme values)",
        i, geometry_.describe(), steps_, pose_.center.x, pose_.center.y, pose_.center.z));
  return SimulationError(fmt::format(
      "particle {} left its cavity ({}) at step {}: position ({:.6g}, {:.6g}, {:.6g}) m, cavity-local "
      "({:.6g}, {:.6g}, {:.6g}) m; the time step is probably too large for the impact speeds",
      i, geometry_.describe(), steps_, p.position[i].x, p.position[i].y, p.position[i].z, local.x, local.y, local.z));
}

void ParticleBed::check_contained() const {
  const Particles& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!inside(pose_.to_local(p.position[i]))) throw lost_particle(i);
}

// Predicted velocities v* = v + F/m h from the forces still held, then the forces reset to gravity.
void ParticleBed::start_forces(double h) {
  Particles& p = particles_;
  const std::size_t n = p.size();
  predicted_velocity_.resize(n);
  predicted_angular_velocity_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    predicted_velocity_[i] = p.velocity[i] + p.force[i] * (h / p.mass[i]);
    predicted_angular_velocity_[i] = p.angular_velocity[i] + p.torque[i] * (h / p.inertia[i]);
    p.force[i] = gravity_ * p.mass[i];
    p.torque[i] = {};
  }
  forces_valid_ = true;
}

// The velocities the contact forces see: v_{n+1/2} (the particles' own, before the second half
// kick) or the predicted v* (BedContacts::velocities). The ledger books with v* either way.
const Vec3* ParticleBed::contact_velocity() const {
  return contacts_.velocities == ContactVelocities::kHalfStep ? particles_.velocity.data()
                                                               : predicted_velocity_.data();
}
const Vec3* ParticleBed::contact_spin() const {
  return contacts_.velocities == ContactVelocities::kHalfStep ? particles_.angular_velocity.data()
                                                               : predicted_angular_velocity_.data();
}

void ParticleBed::contact_forces(double dt) {
  wall_load_ = {};
  elastic_energy_ = 0.0;
  contact_count_ = 0;
  max_overlap_ratio_ = 0.0;
  particle_contacts(dt);
  wall_contacts(dt);
}

void ParticleBed::particle_contacts(double dt) {
  // The scan without a branch on the distance test where more than a tenth of the listed pairs
  // touched at the last evaluation (pair_contacts.hpp, offer_slots); the same result either way.
  const bool dense = dense_pairs_;
  if (equal_spheres_)
    dense ? particle_contacts_pass<true, true>(dt) : particle_contacts_pass<true, false>(dt);
  else
    dense ? particle_contacts_pass<false, true>(dt) : particle_contacts_pass<false, false>(dt);
}

// The scan over the listed pairs (pair_contacts.hpp): every slot is offered to the batch, which
// keeps the touching ones and evaluates them whenever it is full. A slot's mark says whether its
// history is valid: set for a touching pair, cleared for one apart (its history is then never
// read, so it need not be cleared). kUniform: equal spheres, one contact distance for all pairs.
static_assert(NeighbourList::kMaxPairs < PairContactBatch::kMaxSlots);

template <bool kUniform, bool kBranchFree>
void ParticleBed::particle_contacts_pass(double dt) {
  const Particles& p = particles_;
  const std::uint32_t* partner = neighbours_.neighbours().data();
  std::uint8_t* mark = neighbours_.history_marks().data();
  const Vec3* x = p.position.data();
  const double* radius = p.radius.data();
  const PairSpheres spheres{x,
                            contact_velocity(),
                            contact_spin(),
                            predicted_velocity_.data(),
                            predicted_angular_velocity_.data(),
                            radius,
                            p.mass.data(),
                            partner,
                            neighbours_.histories().data(),
                            particles_.force.data(),
                            particles_.torque.data()};
  const ContactPairParams law = contacts_.particle_particle;
  ContactSums sums{ledger_.particle_particle, elastic_energy_, max_overlap_ratio_, contact_count_};
  PairContactBatch& batch = pair_batch_;
  const UniformPairs* uniform = kUniform ? &uniform_pairs_ : nullptr;
  batch.keep_spin_difference(law.rolling_friction > 0.0);
  const double r0 = uniform_pairs_.smaller_radius, reach2 = 4.0 * r0 * r0;  // (2 r)^2
  const std::uint32_t* row_start = neighbours_.row_offsets().data();  // a local: the mark stores could alias
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = x[i];
    const double ri = radius[i];
    const auto touching = [&](std::uint32_t slot) {
      const std::uint32_t j = partner[slot];
      const double sum_r = kUniform ? 0.0 : ri + radius[j];
      return norm2(x[j] - xi) < (kUniform ? reach2 : sum_r * sum_r);
    };
    const auto row = static_cast<std::uint32_t>(i);
    std::uint32_t k = row_start[i];
    const std::uint32_t end = row_start[i + 1];
    // More slots than the batch has room for: it is filled, evaluated and emptied (the scatter
    // keeps the listed order across batches).
    while (end - k > batch.room()) {
      const std::uint32_t stop = k + static_cast<std::uint32_t>(batch.room());
      batch.offer_slots<kBranchFree>(row, k, stop, mark, touching);
      k = stop;
      batch.flush(law, uniform, dt, spheres, sums);
    }
    batch.offer_slots<kBranchFree>(row, k, end, mark, touching);
  }
  batch.flush(law, uniform, dt, spheres, sums);
  dense_pairs_ = 10 * (sums.count - contact_count_) > neighbours_.pair_count();
  ledger_.particle_particle = sums.dissipation;
  elastic_energy_ = sums.elastic_energy;
  contact_count_ = sums.count;
  max_overlap_ratio_ = sums.max_overlap_ratio;
}

void ParticleBed::wall_contacts(double dt) {
  Particles& p = particles_;
  const ContactPairParams law = contacts_.particle_wall;
  const RigidPose pose = pose_;
  const CavityGeometry geometry = geometry_;
  const Mat3 to_local = pose.rotation.transposed();
  ContactSums sums{ledger_.particle_wall, elastic_energy_, max_overlap_ratio_, contact_count_};
  WallSums wall{wall_load_.force, wall_load_.moment, ledger_.wall_work};
  WallContactBatch& batch = wall_batch_;
  Vec3* force = p.force.data();
  Vec3* torque = p.torque.data();
  ContactHistory* history = wall_history_.data();
  const Vec3* velocity = contact_velocity();
  const Vec3* spin = contact_spin();
  batch.split_booking(velocity != predicted_velocity_.data());
  const int faces = geometry.face_count();
  const std::size_t n = p.size();
  const std::uint8_t* near = near_wall_.data();
  std::uint8_t* touching_faces = wall_touching_.data();
  for (std::size_t i = 0; i < n; ++i) {
    // wall_touching_[i] marks the faces whose history may be non-zero: only those and the faces
    // the sphere touches now are visited. A sphere away from the walls (most of them: advance()
    // found it clear of all faces, near_wall_[i] = 0) reads or writes no history; eight such
    // spheres in a row are passed over with one test.
    if (i % 8 == 0 && i + 8 <= n) {
      std::uint64_t a, b;
      std::memcpy(&a, near + i, 8);
      std::memcpy(&b, touching_faces + i, 8);
      if ((a | b) == 0) {
        i += 7;
        continue;
      }
    }
    std::uint8_t& touching = touching_faces[i];
    if ((touching | near[i]) == 0) continue;
    const Vec3 x = p.position[i];
    const Vec3 local = to_local * (x - pose.center);
    const double r = p.radius[i];
    for (unsigned todo = geometry.touched_faces(local, r) | touching; todo != 0; todo &= todo - 1) {
      const int face = std::countr_zero(todo);
      const WallTouch touch = geometry.touch(local, r, face);
      const auto bit = static_cast<std::uint8_t>(1u << face);
      const std::size_t slot = i * faces + face;
      if (touch.overlap <= 0.0) {  // a face left since the last step: its history is cleared
        history[slot] = ContactHistory{};
        touching = static_cast<std::uint8_t>(touching & ~bit);
        continue;
      }
      touching |= bit;
      batch.add(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(slot), touch.overlap,
                pose.rotation * touch.normal, r, p.mass[i], x - pose.center, velocity[i], spin[i],
                predicted_velocity_[i], predicted_angular_velocity_[i], history[slot].tangential_displacement);
      if (batch.full()) batch.flush(law, pose, dt, force, torque, history, sums, wall);
    }
  }
  batch.flush(law, pose, dt, force, torque, history, sums, wall);
  ledger_.particle_wall = sums.dissipation;
  wall_load_ = {wall.force, wall.moment};
  ledger_.wall_work = wall.wall_work;
  elastic_energy_ = sums.elastic_energy;
  contact_count_ = sums.count;
  max_overlap_ratio_ = sums.max_overlap_ratio;
}

EnergyState ParticleBed::energy_state() const {
  EnergyState e;
  const Particles& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.kinetic_translational += 0.5 * p.mass[i] * norm2(p.velocity[i]);
    e.kinetic_rotational += 0.5 * p.inertia[i] * norm2(p.angular_velocity[i]);
    e.gravitational -= p.mass[i] * dot(gravity_, p.position[i]);
  }
  e.elastic = elastic_energy_;
  return e;
}

}  // namespace pdamp::dem
