// Peak metrics of a curve known as a function: maximised, not sampled.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "pdamp/fem/modal_receptance.hpp"
#include "pdamp/study/frf_metrics.hpp"

namespace pdamp {
namespace {

// Two lightly damped modes, 100 Hz (zeta 0.01) and 500 Hz (zeta 0.001, weight 20: the larger peak), on a
// 1-1000 Hz band: the 4001-point grid's spacing (0.25 Hz) is half the 500 Hz mode's half-power
// bandwidth (1 Hz), so a grid maximum is off by up to ~6 % (Sampling note, docs/theory/coupling
// §6); the search must find the true maximum.
TEST(ExactPeakMetrics, FindsTheSharpMaximumBetweenGridPoints) {
  const double w1 = 2 * M_PI * 100.0, w2 = 2 * M_PI * 500.0;
  const auto h = [&](double f) {
    const double w = 2 * M_PI * f;
    return std::abs(fem::modal_receptance(w1, 0.01, w) + 20.0 * fem::modal_receptance(w2, 0.001, w));
  };
  // Mode frequencies deliberately off the band's grid and omitted: the grid alone must bracket.
  const study::PeakMetrics m = study::exact_peak_metrics(h, 1.0, 1000.0, {});
  ASSERT_TRUE(m.interior);
  ASSERT_TRUE(m.resolved);
  // Reference: the maximum of the same function by a dense scan around 500 Hz, refined by
  // a second, 1000x finer scan (resolution 1e-9 Hz, so |h| is exact to ~1e-13 relative there).
  double best_f = 0, best = 0;
  for (double f = 499.0; f <= 501.0; f += 1e-4)
    if (h(f) > best) best = h(f), best_f = f;
  for (double f = best_f - 1e-4; f <= best_f + 1e-4; f += 1e-9)
    if (h(f) > best) best = h(f), best_f = f;
  EXPECT_NEAR(m.frequency, best_f, 1e-5);        // the top is flat: f is found to ~sqrt(eps) f
  EXPECT_NEAR(m.amplitude / best, 1.0, 1e-10);   // the amplitude to rounding
  // The half-power points sit on the level; the bandwidth is that of an SDOF of zeta 0.001 to the
  // other mode's small influence (its receptance at 500 Hz is 0.01 % of the peak): 2 %.
  EXPECT_NEAR(h(m.half_power_low) * std::sqrt(2.0) / m.amplitude, 1.0, 1e-9);
  EXPECT_NEAR(h(m.half_power_high) * std::sqrt(2.0) / m.amplitude, 1.0, 1e-9);
  EXPECT_NEAR(m.damping_ratio / 0.001, 1.0, 0.02);
}

// A curve rising to the end of the band has no interior peak and no resolved damping.
TEST(ExactPeakMetrics, PeakAtTheBandEndIsSaidSo) {
  const double w1 = 2 * M_PI * 100.0;
  const auto h = [&](double f) { return std::abs(fem::modal_receptance(w1, 0.01, 2 * M_PI * f)); };
  const study::PeakMetrics m = study::exact_peak_metrics(h, 10.0, 80.0, {100.0});
  EXPECT_FALSE(m.interior);
  EXPECT_FALSE(m.resolved);
  EXPECT_DOUBLE_EQ(m.frequency, 80.0);
  EXPECT_TRUE(std::isnan(m.damping_ratio));
}

}  // namespace
}  // namespace pdamp
