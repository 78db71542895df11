#pragma once
// Adaptive refinement of a stepped-sine sweep: where to add points so that the peak of the
// sampled response |X(f)| (first response point, displacement) and its half-power points are
// resolved, from the points measured so far.
//
// With the samples sorted by frequency, k the highest, f_r and X_r the peak interpolated by
// peak_metrics (frf_metrics.hpp) and tau the tolerance, a round proposes up to four frequencies:
//   slot 0, 1: the midpoints of (f_{k-1}, f_k) and (f_k, f_{k+1}), each when that interval is wider
//              than tau f_r (the peak frequency is then known to within tau f_r from the samples
//              alone), or when X_r exceeds X_k by more than tau X_r (the parabola still moves the
//              amplitude by more than the tolerance) and the interpolated peak lies in that
//              interval, down to intervals of tau f_r / 8;
//   slot 2, 3: the midpoints of the intervals that hold the low and the high half-power crossing
//              (|X| = X_r / sqrt 2, found as in peak_metrics), each when wider than 2 tau f_r.
// A slot whose frequency another slot of the round already takes is not needed. The plan is a
// pure function of the samples (their frequencies and amplitudes as exact bits, in any order):
// a resumed, sharded or remote run plans exactly the same frequencies. The curve is resolved
// when a round needs no slot; every later round then needs none either.
#include <array>
#include <cstddef>
#include <optional>
#include <span>

namespace pdamp::study {

inline constexpr std::size_t kRefineRoundPoints = 4;

using RefineRound = std::array<std::optional<double>, kRefineRoundPoints>;

RefineRound plan_refinement_round(std::span<const double> frequencies, std::span<const double> amplitudes,
                                  double tolerance);

// No slot is needed: the peak and the half-power points are resolved to `tolerance`.
bool refinement_resolved(std::span<const double> frequencies, std::span<const double> amplitudes, double tolerance);

}  // namespace pdamp::study
