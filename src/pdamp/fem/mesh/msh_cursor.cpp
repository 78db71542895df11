#include "pdamp/fem/mesh/msh_cursor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "pdamp/core/error.hpp"

namespace pdamp::fem::mesh {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

std::string What::str() const { return has_tag ? fmt::format(fmt::runtime(text), tag) : std::string(text); }

std::string MshCursor::where() const {
  const std::string section = section_.empty() ? std::string() : fmt::format(" ${}:", section_);
  if (binary_) return fmt::format("{}: byte {}:{}", file_, mark_, section);
  const auto line = 1 + std::count(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(std::min(mark_, data_.size())), '\n');
  return fmt::format("{}:{}:{}", file_, line, section);
}

void MshCursor::fail(std::string_view message) const { throw InputError(fmt::format("{} {}", where(), message)); }

bool MshCursor::at_end() {
  while (pos_ < data_.size() && is_space(data_[pos_])) ++pos_;
  return pos_ >= data_.size();
}

std::string_view MshCursor::token(What what) {
  if (at_end()) {
    mark_ = data_.size();
    fail(fmt::format("the file ends where {} was expected", what.str()));
  }
  mark_ = pos_;
  const std::size_t start = pos_;
  while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
  return data_.substr(start, pos_ - start);
}

void MshCursor::rest_of_line() {
  while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  if (pos_ < data_.size()) ++pos_;
}

std::string MshCursor::quoted(What what) {
  while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t')) ++pos_;
  mark_ = pos_;
  if (pos_ >= data_.size() || data_[pos_] != '"') fail(fmt::format("expected {} in double quotes", what.str()));
  const std::size_t start = ++pos_;
  while (pos_ < data_.size() && data_[pos_] != '"' && data_[pos_] != '\n') ++pos_;
  if (pos_ >= data_.size() || data_[pos_] != '"') fail(fmt::format("{} has no closing quote on its line", what.str()));
  return std::string(data_.substr(start, pos_++ - start));
}

bool MshCursor::skip_past(std::string_view text) {
  const std::size_t at = data_.find(text, pos_);
  if (at == std::string_view::npos) return false;
  pos_ = at + text.size();
  return true;
}

const char* MshCursor::need(std::size_t bytes, const What& what) {
  mark_ = pos_;
  if (data_.size() - pos_ < bytes) fail(fmt::format("the file ends where {} was expected", what.str()));
  const char* p = data_.data() + pos_;
  pos_ += bytes;
  return p;
}

std::int32_t MshCursor::binary_int(What what) {
  std::int32_t v;
  std::memcpy(&v, need(4, what), 4);
  return v;
}

long long MshCursor::integer(What what) {
  if (binary_) return binary_int(what);
  const std::string_view t = token(what);
  long long v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) fail(fmt::format("{} must be an integer, found '{}'", what.str(), t));
  return v;
}

std::uint64_t MshCursor::size(What what) {
  if (binary_) {
    const char* p = need(static_cast<std::size_t>(size_bytes_), what);
    if (size_bytes_ == 4) {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    return v;
  }
  const std::string_view t = token(what);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size())
    fail(fmt::format("{} must be a whole number >= 0, found '{}'", what.str(), t));
  return v;
}

double MshCursor::real(What what) {
  double v = 0.0;
  if (binary_) {
    std::memcpy(&v, need(8, what), 8);
  } else {
    const std::string_view t = token(what);
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size()) fail(fmt::format("{} must be a number, found '{}'", what.str(), t));
  }
  if (!std::isfinite(v)) fail(fmt::format("{} is not a finite number", what.str()));
  return v;
}

}  // namespace pdamp::fem::mesh
