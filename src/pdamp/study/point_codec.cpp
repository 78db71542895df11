#include "pdamp/study/point_codec.hpp"

#include <bit>
#include <cstdint>
#include <cstring>

#include "pdamp/core/error.hpp"

namespace pdamp::study {

// A field added to a result struct must be added to its list below (and kPointCodecVersion
// bumped): these sizes (x86-64, libstdc++) catch a struct that grew without its codec.
#if defined(__x86_64__) && defined(__GLIBCXX__)
static_assert(sizeof(FrequencyPointResult) == 272,
              "FrequencyPointResult changed: update point_codec.cpp and kPointCodecVersion");
static_assert(sizeof(DamperPointResult) == 272,
              "DamperPointResult changed: update point_codec.cpp and kPointCodecVersion");
#endif

namespace {

// Writes or reads the same fields in the same order (one list per struct, below).
class Writer {
 public:
  void u64(std::uint64_t v) {
    for (int b = 0; b < 8; ++b) out_.push_back(static_cast<char>((v >> (8 * b)) & 0xffu));
  }
  void operator()(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void operator()(std::uint64_t v) { u64(v); }
  void operator()(bool v) { u64(v ? 1u : 0u); }
  void operator()(int v) { u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  std::uint64_t u64() {
    if (pos_ + 8 > in_.size()) throw Error("point record: payload shorter than its layout (another version?)");
    std::uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in_[pos_ + b])) << (8 * b);
    pos_ += 8;
    return v;
  }
  void operator()(double& v) { v = std::bit_cast<double>(u64()); }
  void operator()(std::uint64_t& v) { v = u64(); }
  void operator()(bool& v) { v = u64() != 0; }
  void operator()(int& v) { v = static_cast<int>(static_cast<std::int64_t>(u64())); }
  void finish() const {
    if (pos_ != in_.size()) throw Error("point record: payload longer than its layout (another version?)");
  }

 private:
  std::string_view in_;
  std::size_t pos_ = 0;
};

template <typename A>
void fields(A& a, dem::Dissipation& d) {
  a(d.normal_damping);
  a(d.tangential_damping);
  a(d.friction_slip);
  a(d.rolling);
}

template <typename A>
void fields(A& a, HarmonicValue& h) {
  a(h.amplitude);
  a(h.phase);
}

template <typename A>
void fields(A& a, FrequencyPointResult& r) {
  a(r.frequency);
  a(r.amplitude);
  a(r.settled);
  a(r.linear);
  a(r.cycles);
  a(r.dt);
  a(r.steps);
  PointEnergy& e = r.energy;
  a(e.input_work);
  a(e.structural_damping);
  fields(a, e.particle_particle);
  fields(a, e.particle_wall);
  a(e.exchange_work);
  a(e.dashpot);
  a(e.balance_residual);
  a(e.block_time);
  for (ResponseMeasure& m : r.responses) {
    fields(a, m.displacement);
    fields(a, m.velocity);
    fields(a, m.acceleration);
    a(m.peak_displacement);
    a(m.rms_displacement);
  }
  a(r.blocks);
  for (double& v : r.displacement_spread) a(v);
  a(r.settle_change);
  a(r.damping.loss_factor);
  a(r.damping.damper_loss_factor);
  a(r.damping.equivalent_viscous_ratio);
  a(r.damping.mode);
  a(r.damping.effective_mass);
  a(r.damping.effective_damping);
}

template <typename A>
void fields(A& a, DamperPointResult& r) {
  a(r.drive.amplitude);
  a(r.drive.frequency);
  a(r.fill_seed);
  a(r.acceleration_ratio);
  a(r.dt);
  a(r.steps_per_cycle);
  a(r.dissipated_power);
  a(r.drive_power);
  a(r.force_amplitude);
  a(r.force_phase);
  a(r.effective_mass);
  a(r.effective_mass_ratio);
  a(r.effective_damping);
  a(r.loss_factor);
  a(r.mean_force.x);
  a(r.mean_force.y);
  a(r.mean_force.z);
  fields(a, r.dissipation_pp);
  fields(a, r.dissipation_pw);
  a(r.balance_residual);
  a(r.max_overlap_ratio);
  a(r.settled);
  a(r.cycles);
  std::uint64_t blocks = r.blocks;
  a(blocks);
  r.blocks = static_cast<std::size_t>(blocks);
  a(r.block_cycles);
  a(r.relative_change);
  a(r.power_standard_error);
  a(r.force_amplitude_standard_error);
}

}  // namespace

std::string encode_point(const FrequencyPointResult& r) {
  Writer w;
  w.u64(r.responses.size());
  w.u64(r.displacement_spread.size());
  FrequencyPointResult copy = r;
  fields(w, copy);
  return w.take();
}

FrequencyPointResult decode_frequency_point(std::string_view bytes) {
  Reader rd(bytes);
  FrequencyPointResult r;
  const std::uint64_t n = rd.u64(), spread = rd.u64();
  if (n > bytes.size() / 8 || spread > bytes.size() / 8)
    throw Error("point record: response count beyond its length (corrupt)");
  r.responses.resize(static_cast<std::size_t>(n));
  r.displacement_spread.resize(static_cast<std::size_t>(spread));
  fields(rd, r);
  rd.finish();
  return r;
}

std::string encode_point(const DamperPointResult& r) {
  Writer w;
  DamperPointResult copy = r;
  fields(w, copy);
  return w.take();
}

DamperPointResult decode_drive_point(std::string_view bytes) {
  Reader rd(bytes);
  DamperPointResult r;
  fields(rd, r);
  rd.finish();
  return r;
}

}  // namespace pdamp::study
