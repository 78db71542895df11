#pragma once
// A poured fill: spheres rained into the cavity in batches and settled under gravity, the way a
// real damper is filled, so that the bed is a random packing (a lattice fill stays ordered under
// shaking when there is friction, and dissipates tens of per cent more than a random bed).
//
// Each batch:
//   1. random sequential insertion into the free volume: candidate centres uniform in the
//      cavity's bounding box, kept where the sphere fits the cavity with a clearance
//      c = kPourClearance d_max to every wall and every sphere already there, and where its centre
//      is above h_top - d_max (h_top: the highest sphere top of the bed so far, along -g; the
//      pockets of the bed's surface are open to it). A sphere is given up to kPourAttempts such
//      candidates; the batch ends at the first sphere that finds no place (random sequential
//      insertion jams near a solid fraction of 0.38, so each batch is a loose random cloud);
//   2. the batch falls from rest and the bed is stepped, with the cavity at rest and the case's
//      contact laws, for at least the free-fall time over the cavity's height along gravity and
//      until its kinetic energy per sphere is below kPourBatchTolerance m g d (or the settling
//      time limit).
//   Stiff materials are poured soft: the batches see the contact laws with E* and G* scaled by
//   s = min(1, kPourModulus / E*_pp) (restitution and friction unchanged: the damping ratio does
//   not depend on the stiffness) and step with dt s^(-2/5) (the Hertz contact time scales as
//   E*^(-2/5), the Rayleigh step as E^(-1/2), so the scaled step keeps both margins). Where the
//   spheres come to rest is set by gravity, friction, restitution and geometry; the stiffness
//   only sets the overlaps, below 1e-2 R at kPourModulus under a bed's own weight. The caller's
//   spheres are then relaxed to the overlaps of the real laws by a "quick-min" descent
//   (relax_to_rest, kRelaxSteps steps: the walls at rest, every sphere stopped whenever the forces
//   do negative work on the bed), which removes the elastic energy the stiffer springs would find
//   in the soft overlaps (at s = 1e-3 about ten times m g d per contact) without a bounce; the
//   caller's final settling does the rest.
// Batches repeat until every sphere is in. When a batch can place no sphere in the settled bed,
// the spheres do not fit as a poured bed: the fill is refused with the count that did fit.
// Without gravity (zero-g dampers) the spheres are placed by random sequential insertion in the
// whole cavity when that fits them all; otherwise they are poured under an auxiliary gravity of
// 9.81 m/s^2 along the cavity's local -z axis and left at rest where they settled.
// The spheres are then numbered cell by cell (layers, rows of the cavity frame) so that spheres
// close in space are close in memory, which the contact loops rely on for speed.
// Randomness comes only from `rng` (serial, repeatable for a seed). Units: SI.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "pdamp/core/rng.hpp"
#include "pdamp/dem/particle_bed.hpp"

namespace pdamp::dem {

inline constexpr double kPourClearance = 0.02;       // of d_max, between new spheres and anything
inline constexpr int kPourAttempts = 400;             // candidates in the open region per sphere
inline constexpr double kPourBatchTolerance = 1e-3;   // kinetic energy per sphere / (m g d)
inline constexpr double kAuxiliaryGravity = 9.81;     // m/s^2, zero-g beds that need pouring
inline constexpr double kPourModulus = 1.2e8;         // Pa, largest E*_pp the batches are stepped with

struct PourReport {
  std::size_t batches = 0;          // insertion rounds
  bool auxiliary_gravity = false;   // zero-g bed poured along the cavity's -z
  std::uint64_t steps = 0;          // steps of the batch settling
  double time = 0.0;                // s, simulated by them
};

// Places spheres with the given radii (one density) in the (empty) bed's cavity at its current
// pose by pouring, stepping the bed with step `dt` and at most `time_limit` of simulated time per
// batch. Throws InputError when they do not fit; `where` names the configuration entry.
inline constexpr int kRelaxSteps = 2000;

// Quick-min relaxation to the static equilibrium: `steps` steps with the cavity at rest; all
// velocities and spins are set to zero after every step in which sum F.v + T.w < 0.
void relax_to_rest(ParticleBed& bed, double dt, int steps);

// `on_batch(placed, batches, simulated_time)` is called after every batch (progress; may be empty).
PourReport pour_particles(ParticleBed& bed, const std::vector<double>& radii, double density, double dt,
                          double time_limit, Rng& rng, const std::string& where,
                          const std::function<void(std::size_t, std::size_t, double)>& on_batch = {});

}  // namespace pdamp::dem
