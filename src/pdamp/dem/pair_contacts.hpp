#pragma once
// Sphere-sphere contacts evaluated in batches, so that the contact law runs in SIMD lanes.
//
// The bed's pair loop is split in three passes over at most kCapacity contacts at a time:
//   1. gather (the caller): the distance test of every listed pair; a touching pair's
//      separation d = x_j - x_i, radii, masses, velocities and history are copied into the
//      batch, one array per quantity (structure of arrays);
//   2. law (flush): for every contact in the batch, the same arithmetic in every lane
//        dist = |d|, n = d / dist, delta = r_i + r_j - dist, arms a_i = r_i - delta/2, a_j = r_j - delta/2,
//        v_rel = v_i - v_j + (w_i a_i + w_j a_j) x n,  w_rel = w_i - w_j (equal spheres: equal
//        arms, (w_i + w_j) a x n, and w_rel only with rolling resistance),
//        R* = r_i r_j / (r_i + r_j),  m* = m_i m_j / (m_i + m_j)  (shared when all spheres are equal),
//        the Hertz-Mindlin response (contact_law.hpp), F on i = -F_n n + F_t,
//        T_i = a_i n x F_t + T_r,  T_j = a_j n x F_t - T_r;
//      then the ledger sums over the batch (dissipated power by mechanism times dt, stored energy,
//      largest delta / min(r_i, r_j)), in eight interleaved partial sums added in a fixed order;
//   3. scatter (flush): F and T added to both spheres and the histories written back, in the
//      order the pairs were gathered, so that a serial run is bitwise repeatable.
// A batch of 128 contacts (about 30 kB) stays in the L1 cache between the passes.
// Units: SI.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pdamp/core/vec3.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/energy_ledger.hpp"

namespace pdamp::dem {

// What a pass over contacts adds to the bed's step records.
struct ContactSums {
  Dissipation dissipation;      // J
  double elastic_energy = 0.0;  // J
  double max_overlap_ratio = 0.0;
  std::size_t count = 0;
};

// R*, m* and min(r_i, r_j) of every pair when all spheres are equal (the usual bed).
struct UniformPairs {
  double radius = 0.0;          // R* = r / 2
  double mass = 0.0;            // m* = m / 2
  double smaller_radius = 0.0;  // r
};

class PairContactBatch {
 public:
  static constexpr std::size_t kCapacity = 128;

  PairContactBatch() : storage_(kFieldCount * kCapacity) {}

  bool full() const { return size_ == kCapacity; }
  // Whether the law needs w_i - w_j (rolling resistance): set before queuing contacts.
  void keep_spin_difference(bool keep) { keep_spin_difference_ = keep; }

  // Queues the touching pair (i, j) held in slot `slot` of the neighbour list. With kUniform
  // (all spheres equal, flushed with their UniformPairs) radii and masses are not stored.
  template <bool kUniform = false>
  void add(std::uint32_t i, std::uint32_t j, std::uint32_t slot, const Vec3& separation, double radius_i,
           double radius_j, double mass_i, double mass_j, const Vec3& velocity_difference, const Vec3& spin_i,
           const Vec3& spin_j, const Vec3& history) {
    const std::size_t c = size_++;
    pair_i_[c] = i;
    pair_j_[c] = j;
    slot_[c] = slot;
    const auto set = [&](Field f, double value) { storage_[f * kCapacity + c] = value; };
    set(kDx, separation.x), set(kDy, separation.y), set(kDz, separation.z);
    if constexpr (!kUniform) set(kRi, radius_i), set(kRj, radius_j), set(kMi, mass_i), set(kMj, mass_j);
    set(kVx, velocity_difference.x), set(kVy, velocity_difference.y), set(kVz, velocity_difference.z);
    if constexpr (kUniform) {  // equal arms: only w_i + w_j enters v_rel, w_i - w_j only rolling
      set(kWix, spin_i.x + spin_j.x), set(kWiy, spin_i.y + spin_j.y), set(kWiz, spin_i.z + spin_j.z);
      if (keep_spin_difference_)
        set(kWjx, spin_i.x - spin_j.x), set(kWjy, spin_i.y - spin_j.y), set(kWjz, spin_i.z - spin_j.z);
    } else {
      set(kWix, spin_i.x), set(kWiy, spin_i.y), set(kWiz, spin_i.z);
      set(kWjx, spin_j.x), set(kWjy, spin_j.y), set(kWjz, spin_j.z);
    }
    set(kHx, history.x), set(kHy, history.y), set(kHz, history.z);
  }

  // Evaluates the queued contacts, adds their forces and torques to the spheres, writes their
  // histories back into `histories` (indexed by slot), adds to `sums`, and empties the batch.
  // `uniform`: the shared pair values when all spheres are equal, else null.
  void flush(const ContactPairParams& law, const UniformPairs* uniform, double dt, Vec3* force, Vec3* torque,
             ContactHistory* histories, ContactSums& sums);

 private:
  template <bool kUniform>
  void law_pass(const ContactPairParams& law, const UniformPairs& uniform, double dt);

  // Inputs (gathered), then outputs (written by the law, read by the scatter).
  enum Field : int {
    kDx, kDy, kDz, kRi, kRj, kMi, kMj, kVx, kVy, kVz, kWix, kWiy, kWiz, kWjx, kWjy, kWjz, kHx, kHy, kHz,
    kFx, kFy, kFz, kTix, kTiy, kTiz, kTjx, kTjy, kTjz,
    kNormalPower, kTangentialPower, kRollingPower, kSlip, kElastic, kOverlapRatio, kFieldCount
  };
  std::vector<double> storage_;  // field f of contact c at f * kCapacity + c
  std::uint32_t pair_i_[kCapacity], pair_j_[kCapacity], slot_[kCapacity];
  std::size_t size_ = 0;
  bool keep_spin_difference_ = true;
};

}  // namespace pdamp::dem
