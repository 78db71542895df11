#pragma once
// Metrics of a measured frequency response curve |X(f)| (stepped sine, sorted by frequency).
//
//   peak: the largest sample, refined by the parabola through it and its two neighbours (in f
//     and |X|) when it is an interior point;
//   equivalent damping ratio by the half-power bandwidth: f_1 < f_r < f_2 where |X| = |X|_peak /
//     sqrt(2) (linear interpolation between samples), zeta_eq = (f_2 - f_1) / (2 f_r); exact for
//     a lightly damped linear SDOF to O(zeta^2); NaN (and `resolved` = false) when the sweep does
//     not reach both half-power points.
//   peak reduction against a reference peak X_0: 20 log10(X / X_0) dB and 100 (1 - X / X_0) %.
// A curve known as a function (the empty structure's modal FRF) is not sampled but maximised:
//   exact_peak_metrics brackets the largest maximum of |X(f)| on [f_min, f_max] from a grid that
//   also holds every mode frequency in the band, then narrows the bracket by golden-section
//   search until it is 1e-12 f wide (|X| is flat at the top, so the amplitude is then exact to
//   machine precision), and finds the half-power frequencies by bisection on |X| - |X|_peak/sqrt 2
//   to the same width. A peak at an end of the band is reported with interior = false.
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace pdamp::study {

struct PeakMetrics {
  double frequency = 0.0;   // Hz
  double amplitude = 0.0;
  bool interior = false;    // the peak is not at an end of the sweep
  double half_power_low = 0.0, half_power_high = 0.0;
  double damping_ratio = 0.0;  // NaN when not resolved
  bool resolved = false;
};

// The highest sample as a peak (frequency, amplitude, interior; damping NaN, not resolved): where
// every peak model starts.
PeakMetrics highest_sample(std::span<const double> frequencies, std::span<const double> amplitudes);
std::size_t highest_sample_index(std::span<const double> amplitudes);  // the first of equal maxima

PeakMetrics peak_metrics(const std::vector<double>& frequencies, const std::vector<double>& amplitudes);

// `amplitude(f)` must be continuous on [f_min, f_max]; `mode_frequencies` (Hz) may hold any
// values (those outside the band are ignored).
PeakMetrics exact_peak_metrics(const std::function<double(double)>& amplitude, double f_min, double f_max,
                               const std::vector<double>& mode_frequencies);

double reduction_db(double amplitude, double reference);
double reduction_percent(double amplitude, double reference);

}  // namespace pdamp::study
