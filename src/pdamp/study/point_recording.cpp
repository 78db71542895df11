#include "pdamp/study/point_recording.hpp"

#include <algorithm>
#include <cmath>

namespace pdamp::study {

namespace {
double particle_dissipation(const coupling::CoupledSystem& s) {
  double d = 0.0;
  for (const auto& b : s.beds()) d += b.ledger().dissipated();
  return d;
}
}  // namespace

PointRecorder::PointRecorder(const RecordingRequest& request, double frequency, std::uint64_t steps_per_cycle)
    : request_(request), frequency_(frequency) {
  window_steps_ = request.last_cycles > 0
                      ? static_cast<std::uint64_t>(std::ceil(request.last_cycles * static_cast<double>(steps_per_cycle)))
                      : 0;
  request_.history_every = std::max<std::uint64_t>(1, request_.history_every);
  out_.frequency = frequency;
}

HistorySample PointRecorder::sample(const coupling::CoupledSystem& s) const {
  HistorySample h;
  h.time = s.time();
  for (std::size_t r = 0; r < s.structure().response_rows.size(); ++r) {
    h.response.push_back(s.response_displacement(r));
    h.response.push_back(s.response_velocity(r));
    h.response.push_back(s.response_acceleration(r));
  }
  for (std::size_t c = 0; c < s.structure().cavities.size(); ++c) h.wall_force.push_back(s.cavity_force(c));
  h.structure_energy = s.structure_energy();
  for (const auto& b : s.beds())
    if (b.particles().size() > 0) h.particle_energy += b.energy_state().total();
  const coupling::StructureLedger& l = s.structure_ledger();
  h.input_work = l.input_work + l.base_work - ledger0_.input_work - ledger0_.base_work;
  h.structural_damping = l.damping - ledger0_.damping;
  h.damper_dissipation = particle_dissipation(s) - particle_dissipation0_ + l.dashpot - ledger0_.dashpot;
  return h;
}

void PointRecorder::observe(const coupling::CoupledSystem& s, std::uint64_t step) {
  if (!started_) {
    started_ = true;
    if (request_.vtk_every > 0) {
      out_.model = s.structure().model;
      for (const auto& b : s.beds()) out_.cavities.push_back(b.geometry());
    }
    ledger0_ = s.structure_ledger();
    particle_dissipation0_ = particle_dissipation(s);
  }
  last_step_ = step;
  if (request_.history && step % request_.history_every == 0) {
    out_.history.push_back(sample(s));
    history_steps_.push_back(step);
  }
  if (request_.vtk_every > 0 && step % request_.vtk_every == 0) {
    RecordedFrame f;
    f.time = s.time();
    f.step = step;
    for (std::size_t c = 0; c < s.beds().size(); ++c) {
      f.particles.push_back(s.beds()[c].particles());
      f.cavities.push_back(s.cavity_pose(c));
    }
    f.displacement = s.structure().modes.shapes * s.q();
    out_.frames.push_back(std::move(f));
  }
  trim();
}

void PointRecorder::trim() {
  if (window_steps_ == 0 || last_step_ < window_steps_) return;
  const std::uint64_t first = last_step_ - window_steps_;
  // Drop what fell out of the window (amortised: only when a tenth of it is stale).
  std::size_t h = 0;
  while (h < history_steps_.size() && history_steps_[h] < first) ++h;
  if (h > 0 && h * 10 >= history_steps_.size()) {
    out_.history.erase(out_.history.begin(), out_.history.begin() + static_cast<std::ptrdiff_t>(h));
    history_steps_.erase(history_steps_.begin(), history_steps_.begin() + static_cast<std::ptrdiff_t>(h));
  }
  std::size_t v = 0;
  while (v < out_.frames.size() && out_.frames[v].step < first) ++v;
  if (v > 0) out_.frames.erase(out_.frames.begin(), out_.frames.begin() + static_cast<std::ptrdiff_t>(v));
}

PointRecording PointRecorder::take() {
  // Final trim without the amortisation slack.
  if (window_steps_ > 0 && last_step_ >= window_steps_) {
    const std::uint64_t first = last_step_ - window_steps_;
    std::size_t h = 0;
    while (h < history_steps_.size() && history_steps_[h] < first) ++h;
    out_.history.erase(out_.history.begin(), out_.history.begin() + static_cast<std::ptrdiff_t>(h));
    history_steps_.erase(history_steps_.begin(), history_steps_.begin() + static_cast<std::ptrdiff_t>(h));
  }
  return std::move(out_);
}

}  // namespace pdamp::study
