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
  auto cell_of = [&](const Vec3& p, int c[3]) {
    for (int a = 0; a < 3; ++a) c[a] = std::min(dims[a] - 1, static_cast<int>((p[a] - lo[a]) / cell));
  };
  cell_start_.assign(ncell + 1, 0);
  cell_items_.resize(n);
  std::vector<std::uint32_t>& start = cell_start_;
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    cell_of(x[i], c);
    ++start[(static_cast<std::size_t>(c[2]) * dims[1] + c[1]) * dims[0] + c[0] + 1];
  }
  for (std::size_t k = 0; k < ncell; ++k) start[k + 1] += start[k];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      int c[3];
      cell_of(x[i], c);
      cell_items_[fill[(static_cast<std::size_t>(c[2]) * dims[1] + c[1]) * dims[0] + c[0]]++] =
          static_cast<std::uint32_t>(i);
    }
  }
  // Rows: neighbours j > i within the cut-off, sorted; history merged from the old rows.
  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    int c[3];
    cell_of(x[i], c);
    for (int dz = -1; dz <= 1; ++dz) {
      const int cz = c[2] + dz;
      if (cz < 0 || cz >= dims[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int cy = c[1] + dy;
        if (cy < 0 || cy >= dims[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = c[0] + dx;
          if (cx < 0 || cx >= dims[0]) continue;
          const std::size_t k = (static_cast<std::size_t>(cz) * dims[1] + cy) * dims[0] + cx;
          // A cell's items are in increasing order (filled by index): only those after i.
          const std::uint32_t* first = cell_items_.data() + start[k];
          const std::uint32_t* last = cell_items_.data() + start[k + 1];
          for (const std::uint32_t* q = std::upper_bound(first, last, static_cast<std::uint32_t>(i)); q < last; ++q) {
            const std::uint32_t j = *q;
            const double cut = r[i] + r[j] + skin_;
            if (norm2(x[j] - x[i]) < cut * cut) row.push_back(j);
          }
        }
      }
    }
    std::sort(row.begin(), row.end());
    // Merge the history of pairs that were listed before.
    std::uint32_t old = i < rows() ? offsets_[i] : 0;
    const std::uint32_t old_end = i < rows() ? offsets_[i + 1] : 0;
    for (std::uint32_t j : row) {
      while (old < old_end && neighbours_[old] < j) ++old;
      const bool kept = old < old_end && neighbours_[old] == j;
      new_neighbours_.push_back(j);
      const bool valid = kept && marks_[old] != 0;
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

}  // namespace pdamp::dem
