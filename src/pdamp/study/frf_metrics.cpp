#include "pdamp/study/frf_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdamp::study {

std::size_t highest_sample_index(std::span<const double> a) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < a.size(); ++i)
    if (a[i] > a[k]) k = i;
  return k;
}

PeakMetrics highest_sample(std::span<const double> f, std::span<const double> a) {
  PeakMetrics m;
  m.damping_ratio = std::numeric_limits<double>::quiet_NaN();
  if (f.empty()) return m;
  const std::size_t k = highest_sample_index(a);
  m.frequency = f[k];
  m.amplitude = a[k];
  m.interior = k > 0 && k + 1 < a.size();
  return m;
}

PeakMetrics peak_metrics(const std::vector<double>& f, const std::vector<double>& a) {
  PeakMetrics m = highest_sample(f, a);
  if (f.empty()) return m;
  const std::size_t k = highest_sample_index(a);
  if (m.interior) {
    // Parabola through (f_{k-1}, a_{k-1}), (f_k, a_k), (f_{k+1}, a_{k+1}).
    const double x0 = f[k - 1], x1 = f[k], x2 = f[k + 1], y0 = a[k - 1], y1 = a[k], y2 = a[k + 1];
    const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    const double A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    const double B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    const double C = (x1 * x2 * (x1 - x2) * y0 + x2 * x0 * (x2 - x0) * y1 + x0 * x1 * (x0 - x1) * y2) / d;
    if (A < 0) {
      const double xv = -B / (2 * A);
      if (xv > x0 && xv < x2) {
        m.frequency = xv;
        m.amplitude = std::max(y1, A * xv * xv + B * xv + C);
      }
    }
  }
  const double level = m.amplitude / std::sqrt(2.0);
  bool low = false, high = false;
  for (std::size_t i = k; i-- > 0;) {
    if (a[i] <= level) {
      m.half_power_low = f[i] + (level - a[i]) * (f[i + 1] - f[i]) / (a[i + 1] - a[i]);
      low = true;
      break;
    }
  }
  for (std::size_t i = k + 1; i < a.size(); ++i) {
    if (a[i] <= level) {
      m.half_power_high = f[i - 1] + (a[i - 1] - level) * (f[i] - f[i - 1]) / (a[i - 1] - a[i]);
      high = true;
      break;
    }
  }
  m.resolved = low && high;
  if (m.resolved) m.damping_ratio = (m.half_power_high - m.half_power_low) / (2.0 * m.frequency);
  return m;
}

namespace {

constexpr double kRelativeWidth = 1e-12;

// Golden-section search for the maximum of g on [a, b] (g unimodal there).
double golden_maximum(const std::function<double(double)>& g, double a, double b) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - r * (b - a), x2 = a + r * (b - a), g1 = g(x1), g2 = g(x2);
  // At most 400 steps (each shrinks the bracket by 0.618: 400 span any two doubles): the width test
  // alone never ends for brackets near zero, where kRelativeWidth times the bound underflows.
  for (int it = 0; it < 400 && b - a > kRelativeWidth * std::max(std::abs(a), std::abs(b)); ++it) {
    if (g1 < g2) {
      a = x1, x1 = x2, g1 = g2, x2 = a + r * (b - a), g2 = g(x2);
    } else {
      b = x2, x2 = x1, g2 = g1, x1 = b - r * (b - a), g1 = g(x1);
    }
  }
  return 0.5 * (a + b);
}

// Bisection for g(x) = level between `inside` (g > level) and `outside` (g <= level).
double bisect_level(const std::function<double(double)>& g, double level, double inside, double outside) {
  // At most 2100 halvings (the bracket spans at most the doubles' 2098 binary orders), as above.
  for (int it = 0;
       it < 2100 && std::abs(outside - inside) > kRelativeWidth * std::max(std::abs(inside), std::abs(outside)); ++it) {
    const double m = 0.5 * (inside + outside);
    (g(m) > level ? inside : outside) = m;
  }
  return 0.5 * (inside + outside);
}

}  // namespace

PeakMetrics exact_peak_metrics(const std::function<double(double)>& amplitude, double f_min, double f_max,
                               const std::vector<double>& mode_frequencies) {
  PeakMetrics m;
  m.damping_ratio = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> f;
  const int grid = f_max > f_min ? 4001 : 1;
  for (int i = 0; i < grid; ++i) f.push_back(grid == 1 ? f_min : f_min + (f_max - f_min) * i / (grid - 1));
  for (double fk : mode_frequencies)
    if (fk > f_min && fk < f_max) f.push_back(fk);
  std::sort(f.begin(), f.end());
  std::vector<double> a(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) a[i] = amplitude(f[i]);
  const std::size_t k = static_cast<std::size_t>(std::max_element(a.begin(), a.end()) - a.begin());
  m.interior = k > 0 && k + 1 < f.size();
  m.frequency = m.interior ? golden_maximum(amplitude, f[k - 1], f[k + 1]) : f[k];
  m.amplitude = std::max(a[k], amplitude(m.frequency));
  const double level = m.amplitude / std::sqrt(2.0);
  std::size_t lo = k, hi = k;
  while (lo > 0 && a[lo] > level) --lo;
  while (hi + 1 < f.size() && a[hi] > level) ++hi;
  // A crossing strictly on each side of the peak; none when the response is zero everywhere (a
  // response point on a clamp), where lo = hi = k and a[k] <= level.
  const bool low = lo < k && a[lo] <= level, high = hi > k && a[hi] <= level;
  if (low) m.half_power_low = bisect_level(amplitude, level, f[lo + 1], f[lo]);
  if (high) m.half_power_high = bisect_level(amplitude, level, f[hi - 1], f[hi]);
  m.resolved = m.interior && low && high;
  if (m.resolved) m.damping_ratio = (m.half_power_high - m.half_power_low) / (2.0 * m.frequency);
  return m;
}

double reduction_db(double amplitude, double reference) { return 20.0 * std::log10(amplitude / reference); }
double reduction_percent(double amplitude, double reference) { return 100.0 * (1.0 - amplitude / reference); }

}  // namespace pdamp::study
