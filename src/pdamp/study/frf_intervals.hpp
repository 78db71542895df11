#pragma once
// 95 % intervals of the figures read off a measured frequency response (docs/theory/coupling.md,
// "Intervals").
//
// A point's standard error. A point measures n blocks after its warm-up; each block gives one
// first-harmonic displacement amplitude, and s is their sample standard deviation (the point's
// displacement_spread). The standard error of the block means,
//   u = s / sqrt(n),
// is the standard uncertainty of the steady amplitude those n blocks sample; it has n - 1 degrees
// of freedom. A linear (particle-free) point is exact: u = 0. A point with one block has no
// spread: u is NaN and every figure it enters gets no interval.
//
// A figure F (resonance frequency, peak amplitude, half-power damping ratio) computed from the
// samples (f_i, a_i) by peak_metrics gets the half-width
//   h = sqrt( (t_{0.975, nu} u_F)^2 + r_F^2 ),
//   u_F^2 = sum_i (F(a + u_i e_i) - F(a))^2      (each sample moved by its standard error, linear
//                                                 propagation by finite differences),
//   nu    = the smallest n_i - 1 among the samples that move F (Student's t, conservative),
//   r_F   = |F - F'|, the resolution of the sampled curve: F' is the same figure from the other
//           local model of a resonance, a parabola in (f^2, 1/|X|^2) through the same three
//           samples (exact for a linear SDOF) and half-power crossings interpolated linearly in
//           (f^2, 1/|X|^2); the two agree when the samples are dense and part when they are not.
// Peak reductions R = 20 log10(X / X_0): against the exact empty peak (no uncertainty), the
// interval is R at the ends of the amplitude's interval; against the empty peak sampled at the
// same frequencies, (20 / ln 10) sqrt((h_X / X)^2 + (r_0 / X_0)^2) about R, r_0 the resolution of
// the sampled empty peak. A peak at an end of the sweep or an unresolved damping ratio has no
// interval (NaN ends).
#include <cstddef>
#include <limits>
#include <span>

#include "pdamp/study/frf_metrics.hpp"

namespace pdamp::study {

struct Interval {
  double low = std::numeric_limits<double>::quiet_NaN();  // NaN: none
  double high = std::numeric_limits<double>::quiet_NaN();
};

// The 0.975 quantile of Student's t with `dof` degrees of freedom (>= 1).
double student_t_975(int dof);

// u = s / sqrt(n) (see above): `spread` the block-to-block standard deviation, `blocks` n.
double point_standard_error(double spread, int blocks, bool linear);

struct PeakIntervals {
  Interval frequency, amplitude, damping_ratio;
  double amplitude_resolution = 0.0;  // r of the amplitude
};

// `m` = peak_metrics(f, a); `u` the samples' standard errors, `blocks` their block counts (for
// the degrees of freedom; a linear sample may give any count).
PeakIntervals peak_intervals(std::span<const double> f, std::span<const double> a, std::span<const double> u,
                             std::span<const int> blocks, const PeakMetrics& m);

// The figures of the other local model (see above), for the resolution term.
PeakMetrics inverse_square_peak_metrics(std::span<const double> f, std::span<const double> a);

// The interval of 20 log10(X / X_0) (see above).
Interval reduction_interval_exact(const Interval& amplitude, double reference);
Interval reduction_interval_sampled(double amplitude, const Interval& amplitude_interval, double reference,
                                    double reference_resolution);

}  // namespace pdamp::study
