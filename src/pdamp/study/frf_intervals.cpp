#include "pdamp/study/frf_intervals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pdamp::study {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Interval about(double centre, double half) {
  if (!std::isfinite(centre) || !std::isfinite(half)) return {kNaN, kNaN};
  return {centre - half, centre + half};
}
}  // namespace

double student_t_975(int dof) {
  // Two-sided 95 % points of Student's t for 1 .. 30 degrees of freedom (any statistics table).
  static constexpr double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                     2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                     2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return kNaN;
  if (dof <= 30) return table[dof - 1];
  // Beyond the table: t = z + (z^3 + z) / (4 nu) (the first term of the Cornish-Fisher expansion),
  // within 0.001 of the exact quantile for nu > 30.
  const double z = 1.959964, nu = static_cast<double>(dof);
  return z + (z * z * z + z) / (4 * nu);
}

double point_standard_error(double spread, int blocks, bool linear) {
  if (linear) return 0.0;
  if (blocks < 2 || !std::isfinite(spread)) return kNaN;
  return spread / std::sqrt(static_cast<double>(blocks));
}

PeakMetrics inverse_square_peak_metrics(std::span<const double> f, std::span<const double> a) {
  PeakMetrics m = highest_sample(f, a);
  if (f.empty()) return m;
  const std::size_t k = highest_sample_index(a);
  auto y = [&](std::size_t i) { return 1.0 / (a[i] * a[i]); };
  if (m.interior && a[k - 1] > 0 && a[k] > 0 && a[k + 1] > 0) {
    // Parabola through (f_i^2, 1/a_i^2), i = k-1, k, k+1; its minimum.
    const double x0 = f[k - 1] * f[k - 1], x1 = f[k] * f[k], x2 = f[k + 1] * f[k + 1];
    const double y0 = y(k - 1), y1 = y(k), y2 = y(k + 1);
    const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    const double A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    const double B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    if (A > 0) {
      const double xv = -B / (2 * A);
      if (xv > x0 && xv < x2) {
        const double yv = y1 + A * (xv - x1) * (xv - x1) + (2 * A * x1 + B) * (xv - x1);
        if (yv > 0) {
          m.frequency = std::sqrt(xv);
          m.amplitude = std::max(a[k], 1.0 / std::sqrt(yv));
        }
      }
    }
  }
  const double level = m.amplitude / std::sqrt(2.0), yl = 1.0 / (level * level);
  auto cross = [&](std::size_t i, std::size_t j) {  // between samples i (outside) and j (inside)
    if (!(a[i] > 0)) return f[i];
    const double xi = f[i] * f[i], xj = f[j] * f[j];
    return std::sqrt(xi + (yl - y(i)) * (xj - xi) / (y(j) - y(i)));
  };
  bool low = false, high = false;
  for (std::size_t i = k; i-- > 0;)
    if (a[i] <= level) {
      m.half_power_low = cross(i, i + 1);
      low = true;
      break;
    }
  for (std::size_t i = k + 1; i < a.size(); ++i)
    if (a[i] <= level) {
      m.half_power_high = cross(i, i - 1);
      high = true;
      break;
    }
  m.resolved = low && high;
  if (m.resolved) m.damping_ratio = (m.half_power_high - m.half_power_low) / (2.0 * m.frequency);
  return m;
}

PeakIntervals peak_intervals(std::span<const double> f, std::span<const double> a, std::span<const double> u,
                             std::span<const int> blocks, const PeakMetrics& m) {
  PeakIntervals out{{kNaN, kNaN}, {kNaN, kNaN}, {kNaN, kNaN}, kNaN};
  if (f.empty()) return out;
  const PeakMetrics alt = inverse_square_peak_metrics(f, a);
  // Statistical part: each sample moved by its standard error.
  double sf = 0.0, sa = 0.0, sz = 0.0;
  int nu_f = 1 << 30, nu_a = 1 << 30, nu_z = 1 << 30;
  bool unknown = false;
  std::vector<double> moved(a.begin(), a.end());
  const std::vector<double> fv(f.begin(), f.end());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(u[i])) {
      unknown = true;
      continue;
    }
    if (u[i] == 0.0) continue;
    moved[i] = a[i] + u[i];
    const PeakMetrics p = peak_metrics(fv, moved);
    moved[i] = a[i];
    const int nu = std::max(1, blocks[i] - 1);
    const double df = p.frequency - m.frequency, da = p.amplitude - m.amplitude;
    if (df != 0.0) nu_f = std::min(nu_f, nu);
    if (da != 0.0) nu_a = std::min(nu_a, nu);
    sf += df * df;
    sa += da * da;
    if (m.resolved && p.resolved) {
      const double dz = p.damping_ratio - m.damping_ratio;
      if (dz != 0.0) nu_z = std::min(nu_z, nu);
      sz += dz * dz;
    }
  }
  auto half = [&](double s2, int nu, double resolution) {
    if (unknown) return kNaN;
    const double t = s2 > 0 ? student_t_975(nu) : 0.0;
    return std::hypot(t * std::sqrt(s2), resolution);
  };
  out.amplitude_resolution = std::abs(m.amplitude - alt.amplitude);
  if (m.interior) {
    out.frequency = about(m.frequency, half(sf, nu_f, std::abs(m.frequency - alt.frequency)));
    out.amplitude = about(m.amplitude, half(sa, nu_a, out.amplitude_resolution));
    // An amplitude is not negative: a peak sample whose scatter exceeds it (a chaotic point) gives
    // an interval from 0.
    if (out.amplitude.low < 0.0) out.amplitude.low = 0.0;
  }
  if (m.interior && m.resolved && alt.resolved) {
    out.damping_ratio = about(m.damping_ratio, half(sz, nu_z, std::abs(m.damping_ratio - alt.damping_ratio)));
    // A passive structure with its dampers has no negative damping: the interval stops at 0.
    if (out.damping_ratio.low < 0.0) out.damping_ratio.low = 0.0;
  }
  return out;
}

Interval reduction_interval_exact(const Interval& amplitude, double reference) {
  if (!(amplitude.low >= 0) || !std::isfinite(amplitude.high) || !(reference > 0)) return {kNaN, kNaN};
  // A low end of 0 m is a reduction without bound: -inf dB.
  const double low = amplitude.low > 0 ? 20.0 * std::log10(amplitude.low / reference)
                                       : -std::numeric_limits<double>::infinity();
  return {low, 20.0 * std::log10(amplitude.high / reference)};
}

Interval reduction_interval_sampled(double amplitude, const Interval& amplitude_interval, double reference,
                                    double reference_resolution) {
  if (!(amplitude > 0) || !(reference > 0) || !std::isfinite(amplitude_interval.high)) return {kNaN, kNaN};
  const double ha = 0.5 * (amplitude_interval.high - amplitude_interval.low);
  const double h = 20.0 / std::log(10.0) * std::hypot(ha / amplitude, reference_resolution / reference);
  return about(20.0 * std::log10(amplitude / reference), h);
}

}  // namespace pdamp::study
