#pragma once
// Sum of a short array in eight interleaved partial sums (lane l takes entries l, l + 8, ...),
// added up in a fixed order at the end: the loop vectorises (each lane adds in its own order,
// no reassociation is needed), and the same array always gives the same bits.
#include <cstddef>

namespace pdamp::dem {

inline double lane_sum(const double* __restrict x, std::size_t n) {
  constexpr std::size_t kLanes = 8;
  double lane[kLanes] = {};
  std::size_t c = 0;
  for (; c + kLanes <= n; c += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l) lane[l] += x[c + l];
  for (std::size_t l = 0; c < n; ++c, ++l) lane[l] += x[c];
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

}  // namespace pdamp::dem
