#include "pdamp/study/frequency_point.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "pdamp/fem/modal_receptance.hpp"
#include "pdamp/study/harmonic.hpp"
#include "pdamp/study/point_recording.hpp"

namespace pdamp::study {

std::uint64_t point_steps_per_cycle(double frequency, double step) {
  return static_cast<std::uint64_t>(std::ceil(1.0 / (frequency * step) - 1e-9));
}

namespace {
constexpr double kTwoPi = 6.283185307179586;

struct Snapshot {
  coupling::StructureLedger structure;
  double structure_energy = 0.0;
  dem::EnergyLedger particles;
  double particle_energy = 0.0;
};

Snapshot snapshot(const coupling::CoupledSystem& s) {
  Snapshot out;
  out.structure = s.structure_ledger();
  out.structure_energy = s.structure_energy();
  for (const auto& b : s.beds()) {
    out.particles.particle_particle += b.ledger().particle_particle;
    out.particles.particle_wall += b.ledger().particle_wall;
    out.particles.wall_work += b.ledger().wall_work;
    if (b.particles().size() > 0) out.particle_energy += b.energy_state().total();
  }
  return out;
}

PointEnergy energy_between(const Snapshot& a, const Snapshot& b, double block_time) {
  PointEnergy e;
  e.block_time = block_time;
  e.input_work = b.structure.input_work - a.structure.input_work + b.structure.base_work - a.structure.base_work;
  e.structural_damping = b.structure.damping - a.structure.damping;
  e.exchange_work = b.structure.exchange_work - a.structure.exchange_work;
  e.particle_particle = b.particles.particle_particle - a.particles.particle_particle;
  e.particle_wall = b.particles.particle_wall - a.particles.particle_wall;
  e.dashpot = b.structure.dashpot - a.structure.dashpot;
  const double dissipated = e.structural_damping + e.damper_dissipation();
  const double residual = e.input_work - (b.structure_energy - a.structure_energy) - e.structural_damping -
                          (b.particle_energy - a.particle_energy) - e.damper_dissipation();
  e.balance_residual = dissipated > 0 ? residual / dissipated : residual;
  return e;
}

HarmonicValue harmonic(const HarmonicAccumulator& h) { return {h.amplitude(), h.phase()}; }

std::complex<double> phasor(const HarmonicAccumulator& h) { return {h.sin_part(), h.cos_part()}; }

double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

int nearest_mode(const fem::ModalModel& m, double omega) {
  int best = -1;
  for (int k = 0; k < m.num_modes(); ++k)
    if (m.omega[k] > 0 && (best < 0 || std::abs(m.omega[k] - omega) < std::abs(m.omega[best] - omega))) best = k;
  return best;
}

// What the damping figures need from one block, gathered step by step.
struct DampingProbe {
  int mode = -1;
  HarmonicAccumulator modal, force, motion;
  double peak_strain_energy = 0.0;
  void add(const coupling::CoupledSystem& s, double t) {
    const auto& m = s.structure().modes;
    double u = 0.0;
    for (int k = 0; k < m.num_modes(); ++k) u += 0.5 * m.omega[k] * m.omega[k] * s.q()[k] * s.q()[k];
    peak_strain_energy = std::max(peak_strain_energy, u);
    if (mode >= 0) modal.add(t, s.q()[mode]);
    if (!s.structure().cavities.empty()) {
      const Vec3& e = s.structure().excitation_direction;
      force.add(t, dot(s.cavity_force(0), e));
      motion.add(t, dot(s.cavity_pose(0).center, e));
    }
  }
};

DampingFigures damping_figures(const DampingProbe& p, const PointEnergy& e, const coupling::CoupledSystem& s,
                               double frequency, double cycles) {
  DampingFigures d;
  const double w = kTwoPi * frequency;
  const double per_cycle = 1.0 / cycles;
  if (p.peak_strain_energy > 0) {
    d.loss_factor = (e.structural_damping + e.damper_dissipation()) * per_cycle / (kTwoPi * p.peak_strain_energy);
    d.damper_loss_factor = e.damper_dissipation() * per_cycle / (kTwoPi * p.peak_strain_energy);
  }
  d.mode = p.mode;
  if (p.mode >= 0 && p.modal.amplitude() > 0) {
    const double wk = s.structure().modes.omega[p.mode], qa = p.modal.amplitude();
    d.equivalent_viscous_ratio = e.damper_dissipation() / e.block_time / (wk * w * w * qa * qa);
  }
  if (p.motion.amplitude() > 0) {
    const std::complex<double> z = phasor(p.force) / phasor(p.motion);
    d.effective_mass = z.real() / (w * w);
    d.effective_damping = -z.imag() / w;
  }
  return d;
}
}  // namespace

FrequencyPointResult run_frequency_point(coupling::CoupledSystem& system, double frequency, double amplitude,
                                         double dem_dt, const SteadyStateRule& rule, bool start_linear,
                                         const std::function<void(std::uint64_t)>& on_steps, int substeps,
                                         PointRecorder* recorder) {
  FrequencyPointResult r;
  r.frequency = frequency;
  r.amplitude = amplitude;
  const auto m = static_cast<std::uint64_t>(std::max(1, substeps));
  const std::uint64_t spc = point_steps_per_cycle(frequency, dem_dt * static_cast<double>(m));  // structure steps
  const double dt = 1.0 / (frequency * static_cast<double>(spc));
  r.dt = dt / static_cast<double>(m);
  system.set_drive(frequency, amplitude, dt, static_cast<int>(m));
  if (start_linear) system.start_from_linear_steady_state();
  const std::size_t nr = system.structure().response_rows.size();
  const auto block_cycles = static_cast<std::uint64_t>(rule.block_cycles);
  const auto warmup = static_cast<std::uint64_t>(std::ceil(rule.min_cycles)) * spc;
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(rule.max_cycles)) * spc;

  std::uint64_t k = 0, reported = 0;
  auto advance = [&](std::uint64_t n) {
    for (std::uint64_t i = 0; i < n; ++i) {
      system.step();
      if (recorder != nullptr) recorder->observe(system, k + i + 1);
    }
    k += n;
    if (on_steps) {
      on_steps((k - reported) * m);
      reported = k;
    }
  };
  // Warm-up in chunks of one cycle, so progress is reported.
  while (k < warmup) advance(spc);

  double previous = -1.0;
  r.settled = false;
  std::vector<std::vector<double>> block_amplitudes(nr);
  const int mode = nearest_mode(system.structure().modes, kTwoPi * frequency);
  while (true) {
    std::vector<HarmonicAccumulator> disp(nr, HarmonicAccumulator(frequency)), vel = disp, acc = disp;
    DampingProbe probe{mode, HarmonicAccumulator(frequency), HarmonicAccumulator(frequency),
                       HarmonicAccumulator(frequency)};
    const Snapshot before = snapshot(system);
    for (std::uint64_t c = 0; c < block_cycles; ++c) {
      for (std::uint64_t i = 0; i < spc; ++i) {
        system.step();
        if (recorder != nullptr) recorder->observe(system, k + c * spc + i + 1);
        const double t = system.time();
        for (std::size_t q = 0; q < nr; ++q) {
          disp[q].add(t, system.response_displacement(q));
          vel[q].add(t, system.response_velocity(q));
          acc[q].add(t, system.response_acceleration(q));
        }
        probe.add(system, t);
      }
      k += spc;
      if (on_steps) {
        on_steps((k - reported) * m);
        reported = k;
      }
    }
    r.energy = energy_between(before, snapshot(system), static_cast<double>(block_cycles * spc) * dt);
    r.damping = damping_figures(probe, r.energy, system, frequency, static_cast<double>(block_cycles));
    ++r.blocks;
    r.responses.assign(nr, {});
    for (std::size_t q = 0; q < nr; ++q) {
      block_amplitudes[q].push_back(disp[q].amplitude());
      r.responses[q].displacement = harmonic(disp[q]);
      r.responses[q].velocity = harmonic(vel[q]);
      r.responses[q].acceleration = harmonic(acc[q]);
      r.responses[q].peak_displacement = disp[q].peak();
      r.responses[q].rms_displacement = disp[q].rms();
    }
    const double a = r.responses.empty() ? 0.0 : r.responses[0].displacement.amplitude;
    if (previous >= 0.0) r.settle_change = std::abs(a - previous) / std::max(a, 1e-300);
    if (previous >= 0.0 && std::abs(a - previous) <= rule.tolerance * std::max(a, 1e-300)) {
      r.settled = true;
      break;
    }
    previous = a;
    if (k + block_cycles * spc > max_steps) break;
  }
  r.steps = k * m;
  r.cycles = static_cast<double>(k) / static_cast<double>(spc);
  for (const auto& v : block_amplitudes) r.displacement_spread.push_back(sample_sd(v));
  return r;
}

FrequencyPointResult linear_frequency_point(const coupling::CoupledStructure& s, double frequency, double amplitude) {
  FrequencyPointResult r;
  r.frequency = frequency;
  r.amplitude = amplitude;
  r.linear = true;
  const double w = kTwoPi * frequency;
  const auto x = coupling::linear_response(s, frequency);
  for (const auto& h : x) {
    ResponseMeasure m;
    // sin reference: x(t) = Im(X e^{i w t}) = |X| sin(w t + arg X).
    const std::complex<double> d = h * amplitude, v = d * std::complex<double>(0, w), a = -w * w * d;
    m.displacement = {std::abs(d), std::arg(d)};
    m.velocity = {std::abs(v), std::arg(v)};
    m.acceleration = {std::abs(a), std::arg(a)};
    m.peak_displacement = std::abs(d);
    m.rms_displacement = std::abs(d) / std::sqrt(2.0);
    r.responses.push_back(m);
  }
  // Energy per cycle-average: input power = structural damping power = sum_k c_k |q'_k|^2 / 2.
  // Peak strain energy: with q_k = Im(Q_k e^{i w t}), 1/2 sum w_k^2 q_k^2 = A - Re(B e^{2 i w t}) with
  // A = 1/4 sum w_k^2 |Q_k|^2 and B = 1/4 sum w_k^2 Q_k^2, so its maximum is A + |B|.
  double damping_power = 0.0, strain_mean = 0.0;
  std::complex<double> strain_swing = 0.0;
  for (int k = 0; k < s.num_modes(); ++k) {
    const double wk = s.modes.omega[k], z = s.modes.zeta[k];
    if (wk == 0.0) continue;
    const std::complex<double> qk = s.unit_load[k] * amplitude * fem::modal_receptance(wk, z, w);
    const double qa = std::abs(qk);
    damping_power += z * wk * (w * qa) * (w * qa);  // 1/2 * 2 zeta w_k * |q'|^2
    strain_mean += 0.25 * wk * wk * qa * qa;
    strain_swing += 0.25 * wk * wk * qk * qk;
  }
  const double peak_strain = strain_mean + std::abs(strain_swing);
  if (peak_strain > 0) r.damping.loss_factor = damping_power / frequency / (kTwoPi * peak_strain);
  r.damping.mode = nearest_mode(s.modes, w);
  r.displacement_spread.assign(r.responses.size(), 0.0);  // exact
  r.energy.block_time = 1.0 / frequency;
  r.energy.input_work = damping_power / frequency;
  r.energy.structural_damping = damping_power / frequency;
  return r;
}

}  // namespace pdamp::study
