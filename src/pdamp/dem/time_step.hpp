#pragma once
// Time-step rules of the explicit DEM.
//
//   Rayleigh critical step:  dt_R = pi R_min sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu))
//     (the time a Rayleigh surface wave takes to cross a particle; Li et al. 2005, Thornton 2015)
//   Hertz contact duration for an elastic impact at speed v:
//     t_c = 2.8683 (m*^2 / (R* E*^2 v))^{1/5}          (Johnson 1985, eq. 11.24)
//   The step used is dt = dt_fraction * dt_R (default 0.2), or a given dt. It is safe when
//     dt <= 0.5 dt_R   and   dt <= t_c(v_max) / 10,
//   the second keeping at least 10 steps in the shortest expected contact. This is a stability and
//   plausibility bound, not an accuracy one: the restitution a collision produces converges as
//   O(dt^{5/4}) (the dashpot's delta^{1/4} onset); at 10-12 steps per contact e = 0.05-0.1 comes
//   out 4-7 % high, at about 30 steps e >= 0.3 is within 1.5 %, and 1 % at e = 0.05 needs about
//   200 steps (docs/theory/contact.md, section 8). An unsafe step is
//   refused unless forced. Units: SI.
//   A drive of frequency f needs n = 1 / (f dt) >= kMinStepsPerCycle = 20 steps per cycle: the
//   sine is sampled at n points (phase resolution 2 pi / n = 0.31 rad at 20), and with fewer the
//   first harmonic and the energy ledger of a block lose their meaning (at 1-2 steps per cycle the
//   ledger's residual reached -500 %). A drive below it is refused (never rounded up in silence),
//   as is one above kMaxStepsPerCycle = 1e9 (a cycle of more than 1e9 steps is days of computing
//   per particle, and it keeps every step count, up to sweep.max_cycles = 1e7 cycles a point,
//   below 1e16, far inside 64 bits).
#include <string>
#include <string_view>

namespace pdamp::dem {

inline constexpr double kMaxRayleighFraction = 0.5;
inline constexpr double kMinStepsPerContact = 10.0;
inline constexpr double kMinStepsPerCycle = 20.0;
inline constexpr double kMaxStepsPerCycle = 1.0e9;

double rayleigh_time_step(double radius_min, double density, double youngs_modulus, double poisson_ratio);

// Contact duration of an elastic Hertz impact (e -> 1) at normal speed v.
double hertz_contact_duration(double effective_mass, double effective_radius, double effective_youngs,
                              double impact_speed);

struct TimeStepReport {
  double rayleigh = 0.0;           // dt_R, s
  double contact_duration = 0.0;   // shortest t_c at the largest expected speed, s
  double max_impact_speed = 0.0;   // m/s
  double dt = 0.0;                 // the step chosen, s
  double limit = 0.0;              // the largest safe step, s
  bool safe = true;
  std::string limiting_rule;       // which rule sets `limit`
};

// Refuses a drive frequency the step cannot resolve (fewer than kMinStepsPerCycle steps of `step`
// seconds per cycle, or more than kMaxStepsPerCycle): InputError "where: ...". `where` names the frequency key ("file:line: key").
void require_steps_per_cycle(double step, double frequency, std::string_view where);

}  // namespace pdamp::dem
