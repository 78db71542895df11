#include "pdamp/core/text.hpp"

#include <cstdio>

namespace pdamp {

namespace {
std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

// Cuts at most `n` bytes without splitting a UTF-8 sequence.
std::size_t utf8_cut(std::string_view s, std::size_t n) {
  if (n >= s.size()) return s.size();
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xc0) == 0x80) --n;
  return n;
}
// Absolute paths (a '/' at the start of the text or after a space or '(') cut to their last two
// components: "/home/u/cases/plate/case.toml:3:" becomes ".../plate/case.toml:3:". A path
// ends at ':', ' ', ',', ')' or ';'. Used only when a line is too long.
std::string shorten_paths(std::string_view e) {
  std::string out;
  out.reserve(e.size());
  std::size_t i = 0;
  while (i < e.size()) {
    const bool starts = e[i] == '/' && (i == 0 || e[i - 1] == ' ' || e[i - 1] == '(');
    if (!starts) {
      out += e[i++];
      continue;
    }
    std::size_t end = i;
    while (end < e.size() && std::string_view(": ,);").find(e[end]) == std::string_view::npos) ++end;
    const std::string_view path = e.substr(i, end - i);
    const std::size_t last = path.rfind('/');
    const std::size_t before = last == 0 ? std::string_view::npos : path.rfind('/', last - 1);
    if (before != std::string_view::npos && before > 0) {
      out += "...";
      out += path.substr(before);
    } else {
      out += path;
    }
    i = end;
  }
  return out;
}
}  // namespace

std::string echo(std::string_view text, std::size_t max) {
  std::string e = escape(text);
  if (e.size() <= max) return e;
  const std::size_t keep = max > 3 ? max - 3 : 0;
  e.resize(utf8_cut(e, keep));
  return e + "...";
}

std::string one_line(std::string_view message, std::size_t max) {
  std::string e = escape(message);
  if (e.size() <= max) return e;
  e = shorten_paths(e);
  if (e.size() <= max) return e;
  constexpr std::string_view gap = " ... ";
  const std::size_t room = max > gap.size() ? max - gap.size() : 0;
  const std::size_t tail = room / 3, head = room - tail;
  std::size_t from = e.size() - tail;
  while (from < e.size() && (static_cast<unsigned char>(e[from]) & 0xc0) == 0x80) ++from;
  return e.substr(0, utf8_cut(e, head)) + std::string(gap) + e.substr(from);
}

}  // namespace pdamp
