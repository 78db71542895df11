#include "pdamp/study/branch_jumps.hpp"

#include <algorithm>
#include <cmath>

#include "pdamp/core/error.hpp"

namespace pdamp::study {

double BranchJump::low() const { return std::min(frequency_before, frequency_after); }
double BranchJump::high() const { return std::max(frequency_before, frequency_after); }

std::optional<BranchJump> find_branch_jump(std::span<const double> frequencies, std::span<const double> amplitudes,
                                           std::span<const double> linear, double ratio) {
  if (frequencies.size() != amplitudes.size() || frequencies.size() != linear.size())
    throw Error("find_branch_jump: frequencies, amplitudes and linear response differ in length");
  const double threshold = std::log(ratio);
  std::optional<BranchJump> best;
  for (std::size_t k = 0; k + 1 < frequencies.size(); ++k) {
    const double a0 = amplitudes[k], a1 = amplitudes[k + 1], l0 = linear[k], l1 = linear[k + 1];
    if (!(a0 > 0 && a1 > 0 && l0 > 0 && l1 > 0)) continue;
    const double e = std::abs(std::log(a1 / a0)) - std::abs(std::log(l1 / l0));
    if (e > threshold && (!best || e > best->excess))
      best = BranchJump{k, frequencies[k], frequencies[k + 1], a0, a1, e};
  }
  return best;
}

std::optional<BranchBisection> plan_branch_bisection(std::span<const double> frequencies,
                                                     std::span<const double> amplitudes,
                                                     std::span<const double> linear, double tolerance, double ratio) {
  const std::optional<BranchJump> j = find_branch_jump(frequencies, amplitudes, linear, ratio);
  if (!j) return std::nullopt;
  const double m = 0.5 * (j->frequency_before + j->frequency_after);
  if (!(j->high() - j->low() > tolerance * m)) return std::nullopt;
  return BranchBisection{m, j->frequency_before};
}

}  // namespace pdamp::study
