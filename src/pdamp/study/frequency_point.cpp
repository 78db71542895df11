#include "pdamp/study/frequency_point.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <complex>
#include <limits>

#include "pdamp/core/error.hpp"
#include "pdamp/core/state_bytes.hpp"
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

namespace {

// The point's loop at a cycle boundary: with the system's state, all a checkpoint holds.
struct MeasuringBlock {
  std::vector<HarmonicAccumulator> disp, vel, acc;  // per response point
  DampingProbe probe;
  Snapshot before;
};

struct PointLoop {
  std::uint64_t k = 0;            // structure steps run
  bool block_open = false;        // a measuring block is under way
  std::uint64_t block_cycle = 0;  // its cycles run
  MeasuringBlock block;
  double previous = -1.0;         // the last block's figure (-1: none yet)
  std::vector<std::vector<double>> block_amplitudes;  // per response point, per block
  int blocks = 0;
  double settle_change = 0.0;
};

MeasuringBlock open_block(const coupling::CoupledSystem& system, double frequency, std::size_t nr, int mode) {
  MeasuringBlock b;
  b.disp.assign(nr, HarmonicAccumulator(frequency));
  b.vel = b.disp;
  b.acc = b.disp;
  b.probe = DampingProbe{mode, HarmonicAccumulator(frequency), HarmonicAccumulator(frequency),
                         HarmonicAccumulator(frequency)};
  b.before = snapshot(system);
  return b;
}

// Point states: a header (tag, layout, frequency as exact bits, whether the point has started),
// then the loop (when started), then the system.
constexpr std::uint64_t kPointStateLayout = 1;

void write_sums(StateWriter& w, const HarmonicAccumulator& h) {
  const HarmonicAccumulator::Sums s = h.sums();
  w.f64(s.sum_sin), w.f64(s.sum_cos), w.f64(s.sum), w.f64(s.sum_sq), w.f64(s.peak), w.u64(s.n);
}

void read_sums(StateReader& r, HarmonicAccumulator& h) {
  HarmonicAccumulator::Sums s;
  s.sum_sin = r.f64(), s.sum_cos = r.f64(), s.sum = r.f64(), s.sum_sq = r.f64(), s.peak = r.f64(), s.n = r.u64();
  h.set_sums(s);
}

void write_dissipation(StateWriter& w, const dem::Dissipation& d) {
  w.f64(d.normal_damping), w.f64(d.tangential_damping), w.f64(d.friction_slip), w.f64(d.rolling);
}

dem::Dissipation read_dissipation(StateReader& r) {
  dem::Dissipation d;
  d.normal_damping = r.f64(), d.tangential_damping = r.f64(), d.friction_slip = r.f64(), d.rolling = r.f64();
  return d;
}

void write_header(StateWriter& w, double frequency, bool started) {
  w.tag("frequency point");
  w.u64(kPointStateLayout);
  w.f64(frequency);
  w.flag(started);
}

// Returns whether the point had started; checks the layout and the frequency.
bool read_header(StateReader& r, double frequency) {
  r.tag("frequency point");
  const std::uint64_t layout = r.u64();
  if (layout != kPointStateLayout)
    throw Error(fmt::format("point state of layout {} (this pdamp reads {})", layout, kPointStateLayout));
  const double f = r.f64();
  if (std::bit_cast<std::uint64_t>(f) != std::bit_cast<std::uint64_t>(frequency))
    throw Error(fmt::format("point state of {:.17g} Hz, not of this point's {:.17g} Hz", f, frequency));
  return r.flag();
}

std::string point_state(const PointLoop& L, const coupling::CoupledSystem& system, double frequency) {
  StateWriter w;
  write_header(w, frequency, true);
  w.u64(L.k);
  w.flag(L.block_open);
  w.u64(L.block_cycle);
  w.f64(L.previous);
  w.u64(static_cast<std::uint64_t>(L.blocks));
  w.f64(L.settle_change);
  w.u64(L.block_amplitudes.size());
  for (const auto& v : L.block_amplitudes) w.f64s(v);
  if (L.block_open) {
    const MeasuringBlock& b = L.block;
    for (const auto* list : {&b.disp, &b.vel, &b.acc})
      for (const auto& h : *list) write_sums(w, h);
    for (const auto* h : {&b.probe.modal, &b.probe.force, &b.probe.motion}) write_sums(w, *h);
    w.f64(b.probe.peak_strain_energy);
    const coupling::StructureLedger& s = b.before.structure;
    w.f64(s.input_work), w.f64(s.base_work), w.f64(s.damping), w.f64(s.exchange_work), w.f64(s.dashpot);
    w.f64(b.before.structure_energy);
    write_dissipation(w, b.before.particles.particle_particle);
    write_dissipation(w, b.before.particles.particle_wall);
    w.f64(b.before.particles.wall_work);
    w.f64(b.before.particle_energy);
  }
  system.export_state(w);
  return w.take();
}

void read_loop(StateReader& r, PointLoop& L, const coupling::CoupledSystem& system, double frequency,
               std::size_t nr, int mode) {
  L.k = r.u64();
  L.block_open = r.flag();
  L.block_cycle = r.u64();
  L.previous = r.f64();
  const std::uint64_t blocks = r.u64();
  if (blocks > 1000000000u) throw Error("point state: block count out of range");
  L.blocks = static_cast<int>(blocks);
  L.settle_change = r.f64();
  r.count(nr, "point state (response points)");
  for (auto& v : L.block_amplitudes) v = r.f64s();
  if (L.block_open) {
    L.block = open_block(system, frequency, nr, mode);  // sizes and frequencies; the sums follow
    MeasuringBlock& b = L.block;
    for (auto* list : {&b.disp, &b.vel, &b.acc})
      for (auto& h : *list) read_sums(r, h);
    for (auto* h : {&b.probe.modal, &b.probe.force, &b.probe.motion}) read_sums(r, *h);
    b.probe.peak_strain_energy = r.f64();
    coupling::StructureLedger& s = b.before.structure;
    s.input_work = r.f64(), s.base_work = r.f64(), s.damping = r.f64(), s.exchange_work = r.f64(),
    s.dashpot = r.f64();
    b.before.structure_energy = r.f64();
    b.before.particles.particle_particle = read_dissipation(r);
    b.before.particles.particle_wall = read_dissipation(r);
    b.before.particles.wall_work = r.f64();
    b.before.particle_energy = r.f64();
  }
}

}  // namespace

std::string point_start_state(const coupling::CoupledSystem& system, double frequency) {
  StateWriter w;
  write_header(w, frequency, false);
  system.export_state(w);
  return w.take();
}

void restore_start_state(coupling::CoupledSystem& system, std::string_view state) {
  StateReader in(state);
  in.tag("frequency point");
  const std::uint64_t layout = in.u64();
  if (layout != kPointStateLayout)
    throw Error(fmt::format("point state of layout {} (this pdamp reads {})", layout, kPointStateLayout));
  (void)in.f64();  // the frequency it was taken for
  if (in.flag()) throw Error("point state: a point under way, not the state a point starts from");
  system.import_state(in);
  in.finish();
}

FrequencyPointResult run_frequency_point(coupling::CoupledSystem& system, double frequency, double amplitude,
                                         double dem_dt, const SteadyStateRule& rule, bool start_linear,
                                         const std::function<void(std::uint64_t)>& on_steps, int substeps,
                                         PointRecorder* recorder, const PointCheckpointing* checkpoints) {
  FrequencyPointResult r;
  r.frequency = frequency;
  r.amplitude = amplitude;
  const auto m = static_cast<std::uint64_t>(std::max(1, substeps));
  const std::uint64_t spc = point_steps_per_cycle(frequency, dem_dt * static_cast<double>(m));  // structure steps
  const double dt = 1.0 / (frequency * static_cast<double>(spc));
  r.dt = dt / static_cast<double>(m);
  // A resumed state: one not started yet is the system as the last point left it (taken before
  // set_drive, like the state it replaces); one under way is taken after set_drive, whose effects
  // it overwrites.
  const bool resuming = checkpoints != nullptr && !checkpoints->resume.empty();
  StateReader in(resuming ? checkpoints->resume : std::string_view{});
  const bool started = resuming && read_header(in, frequency);
  if (resuming && !started) {
    system.import_state(in);
    in.finish();
  }
  system.set_drive(frequency, amplitude, dt, static_cast<int>(m));
  if (start_linear && !started) system.start_from_linear_steady_state();
  const std::size_t nr = system.structure().response_rows.size();
  const auto block_cycles = static_cast<std::uint64_t>(rule.block_cycles);
  const auto warmup = static_cast<std::uint64_t>(std::ceil(rule.min_cycles)) * spc;
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(rule.max_cycles)) * spc;
  const int mode = nearest_mode(system.structure().modes, kTwoPi * frequency);

  PointLoop L;
  L.block_amplitudes.resize(nr);
  if (started) {
    read_loop(in, L, system, frequency, nr, mode);
    system.import_state(in);
    in.finish();
    if (L.k % spc != 0 || (L.block_open && L.block_cycle > block_cycles))
      throw Error("point state: not at a cycle boundary of this point");
  }
  std::uint64_t reported = L.k;
  // At every cycle boundary: a checkpoint when due, then progress (which throws PointInterrupted
  // when a stop is requested: the checkpoint is then already taken).
  auto cycle_end = [&] {
    if (checkpoints != nullptr && checkpoints->due && checkpoints->save && checkpoints->due(L.k / spc))
      checkpoints->save(L.k / spc, point_state(L, system, frequency));
    if (on_steps) {
      on_steps((L.k - reported) * m);
      reported = L.k;
    }
  };
  // Warm-up, cycle by cycle.
  while (L.k < warmup) {
    for (std::uint64_t i = 0; i < spc; ++i) {
      system.step();
      if (recorder != nullptr) recorder->observe(system, L.k + i + 1);
    }
    L.k += spc;
    cycle_end();
  }

  r.settled = false;
  while (true) {
    if (!L.block_open) {
      L.block = open_block(system, frequency, nr, mode);
      L.block_open = true;
      L.block_cycle = 0;
    }
    MeasuringBlock& b = L.block;
    while (L.block_cycle < block_cycles) {
      for (std::uint64_t i = 0; i < spc; ++i) {
        system.step();
        if (recorder != nullptr) recorder->observe(system, L.k + i + 1);
        const double t = system.time();
        for (std::size_t q = 0; q < nr; ++q) {
          b.disp[q].add(t, system.response_displacement(q));
          b.vel[q].add(t, system.response_velocity(q));
          b.acc[q].add(t, system.response_acceleration(q));
        }
        b.probe.add(system, t);
      }
      L.k += spc;
      ++L.block_cycle;
      cycle_end();
    }
    L.block_open = false;
    r.energy = energy_between(b.before, snapshot(system), static_cast<double>(block_cycles * spc) * dt);
    r.damping = damping_figures(b.probe, r.energy, system, frequency, static_cast<double>(block_cycles));
    ++L.blocks;
    r.responses.assign(nr, {});
    for (std::size_t q = 0; q < nr; ++q) {
      L.block_amplitudes[q].push_back(b.disp[q].amplitude());
      r.responses[q].displacement = harmonic(b.disp[q]);
      r.responses[q].velocity = harmonic(b.vel[q]);
      r.responses[q].acceleration = harmonic(b.acc[q]);
      r.responses[q].peak_displacement = b.disp[q].peak();
      r.responses[q].rms_displacement = b.disp[q].rms();
    }
    const double a = r.responses.empty() ? 0.0 : r.responses[0].displacement.amplitude;
    if (L.previous >= 0.0) L.settle_change = std::abs(a - L.previous) / std::max(a, 1e-300);
    if (L.previous >= 0.0 && std::abs(a - L.previous) <= rule.tolerance * std::max(a, 1e-300)) {
      r.settled = true;
      break;
    }
    L.previous = a;
    if (L.k + block_cycles * spc > max_steps) break;
  }
  r.blocks = L.blocks;
  r.settle_change = L.settle_change;
  r.steps = L.k * m;
  r.cycles = static_cast<double>(L.k) / static_cast<double>(spc);
  for (const auto& v : L.block_amplitudes) r.displacement_spread.push_back(sample_sd(v));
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
