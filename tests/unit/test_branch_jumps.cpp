// The jump detector of a continuation branch (branch_jumps.hpp) on synthetic branches: a linear
// resonance never jumps however coarse the grid, scatter of a settled bed does not, a softening
// branch's drop does, in either sweep direction.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pdamp/study/branch_jumps.hpp"

namespace pdamp::study {
namespace {

// |X| of a linear SDOF of natural frequency fn and damping ratio z (unit static deflection).
double sdof(double f, double fn = 20.0, double z = 0.005) {
  const double r = f / fn;
  return 1.0 / std::hypot(1 - r * r, 2 * z * r);
}

std::vector<double> grid(double f0, double f1, int n) {
  std::vector<double> f;
  for (int i = 0; i < n; ++i) f.push_back(f0 + (f1 - f0) * i / (n - 1));
  return f;
}

TEST(BranchJumps, LinearResonanceOnACoarseGridDoesNotJump) {
  // 2.5 Hz steps across a ζ = 0.5 % resonance: the linear curve changes by up to a factor of
  // ~40 between neighbours, all of it explained by the linear reference (excess exactly ~0 up to
  // rounding), whatever the response's scale.
  const std::vector<double> f = grid(10.0, 30.0, 9);
  std::vector<double> a, l;
  for (double x : f) {
    a.push_back(3e-3 * sdof(x));
    l.push_back(sdof(x));
  }
  EXPECT_FALSE(find_branch_jump(f, a, l));
}

TEST(BranchJumps, ScatterOfASettledBedDoesNotJump) {
  // ±10 % alternating scatter on a flat (heavily damped) response: neighbours differ by
  // 1.1/0.9 = 1.22 at most, below the 1.25 ratio; at ±12 % (1.12/0.88 = 1.27) it would be flagged,
  // which the second half checks so that the threshold is what the test exercises.
  const std::vector<double> f = grid(10.0, 30.0, 21);
  std::vector<double> a, l, b;
  for (std::size_t i = 0; i < f.size(); ++i) {
    a.push_back(1e-3 * (i % 2 == 0 ? 1.1 : 0.9));
    b.push_back(1e-3 * (i % 2 == 0 ? 1.12 : 0.88));
    l.push_back(1.0);
  }
  EXPECT_FALSE(find_branch_jump(f, a, l));
  EXPECT_TRUE(find_branch_jump(f, b, l));
}

// A softening branch swept down: the large-amplitude response is followed past the linear peak
// until it drops to the small one; the drop between 17 and 16 Hz is by a factor of 4 while the
// linear curve changes by 1.6 there.
TEST(BranchJumps, SofteningBranchSweptDownJumpsWhereItDrops) {
  const std::vector<double> f{24, 23, 22, 21, 20, 19, 18, 17, 16, 15, 14};
  std::vector<double> a, l;
  for (double x : f) {
    l.push_back(sdof(x));
    const double big = 0.5 * sdof(x * 1.18, 20.0, 0.02);  // pulled down by 18 % and damped (softening)
    a.push_back(x >= 17 ? big : big / 4.0);
  }
  const auto j = find_branch_jump(f, a, l);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->step, 7u);
  EXPECT_DOUBLE_EQ(j->frequency_before, 17.0);
  EXPECT_DOUBLE_EQ(j->frequency_after, 16.0);
  EXPECT_DOUBLE_EQ(j->low(), 16.0);
  EXPECT_DOUBLE_EQ(j->high(), 17.0);
  EXPECT_DOUBLE_EQ(j->amplitude_before, a[7]);
  EXPECT_DOUBLE_EQ(j->amplitude_after, a[8]);
  // The excess is the drop less the linear change: ln 4 + ln(big16/big17) − |ln(L16/L17)|.
  const double expect = std::abs(std::log(a[8] / a[7])) - std::abs(std::log(l[8] / l[7]));
  EXPECT_NEAR(j->excess, expect, 1e-12);
}

TEST(BranchJumps, TheLargestOfTwoJumpsIsReported) {
  const std::vector<double> f = grid(10.0, 20.0, 11);
  std::vector<double> a(f.size(), 1e-3), l(f.size(), 1.0);
  for (std::size_t i = 3; i < f.size(); ++i) a[i] *= 2.0;  // up by 2 after 12 Hz
  for (std::size_t i = 7; i < f.size(); ++i) a[i] /= 6.0;  // down by 6 after 16 Hz
  const auto j = find_branch_jump(f, a, l);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->step, 6u);
  EXPECT_NEAR(j->excess, std::log(6.0), 1e-12);
}

TEST(BranchJumps, ShortOrEmptyBranchesDoNotJump) {
  const std::vector<double> one{10.0}, a{1.0};
  EXPECT_FALSE(find_branch_jump(one, a, a));
  EXPECT_FALSE(find_branch_jump({}, {}, {}));
}

}  // namespace
}  // namespace pdamp::study
