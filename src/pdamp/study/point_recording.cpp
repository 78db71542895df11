#include "pdamp/study/point_recording.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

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
  if (request_.history && step % request_.history_every == 0) {
    history_.push_back(sample(s));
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
    frames_.push_back(std::move(f));
  }
  // The rolling window: drop what fell out of the last window_steps_ steps.
  if (window_steps_ > 0 && step >= window_steps_) {
    const std::uint64_t first = step - window_steps_;
    while (!history_steps_.empty() && history_steps_.front() < first) history_.pop_front(), history_steps_.pop_front();
    while (!frames_.empty() && frames_.front().step < first) frames_.pop_front();
  }
}

PointRecording PointRecorder::take() {
  out_.history.assign(std::make_move_iterator(history_.begin()), std::make_move_iterator(history_.end()));
  out_.frames.assign(std::make_move_iterator(frames_.begin()), std::make_move_iterator(frames_.end()));
  history_.clear();
  history_steps_.clear();
  frames_.clear();
  return std::move(out_);
}

}  // namespace pdamp::study
