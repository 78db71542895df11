#include "pdamp/dem/time_step.hpp"

#include <fmt/format.h>

#include <cmath>

#include "pdamp/core/error.hpp"

namespace pdamp::dem {

double rayleigh_time_step(double radius_min, double density, double youngs_modulus, double poisson_ratio) {
  const double shear = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  return 3.14159265358979323846 * radius_min * std::sqrt(density / shear) / (0.1631 * poisson_ratio + 0.8766);
}

double hertz_contact_duration(double m, double r, double e, double v) {
  return 2.8683 * std::pow(m * m / (r * e * e * v), 0.2);
}

void require_steps_per_cycle(double step, double frequency, std::string_view where) {
  const double n = 1.0 / (frequency * step);
  if (!(n >= kMinStepsPerCycle))
    throw InputError(fmt::format("{}: {:g} Hz gives {:.3g} steps per cycle at dt = {:.4g} s; allowed: at least {:g} "
                                 "steps per cycle, i.e. frequencies <= {:.4g} Hz (or lower the step: run.dt_fraction, "
                                 "run.dt)",
                                 where, frequency, n, step, kMinStepsPerCycle, 1.0 / (kMinStepsPerCycle * step)));
  if (!(n <= kMaxStepsPerCycle))
    throw InputError(fmt::format("{}: {:g} Hz gives {:.3g} steps per cycle at dt = {:.4g} s; allowed: at most {:g} "
                                 "steps per cycle, i.e. frequencies >= {:.4g} Hz",
                                 where, frequency, n, step, kMaxStepsPerCycle, 1.0 / (kMaxStepsPerCycle * step)));
}

}  // namespace pdamp::dem
