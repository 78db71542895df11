#pragma once
// Filling a cavity and letting the bed settle.
//
// Two fills (FillMethod): `Poured` (the default; pouring.hpp: batches of random sequential
// insertion, each settled under gravity: a random packing like a real poured damper) and
// `Lattice` (below: an ordered, slightly jittered FCC lattice; it stays ordered under shaking
// when there is friction, so it is kept for those who want that bed).
// Count:  N = round(fill * phi * V_cavity / <V_sphere>), phi the bulk packing fraction, or N given.
// Insertion: candidate sites on a face-centred-cubic lattice of nearest-neighbour spacing
//   a = d_max (1 + g), kept where a sphere of radius r_max + g d_max / 2 fits inside the cavity;
//   each chosen sphere is displaced randomly by at most g d_max / 2, so no two spheres and no
//   sphere and wall overlap. Of the gaps g in [0.02, 0.06] and lattice shifts by quarter cube
//   edges, the lattice with the most sites is used (in small cavities how the layers meet the
//   walls decides the capacity). The lowest N sites along gravity are taken (a random choice
//   without gravity). Away from the walls the lattice holds at most 0.74 / (1 + g)^3 (0.70 at
//   g = 0.02) of the volume; a fill that needs more sites than the cavity has is refused with the
//   largest count that fits.
// Settling: the bed then falls under gravity with the cavity at rest until its kinetic energy per
//   sphere is below tol * m g d (or the time limit, which is reported).
// Reported: count, bed height (highest sphere top above the lowest cavity point, along gravity),
//   bulk packing fraction (sphere volume over the cavity volume below that height), the packing
//   fraction and bond-orientational order Q6 of the bed's interior (packing_order.hpp: about 0.57
//   for FCC, 0.35-0.45 local and near 0 global for a random packing) and the largest overlap
//   relative to the radius.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pdamp/core/rng.hpp"
#include "pdamp/dem/packing_order.hpp"
#include "pdamp/dem/particle_bed.hpp"

namespace pdamp::dem {

inline constexpr double kInsertionGap = 0.06;     // largest gap tried
inline constexpr double kMinInsertionGap = 0.02;  // smallest gap tried

enum class FillMethod { Poured, Lattice };
const char* fill_method_name(FillMethod m);  // "poured", "lattice"

struct FillReport {
  FillMethod method = FillMethod::Poured;
  std::size_t batches = 0;          // poured: insertion rounds
  bool auxiliary_gravity = false;   // poured without gravity along the cavity's -z
  PackingOrder order;               // of the settled bed's interior
  std::size_t count = 0;
  double particle_mass = 0.0;       // kg, all spheres
  double bed_height = 0.0;          // m
  double packing_fraction = 0.0;
  double max_overlap_ratio = 0.0;   // largest delta / R after settling
  double settle_time = 0.0;         // simulated s
  std::uint64_t settle_steps = 0;
  bool settled = true;
  double final_kinetic_ratio = 0.0;  // KE per sphere / (m g d) at the end
};

// The most spheres of the largest diameter the insertion lattice can place in the cavity.
std::size_t insertion_capacity(const CavityGeometry& geometry, double d_max);
// Solid volume fraction of the cavity above which no poured (random) bed can hold the spheres:
// random close packing, 0.64, the densest a random packing of equal spheres reaches.
inline constexpr double kPouredSolidLimit = 0.64;
// Throws the InputError of an overfull cavity (as the fill would) without inserting: for the
// lattice, more spheres than its sites; poured, a solid volume above kPouredSolidLimit of the
// cavity (whether a poured bed below that limit fits is known only once it is poured).
void require_capacity(const CavityGeometry& geometry, const std::vector<double>& radii, FillMethod method,
                      const std::string& where);

// What `check` says of a fill before it is made: the method and the solid volume fraction of the
// cavity it asks for, with a note when a poured bed may not hold it (above kPouredTypicalSolid,
// about what poured beds of a few thousand spheres reach below their top in small cavities).
inline constexpr double kPouredTypicalSolid = 0.50;
std::string describe_planned_fill(const CavityGeometry& geometry, const std::vector<double>& radii, FillMethod method);

// Places spheres with the given radii (and one density) on the lattice in the bed's cavity at its
// current pose. Throws InputError when they do not fit; `where` names the configuration entry.
void insert_particles(ParticleBed& bed, const std::vector<double>& radii, double density, const Vec3& gravity,
                      Rng& rng, const std::string& where);

struct SettleSettings {
  double dt = 0.0;
  double time_limit = 2.0;
  double kinetic_tolerance = 1e-6;
  // Progress of a long fill: called with one status line (spheres poured, simulated time of the
  // settling and its kinetic energy) at most every 2 s of wall time; empty: silent.
  std::function<void(const std::string&)> report;
};

// Fills the (empty) bed's cavity with `method` and settles it: the one way the studies fill.
FillReport fill_cavity(ParticleBed& bed, const std::vector<double>& radii, double density, FillMethod method,
                       const SettleSettings& settings, Rng& rng, const std::string& where);

// Runs the bed with its cavity at rest until settled; fills in the report.
FillReport settle(ParticleBed& bed, const SettleSettings& settings);

// Two lines for the user: how the bed was filled, its height, packing fractions, order (Q6) and
// whether it settled.
std::string describe_fill(const FillReport& report);

// Bed height and packing fraction of the bed in its cavity, along gravity.
void measure_bed(const ParticleBed& bed, FillReport& report);

}  // namespace pdamp::dem
