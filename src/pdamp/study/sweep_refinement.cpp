#include "pdamp/study/sweep_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "pdamp/study/frf_metrics.hpp"

namespace pdamp::study {

RefineRound plan_refinement_round(std::span<const double> frequencies, std::span<const double> amplitudes,
                                  double tolerance) {
  RefineRound round;
  const std::size_t n = std::min(frequencies.size(), amplitudes.size());
  if (n < 2) return round;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return frequencies[x] < frequencies[y]; });
  std::vector<double> f, a;
  for (std::size_t i : order) {
    f.push_back(frequencies[i]);
    a.push_back(amplitudes[i]);
  }
  std::size_t k = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (a[i] > a[k]) k = i;
  const PeakMetrics m = peak_metrics(f, a);
  const double fr = m.frequency, step = tolerance * fr;
  const bool amplitude_open = m.amplitude - a[k] > tolerance * m.amplitude;
  auto propose = [&](std::size_t slot, std::size_t lo) {
    const double mid = 0.5 * (f[lo] + f[lo + 1]);
    if (!(mid > f[lo] && mid < f[lo + 1])) return;  // no double between them
    for (std::size_t s = 0; s < slot; ++s)
      if (round[s] && *round[s] == mid) return;
    round[slot] = mid;
  };
  // Either side of the highest sample.
  if (k > 0) {
    const double w = f[k] - f[k - 1];
    if (w > step || (amplitude_open && m.frequency < f[k] && w > step / 8)) propose(0, k - 1);
  }
  if (k + 1 < n) {
    const double w = f[k + 1] - f[k];
    if (w > step || (amplitude_open && m.frequency > f[k] && w > step / 8)) propose(1, k);
  }
  // The intervals holding the half-power crossings.
  const double level = m.amplitude / std::sqrt(2.0);
  for (std::size_t i = k; i-- > 0;)
    if (a[i] <= level) {
      if (f[i + 1] - f[i] > 2 * step) propose(2, i);
      break;
    }
  for (std::size_t i = k + 1; i < n; ++i)
    if (a[i] <= level) {
      if (f[i] - f[i - 1] > 2 * step) propose(3, i - 1);
      break;
    }
  return round;
}

bool refinement_resolved(std::span<const double> frequencies, std::span<const double> amplitudes, double tolerance) {
  const RefineRound r = plan_refinement_round(frequencies, amplitudes, tolerance);
  return std::none_of(r.begin(), r.end(), [](const std::optional<double>& s) { return s.has_value(); });
}

}  // namespace pdamp::study
