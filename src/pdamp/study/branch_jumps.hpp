#pragma once
// Jumps of a continuation branch (sweep.mode = "up" / "down"): a step between consecutive branch
// points where the first-harmonic amplitude changes by more than the empty structure's linear
// response can explain.
//
// With the branch points in sweep order (f_0, f_1, ...; ascending for "up", descending for
// "down"), A_k the measured amplitude |X(f_k)| (first response point, displacement) and L_k the
// linear empty-structure receptance at the same frequency, the step k -> k+1 has the excess
//   e_k = |ln(A_{k+1} / A_k)| - |ln(L_{k+1} / L_k)|,
// the change of the response beyond the steepest change a linear resonance makes over the same
// interval (added damping only flattens a resonance, so a smooth damped branch stays below it).
// The step is a jump when e_k > ln(kJumpRatio); the branch's jump is the step of the largest
// excess (the first of equal ones). kJumpRatio = 1.25: a chaotic bed near resonance scatters a
// settled point's amplitude by about +-10 % (its block-to-block spread), so two neighbours can
// differ by 1.1 / 0.9 = 1.22 from scatter alone; a 25 % change beyond the linear curve is more
// than that scatter, while the jump of an impact damper's branch between its two coexisting
// responses (impacting and sticking) is a factor of several.
//
// Refinement along the branch (sweep.refine): with the jump between f_b = f_step (before) and
// f_a = f_{step+1} (after), the next inserted point is the midpoint f_m = (f_b + f_a) / 2, run
// from the state the branch had after f_b; it is needed while |f_a - f_b| > tau f_m (tau =
// sweep.refine_tolerance). The midpoint falls between f_b and f_a in sweep order, so the next
// plan (from all points) finds the jump in [f_b, f_m] or [f_m, f_a] and halves that: bisection,
// each new point continuing from the branch point before it. The plan is a pure function of the
// points (frequencies and amplitudes as exact bits): a resumed branch plans the same points.
#include <cstddef>
#include <optional>
#include <span>

namespace pdamp::study {

inline constexpr double kJumpRatio = 1.25;

struct BranchJump {
  std::size_t step = 0;           // the jump is between branch points step and step + 1
  double frequency_before = 0.0;  // f_step, Hz
  double frequency_after = 0.0;   // f_{step+1}, Hz
  double amplitude_before = 0.0;  // A_step, m
  double amplitude_after = 0.0;   // A_{step+1}, m
  double excess = 0.0;            // e_step (natural log)
  double low() const;             // the interval [low, high] that holds the jump, Hz
  double high() const;
};

// The branch's largest jump, none when no step exceeds ln(ratio). `frequencies`, `amplitudes`
// and `linear` (the linear amplitude |L(f_k)|, any scale) in branch order, same length; a
// non-positive amplitude gives no step.
std::optional<BranchJump> find_branch_jump(std::span<const double> frequencies, std::span<const double> amplitudes,
                                           std::span<const double> linear, double ratio = kJumpRatio);

struct BranchBisection {
  double frequency = 0.0;  // the midpoint of the jump's interval, Hz
  double before = 0.0;     // the branch point it continues from (f_b, before it in sweep order), Hz
};

// The next point of the branch's refinement, none when it does not jump or its jump is resolved
// to `tolerance` (same arguments as find_branch_jump).
std::optional<BranchBisection> plan_branch_bisection(std::span<const double> frequencies,
                                                     std::span<const double> amplitudes,
                                                     std::span<const double> linear, double tolerance,
                                                     double ratio = kJumpRatio);

}  // namespace pdamp::study
