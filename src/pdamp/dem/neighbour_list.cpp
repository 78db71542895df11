#include "pdamp/dem/neighbour_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pdamp/core/error.hpp"

namespace pdamp::dem {

bool NeighbourList::update(const std::vector<Vec3>& x, const std::vector<double>& r) {
  bool moved = false;
  if (tracks(x.size()))
    for (std::size_t i = 0; i < x.size() && !moved; ++i) moved = moved_too_far(i, x[i]);
  return update(x, r, moved);
}

bool NeighbourList::update(const std::vector<Vec3>& x, const std::vector<double>& r, bool moved) {
  if (tracks(x.size()) && !moved) return false;
  rebuild(x, r);
  return true;
}

void NeighbourList::rebuild(const std::vector<Vec3>& x, const std::vector<double>& r) {
  const std::size_t n = x.size();
  ++builds_;
  valid_ = true;
  reference_ = x;
  new_offsets_.assign(n + 1, 0);
  new_neighbours_.clear();
  new_histories_.clear();
  new_marks_.clear();
  if (n == 0) {
    offsets_.swap(new_offsets_);
    neighbours_.clear();
    histories_.clear();
    marks_.clear();
    return;
  }
  // Cell grid over the bounding box.
  Vec3 lo = x[0], hi = x[0];
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], x[i][a]);
      hi[a] = std::max(hi[a], x[i][a]);
    }
    r_max = std::max(r_max, r[i]);
  }
  double cell = 2.0 * r_max + skin_;
  int dims[3];
  for (int a = 0; a < 3; ++a) {
    const double ext = hi[a] - lo[a];
    dims[a] = std::max(1, static_cast<int>(std::floor(ext / cell)) + 1);
  }
  // Keep the grid no larger than a few cells per particle (sparse beds).
  while (static_cast<double>(dims[0]) * dims[1] * dims[2] > 8.0 * static_cast<double>(n) + 64.0) {
    cell *= 1.5;
    for (int a = 0; a < 3; ++a) dims[a] = std::max(1, static_cast<int>(std::floor((hi[a] - lo[a]) / cell)) + 1);
  }
  const std::size_t ncell = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  // Each sphere's cell, once (coordinates and flat index x + X (y + Y z)).
  sphere_cells_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::min(dims[a] - 1, static_cast<int>((x[i][a] - lo[a]) / cell));
    sphere_cells_[i] = {c[0], c[1], c[2]};
  }
  const auto flat_cell = [&](int cx, int cy, int cz) {
    return (static_cast<std::size_t>(cz) * dims[1] + cy) * dims[0] + cx;
  };
  cell_start_.assign(ncell + 1, 0);
  cell_items_.resize(n);
  std::vector<std::uint32_t>& start = cell_start_;
  for (std::size_t i = 0; i < n; ++i) {
    const CellCoord& c = sphere_cells_[i];
    ++start[flat_cell(c.x, c.y, c.z) + 1];
  }
  for (std::size_t k = 0; k < ncell; ++k) start[k + 1] += start[k];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const CellCoord& c = sphere_cells_[i];
      cell_items_[fill[flat_cell(c.x, c.y, c.z)]++] = static_cast<std::uint32_t>(i);
    }
  }
  // Rows: neighbours j > i within the cut-off, sorted; history merged from the old rows. The
  // three cells x-1, x, x+1 of a line of the stencil are adjacent in the flat numbering, so their
  // items are one contiguous range: nine ranges per sphere, scanned without a branch on the tests
  // (a candidate is written at the end of the row, which advances only when it is kept).
  std::vector<std::uint32_t>& row = row_;
  for (std::size_t i = 0; i < n; ++i) {
    const CellCoord c = sphere_cells_[i];
    const int x0 = std::max(c.x - 1, 0), x1 = std::min(c.x + 1, dims[0] - 1);
    const int y0 = std::max(c.y - 1, 0), y1 = std::min(c.y + 1, dims[1] - 1);
    const int z0 = std::max(c.z - 1, 0), z1 = std::min(c.z + 1, dims[2] - 1);
    std::size_t candidates = 0;
    for (int cz = z0; cz <= z1; ++cz)
      for (int cy = y0; cy <= y1; ++cy) candidates += start[flat_cell(x1, cy, cz) + 1] - start[flat_cell(x0, cy, cz)];
    if (row.size() < candidates) row.resize(candidates);
    const Vec3 xi = x[i];
    const double ri_skin = r[i] + skin_;
    const auto self = static_cast<std::uint32_t>(i);
    std::size_t kept = 0;
    for (int cz = z0; cz <= z1; ++cz)
      for (int cy = y0; cy <= y1; ++cy) {
        const std::uint32_t* last = cell_items_.data() + start[flat_cell(x1, cy, cz) + 1];
        for (const std::uint32_t* q = cell_items_.data() + start[flat_cell(x0, cy, cz)]; q < last; ++q) {
          const std::uint32_t j = *q;
          const double cut = ri_skin + r[j];
          row[kept] = j;
          kept += (j > self) & (norm2(x[j] - xi) < cut * cut);
        }
      }
    std::sort(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(kept));
    // Merge the history of pairs that were listed before.
    std::uint32_t old = i < rows() ? offsets_[i] : 0;
    const std::uint32_t old_end = i < rows() ? offsets_[i + 1] : 0;
    for (std::size_t q = 0; q < kept; ++q) {
      const std::uint32_t j = row[q];
      while (old < old_end && neighbours_[old] < j) ++old;
      const bool listed_before = old < old_end && neighbours_[old] == j;
      new_neighbours_.push_back(j);
      const bool valid = listed_before && marks_[old] != 0;
      new_histories_.push_back(valid ? histories_[old] : ContactHistory{});
      new_marks_.push_back(valid ? std::uint8_t{1} : std::uint8_t{0});
    }
    if (new_neighbours_.size() > kMaxPairs)
      throw SimulationError(fmt::format("neighbour list: more than {} listed pairs (the bed is too large)", kMaxPairs));
    new_offsets_[i + 1] = static_cast<std::uint32_t>(new_neighbours_.size());
  }
  offsets_.swap(new_offsets_);
  neighbours_.swap(new_neighbours_);
  histories_.swap(new_histories_);
  marks_.swap(new_marks_);
}

void NeighbourList::export_state(StateWriter& w) const {
  w.tag("neighbour list");
  w.f64(skin_);
  w.flag(valid_);
  w.u64(builds_);
  w.vec3s(reference_);
  w.u32s(offsets_);
  w.u32s(neighbours_);
  w.u64(histories_.size());
  for (const ContactHistory& h : histories_) w.vec3(h.tangential_displacement);
  w.bytes(marks_);
}

void NeighbourList::import_state(StateReader& r) {
  r.tag("neighbour list");
  skin_ = r.f64();
  valid_ = r.flag();
  builds_ = r.u64();
  reference_ = r.vec3s();
  offsets_ = r.u32s();
  neighbours_ = r.u32s();
  r.count(neighbours_.size(), "neighbour histories");
  histories_.resize(neighbours_.size());
  for (ContactHistory& h : histories_) h.tangential_displacement = r.vec3();
  marks_ = r.bytes();
  const bool rows_ok = offsets_.empty() ? neighbours_.empty()
                                        : offsets_.front() == 0 && offsets_.back() == neighbours_.size() &&
                                              std::is_sorted(offsets_.begin(), offsets_.end());
  if (!rows_ok || marks_.size() != neighbours_.size() || (!offsets_.empty() && reference_.size() + 1 != offsets_.size()))
    throw Error("state: neighbour list rows inconsistent");
  for (std::uint32_t j : neighbours_)
    if (j >= rows()) throw Error("state: neighbour list names a sphere out of range");
}

}  // namespace pdamp::dem
