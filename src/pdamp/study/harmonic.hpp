#pragma once
// First-harmonic extraction over whole drive periods.
//
//   For a signal y(t) sampled at uniform steps t_k = t_0 + k dt over a window of exactly P whole
//   periods T = 1/f (so that the rectangle rule is exact for every harmonic of f below the
//   Nyquist frequency):
//     s = (2 / T_w) sum y_k sin(w t_k) dt,  c = (2 / T_w) sum y_k cos(w t_k) dt,  w = 2 pi f
//   so that y ~ mean + s sin(w t) + c cos(w t) = mean + a sin(w t + phi), a = hypot(s, c),
//   phi = atan2(c, s). Also the mean, peak |y| and RMS of y over the window.
#include <cmath>
#include <cstdint>

namespace pdamp::study {

class HarmonicAccumulator {
 public:
  explicit HarmonicAccumulator(double frequency = 0.0) : omega_(2.0 * 3.14159265358979323846 * frequency) {}
  void add(double t, double y) {
    sum_sin_ += y * std::sin(omega_ * t);
    sum_cos_ += y * std::cos(omega_ * t);
    sum_ += y;
    sum_sq_ += y * y;
    peak_ = std::max(peak_, std::abs(y));
    ++n_;
  }
  std::uint64_t samples() const { return n_; }
  double sin_part() const { return n_ ? 2.0 * sum_sin_ / static_cast<double>(n_) : 0.0; }
  double cos_part() const { return n_ ? 2.0 * sum_cos_ / static_cast<double>(n_) : 0.0; }
  double amplitude() const { return std::hypot(sin_part(), cos_part()); }
  double phase() const { return std::atan2(cos_part(), sin_part()); }
  double mean() const { return n_ ? sum_ / static_cast<double>(n_) : 0.0; }
  double rms() const { return n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0; }
  double peak() const { return peak_; }

  // The running sums, for a checkpoint of a point in progress: an accumulator given back its
  // sums (and the same frequency) continues exactly as the one they were taken from.
  struct Sums {
    double sum_sin = 0.0, sum_cos = 0.0, sum = 0.0, sum_sq = 0.0, peak = 0.0;
    std::uint64_t n = 0;
  };
  Sums sums() const { return {sum_sin_, sum_cos_, sum_, sum_sq_, peak_, n_}; }
  void set_sums(const Sums& s) {
    sum_sin_ = s.sum_sin, sum_cos_ = s.sum_cos, sum_ = s.sum, sum_sq_ = s.sum_sq, peak_ = s.peak;
    n_ = s.n;
  }

 private:
  double omega_;
  double sum_sin_ = 0.0, sum_cos_ = 0.0, sum_ = 0.0, sum_sq_ = 0.0, peak_ = 0.0;
  std::uint64_t n_ = 0;
};

}  // namespace pdamp::study
