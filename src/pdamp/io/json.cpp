#include "pdamp/io/json.hpp"

#include <fmt/format.h>

#include <cmath>

namespace pdamp::io {

std::string JsonWriter::escape(std::string_view s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) o += fmt::format("\\u{:04x}", c);
        else o += c;
    }
  }
  return o + "\"";
}

// A line break and the indentation of the current depth.
void JsonWriter::new_line() {
  out_ += '\n';
  out_.append(static_cast<std::size_t>(2 * depth_), ' ');
}

void JsonWriter::key(std::string_view k) {
  if (!first_) out_ += ",";
  new_line();
  if (!k.empty()) out_ += escape(k) + ": ";
  first_ = false;
}

JsonWriter& JsonWriter::begin_object(std::string_view k) {
  if (depth_ > 0 || !out_.empty()) key(k);
  out_ += "{";
  ++depth_;
  first_ = true;
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  --depth_;
  new_line();
  out_ += "}";
  first_ = false;
  if (depth_ == 0) out_ += "\n";
  return *this;
}

JsonWriter& JsonWriter::begin_array(std::string_view k) {
  key(k);
  out_ += "[";
  ++depth_;
  first_ = true;
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  --depth_;
  new_line();
  out_ += "]";
  first_ = false;
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, double v) {
  key(k);
  out_ += std::isfinite(v) ? fmt::format("{}", v) : std::string("null");
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, long long v) {
  key(k);
  out_ += fmt::format("{}", v);
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, bool v) {
  key(k);
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, std::string_view v) {
  key(k);
  out_ += escape(v);
  return *this;
}

}  // namespace pdamp::io
