#pragma once
// The state of a computation as bytes, and back: what a checkpoint of a point in progress holds.
// Every value is written as its exact bit pattern (little-endian 64-bit words; byte arrays as
// they are), so a state read back is bitwise the one written and a run continued from it takes
// the same arithmetic as one never interrupted. No file I/O here: the physics modules export and
// import their state through these, the writer (io, apps) stores the bytes.
// A reader that runs out of bytes, or finds a count or a tag it does not expect, throws
// pdamp::Error: a state of another layout is refused, never half-read.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "pdamp/core/error.hpp"
#include "pdamp/core/vec3.hpp"

namespace pdamp {

class StateWriter {
 public:
  void u64(std::uint64_t v) {
    char b[8];
    for (int k = 0; k < 8; ++k) b[k] = static_cast<char>((v >> (8 * k)) & 0xffu);
    out_.append(b, 8);
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void flag(bool v) { u64(v ? 1u : 0u); }
  void vec3(const Vec3& v) {
    f64(v.x);
    f64(v.y);
    f64(v.z);
  }
  // A tag word that the reader checks: catches a state read with another layout early.
  void tag(std::string_view name) { u64(tag_word(name)); }
  void f64s(const std::vector<double>& v) {
    u64(v.size());
    for (double x : v) f64(x);
  }
  void f64s(const double* v, std::size_t n) {
    u64(n);
    for (std::size_t i = 0; i < n; ++i) f64(v[i]);
  }
  void vec3s(const std::vector<Vec3>& v) {
    u64(v.size());
    for (const Vec3& x : v) vec3(x);
  }
  void u32s(const std::vector<std::uint32_t>& v) {
    u64(v.size());
    for (std::uint32_t x : v) u64(x);
  }
  void bytes(const std::vector<std::uint8_t>& v) {
    u64(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), v.size());
  }
  const std::string& str() const { return out_; }
  std::string take() { return std::move(out_); }

  static std::uint64_t tag_word(std::string_view name) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    for (char c : name) {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ull;
    }
    return h;
  }

 private:
  std::string out_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view in) : in_(in) {}
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in_[pos_ + k])) << (8 * k);
    pos_ += 8;
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  bool flag() { return u64() != 0; }
  Vec3 vec3() {
    Vec3 v;
    v.x = f64();
    v.y = f64();
    v.z = f64();
    return v;
  }
  void tag(std::string_view name) {
    if (u64() != StateWriter::tag_word(name))
      throw Error(fmt::format("state: section '{}' not where expected (a state of another layout)", name));
  }
  // A count that must be `expected` (the size of what the state is read into).
  void count(std::uint64_t expected, std::string_view what) {
    const std::uint64_t n = u64();
    if (n != expected) throw Error(fmt::format("state: {} holds {} entries, expected {}", what, n, expected));
  }
  std::vector<double> f64s() {
    std::vector<double> v(length(8));
    for (double& x : v) x = f64();
    return v;
  }
  void f64s(double* v, std::size_t n, std::string_view what) {
    count(n, what);
    for (std::size_t i = 0; i < n; ++i) v[i] = f64();
  }
  std::vector<Vec3> vec3s() {
    std::vector<Vec3> v(length(24));
    for (Vec3& x : v) x = vec3();
    return v;
  }
  std::vector<std::uint32_t> u32s() {
    std::vector<std::uint32_t> v(length(8));
    for (std::uint32_t& x : v) {
      const std::uint64_t w = u64();
      if (w > 0xffffffffu) throw Error("state: a 32-bit entry out of range");
      x = static_cast<std::uint32_t>(w);
    }
    return v;
  }
  std::vector<std::uint8_t> bytes() {
    const std::size_t n = length(1);
    std::vector<std::uint8_t> v(n);
    if (n > 0) std::memcpy(v.data(), in_.data() + pos_, n);
    pos_ += n;
    return v;
  }
  bool done() const { return pos_ == in_.size(); }
  void finish() const {
    if (!done()) throw Error(fmt::format("state: {} bytes left over (a state of another layout)", in_.size() - pos_));
  }

 private:
  void need(std::size_t n) const {
    if (in_.size() - pos_ < n) throw Error("state: shorter than its layout (truncated, or another layout)");
  }
  // A count of entries of `size` bytes each that the remaining bytes can hold.
  std::size_t length(std::size_t size) {
    const std::uint64_t n = u64();
    if (n > (in_.size() - pos_) / size) throw Error("state: an array longer than the state (truncated?)");
    return static_cast<std::size_t>(n);
  }
  std::string_view in_;
  std::size_t pos_ = 0;
};

}  // namespace pdamp
