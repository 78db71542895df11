#pragma once
// Verlet neighbour list built from a cell grid, with contact history that survives rebuilds.
//
// A pair (i, j), i < j, is listed when |x_i - x_j| < r_i + r_j + s (s = skin). The list stays
// valid while no particle has moved more than s/2 since the last build: two particles that
// were further apart than r_i + r_j + s cannot then be touching. The build bins particles into
// cubic cells of edge >= 2 r_max + s and looks only in the 27 surrounding cells, so its cost is
// linear in the particle count. Pairs are stored in compressed rows (for each i, its j > i in
// increasing order); a rebuild merges the old rows into the new ones so each pair keeps its
// ContactHistory for as long as it stays listed.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pdamp/core/state_bytes.hpp"
#include "pdamp/core/vec3.hpp"
#include "pdamp/dem/contact_law.hpp"

namespace pdamp::dem {

class NeighbourList {
 public:
  // Slots are numbered in 31 bits (the contact batches pack a slot and a flag in one word).
  static constexpr std::size_t kMaxPairs = (std::size_t{1} << 31) - 1;

  explicit NeighbourList(double skin = 0.0) : skin_(skin) {}

  double skin() const { return skin_; }
  void set_skin(double skin) { skin_ = skin; valid_ = false; }

  // Rebuilds when needed (first call, or a particle moved more than skin/2); true if rebuilt.
  bool update(const std::vector<Vec3>& position, const std::vector<double>& radius);
  // The same for a caller that tests the displacements in its own pass over the particles:
  // while tracks(n), moved_too_far(i, x) is the test of particle i at x, and `moved` is whether
  // any particle failed it; without tracks(n) the list is rebuilt whatever `moved` says.
  bool tracks(std::size_t n) const { return valid_ && reference_.size() == n; }
  bool moved_too_far(std::size_t i, const Vec3& x) const { return norm2(x - reference_[i]) > displacement_limit2(); }
  double displacement_limit2() const { return 0.25 * skin_ * skin_; }  // (s/2)^2
  const Vec3* reference_positions() const { return reference_.data(); }  // at the last build
  bool update(const std::vector<Vec3>& position, const std::vector<double>& radius, bool moved);
  void rebuild(const std::vector<Vec3>& position, const std::vector<double>& radius);

  // Row i: entries [row_begin(i), row_begin(i+1)) of neighbour() and history().
  std::uint32_t row_begin(std::size_t i) const { return offsets_[i]; }
  std::size_t rows() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  const std::vector<std::uint32_t>& row_offsets() const { return offsets_; }  // rows() + 1 entries
  const std::vector<std::uint32_t>& neighbours() const { return neighbours_; }
  std::vector<ContactHistory>& histories() { return histories_; }
  const std::vector<ContactHistory>& histories() const { return histories_; }
  // Per slot, 1 when its history belongs to the pair (it touched at the last evaluation); a slot
  // marked 0 has zero history, whatever histories() holds there. Kept across rebuilds.
  std::vector<std::uint8_t>& history_marks() { return marks_; }
  std::size_t pair_count() const { return neighbours_.size(); }
  std::uint64_t build_count() const { return builds_; }

  // The list as it stands (skin, reference positions, rows, histories, marks, build count), for a
  // checkpoint: the listed pairs and their order decide how the contact batches group their sums,
  // so a continued run needs the very list, not a rebuild. Import throws pdamp::Error on a state
  // of another layout.
  void export_state(StateWriter& w) const;
  void import_state(StateReader& r);

 private:
  double skin_;
  bool valid_ = false;
  std::uint64_t builds_ = 0;
  std::vector<Vec3> reference_;  // positions at the last build
  std::vector<std::uint32_t> offsets_, neighbours_;
  std::vector<ContactHistory> histories_;
  std::vector<std::uint8_t> marks_;
  // Scratch, kept to avoid allocation per build.
  struct CellCoord {
    int x, y, z;
  };
  std::vector<CellCoord> sphere_cells_;
  std::vector<std::uint32_t> cell_start_, cell_items_, row_, new_offsets_, new_neighbours_;
  std::vector<ContactHistory> new_histories_;
  std::vector<std::uint8_t> new_marks_;
};

}  // namespace pdamp::dem
