#include "pdamp/fem/mesh/nastran_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "pdamp/core/error.hpp"

namespace pdamp::fem::mesh::nastran {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

bool is_blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return is_space(c); });
}

// Columns [from, from + width) of a fixed-format line, trimmed (empty past the end).
std::string_view columns(std::string_view line, std::size_t from, std::size_t width) {
  if (from >= line.size()) return {};
  return trim(line.substr(from, std::min(width, line.size() - from)));
}

bool starts_with_word(std::string_view s, std::string_view word) {
  if (s.size() < word.size()) return false;
  for (std::size_t i = 0; i < word.size(); ++i)
    if (upper(s[i]) != word[i]) return false;
  return s.size() == word.size() || !(is_alpha(s[word.size()]) || is_digit(s[word.size()]));
}

// The field that decides what a line is: columns 1-8, or the text before the first comma.
std::string_view first_field(std::string_view line) {
  const std::size_t comma = line.find(',');
  if (comma != std::string_view::npos) return trim(line.substr(0, comma));
  return columns(line, 0, 8);
}

bool is_continuation(std::string_view first) { return first.empty() || first[0] == '+' || first[0] == '*'; }

}  // namespace

bool parse_integer(std::string_view s, long long& value) {
  if (s.empty() || s.size() > 18) return false;
  std::size_t i = 0;
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    i = 1;
  }
  if (i == s.size()) return false;
  for (std::size_t j = i; j < s.size(); ++j)
    if (!is_digit(s[j])) return false;
  long long v = 0;
  const auto r = std::from_chars(s.data() + i, s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return false;
  value = negative ? -v : v;
  return true;
}

const char* parse_real(std::string_view s, double& value) {
  // Normalised copy for from_chars: mantissa, then 'e' and the exponent.
  char buf[80];
  if (s.empty()) return "blank";
  if (s.size() > 64) return "too long to be a number";
  std::size_t i = 0, n = 0;
  if (s[i] == '+' || s[i] == '-') {
    if (s[i] == '-') buf[n++] = '-';
    ++i;
  }
  std::size_t digits = 0;
  while (i < s.size() && is_digit(s[i])) buf[n++] = s[i++], ++digits;
  bool point = false;
  if (i < s.size() && s[i] == '.') {
    point = true;
    buf[n++] = s[i++];
    while (i < s.size() && is_digit(s[i])) buf[n++] = s[i++], ++digits;
  }
  if (digits == 0) return "not a number";
  if (i < s.size()) {
    const char c = upper(s[i]);
    if (c == 'E' || c == 'D') {
      ++i;
    } else if (c == '+' || c == '-') {
      if (!point) return "not a number (an implied exponent needs a decimal point: 1.-3, not 1-3)";
    } else {
      return "not a number";
    }
    buf[n++] = 'e';
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) buf[n++] = s[i++];
    std::size_t exp_digits = 0;
    while (i < s.size() && is_digit(s[i])) buf[n++] = s[i++], ++exp_digits;
    if (exp_digits == 0 || i != s.size()) return "bad exponent (allowed: 1.E-3, 1.0D-3 or Nastran's implied 1.-3)";
  }
  double v = 0;
  const auto r = std::from_chars(buf, buf + n, v);
  if (r.ec != std::errc() || r.ptr != buf + n) return "out of the range of a double";
  if (!std::isfinite(v)) return "out of the range of a double";
  value = v;
  return nullptr;
}

FieldKind classify(std::string_view s) {
  if (s.empty()) return FieldKind::Blank;
  long long i = 0;
  if (parse_integer(s, i)) return FieldKind::Integer;
  double d = 0;
  if (parse_real(s, d) == nullptr) return FieldKind::Real;
  if (is_alpha(s[0])) return FieldKind::String;
  return FieldKind::Invalid;
}

std::string field_label(int k) {
  if (k < 8) return fmt::format("field {}", k + 2);
  return fmt::format("field {} of continuation {}", k % 8 + 2, k / 8);
}

CardSplitter::CardSplitter(std::string_view text, std::string_view file_name, int first_line)
    : text_(text), file_(file_name), line_(first_line) {}

void CardSplitter::fail(int line, const std::string& what) const {
  throw InputError(fmt::format("{}:{}: {}", file_, line, what));
}

bool CardSplitter::read_line(std::size_t from, int number, Line& line) {
  if (from >= text_.size()) return false;
  const std::size_t nl = text_.find('\n', from);
  const std::size_t stop = nl == std::string_view::npos ? text_.size() : nl;
  std::string_view raw = text_.substr(from, stop - from);
  line.end = nl == std::string_view::npos ? text_.size() : nl + 1;
  line.number = number;
  const std::size_t dollar = raw.find('$');
  if (dollar != std::string_view::npos) raw = raw.substr(0, dollar);
  while (!raw.empty() && (raw.back() == '\r' || raw.back() == ' ')) raw.remove_suffix(1);
  if (raw.find('\t') != std::string_view::npos) {
    std::string& e = expanded_.emplace_back();
    for (char c : raw) {
      if (c == '\t') e.append(8 - e.size() % 8, ' ');
      else e.push_back(c);
    }
    raw = e;
  }
  line.text = raw;
  return true;
}

std::string_view CardSplitter::include_name(Line& line, Card& card) {
  std::string_view rest = trim(line.text.substr(std::min<std::size_t>(7, line.text.size())));
  if (rest.empty()) fail(line.number, "INCLUDE: no file name (write INCLUDE 'file.bdf')");
  const char q = rest[0];
  if (q != '\'' && q != '"') {
    const std::size_t sp = rest.find(' ');
    card.text = std::string(rest.substr(0, sp));
    return card.text;
  }
  rest.remove_prefix(1);
  card.text.clear();
  for (;;) {
    const std::size_t close = rest.find(q);
    if (close != std::string_view::npos) {
      card.text.append(rest.substr(0, close));
      break;
    }
    card.text.append(rest);
    // The quoted name runs on: the next line continues it.
    Line more;
    if (!read_line(pos_, line_, more)) fail(line.number, "INCLUDE: the quoted file name is not closed");
    pos_ = more.end;
    line_ = more.number + 1;
    rest = trim(more.text);
  }
  if (trim(card.text).empty()) fail(line.number, "INCLUDE: empty file name");
  return card.text;
}

void CardSplitter::append_fields(const Line& line, bool first, Card& card, std::string_view& mark) {
  const std::string_view text = line.text;
  const auto pad = [&](std::size_t multiple) {
    while (card.fields.size() % multiple != 0) card.fields.push_back({{}, line.number});
  };
  if (text.find(',') != std::string_view::npos) {
    tokens_.clear();
    std::size_t from = 0;
    for (;;) {
      const std::size_t comma = text.find(',', from);
      tokens_.push_back(trim(text.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
      if (comma == std::string_view::npos) break;
      from = comma + 1;
    }
    const bool large = first ? (!tokens_[0].empty() && tokens_[0].back() == '*') : (!tokens_[0].empty() && tokens_[0][0] == '*');
    const std::size_t per_line = large ? 4 : 8;
    if (tokens_.size() > per_line + 2)
      fail(line.number, fmt::format("{}: a free-field {} line has {} fields; at most {} (name or continuation mark, {} "
                                    "data fields, continuation mark)",
                                    card.name, large ? "large-field" : "small-field", tokens_.size(), per_line + 2,
                                    per_line));
    pad(per_line);
    for (std::size_t i = 1; i <= per_line; ++i)
      card.fields.push_back({i < tokens_.size() ? tokens_[i] : std::string_view{}, line.number});
    mark = tokens_.size() == per_line + 2 ? tokens_[per_line + 1] : std::string_view{};
    return;
  }
  const std::string_view head = columns(text, 0, 8);
  const bool large = first ? (!head.empty() && head.back() == '*') : (!head.empty() && head[0] == '*');
  const std::string_view body = text.substr(0, std::min<std::size_t>(text.size(), 80));
  if (large) {
    pad(4);
    for (std::size_t i = 0; i < 4; ++i) card.fields.push_back({columns(body, 8 + 16 * i, 16), line.number});
  } else {
    pad(8);
    for (std::size_t i = 0; i < 8; ++i) card.fields.push_back({columns(body, 8 + 8 * i, 8), line.number});
  }
  mark = columns(body, 72, 8);
}

bool CardSplitter::next(Card& card) {
  card.fields.clear();
  card.name.clear();
  card.text.clear();
  expanded_.clear();
  Line line;
  for (;;) {
    if (!read_line(pos_, line_, line)) return false;
    pos_ = line.end;
    line_ = line.number + 1;
    if (!is_blank(line.text)) break;
  }
  card.line = line.number;
  const std::string_view t = line.text;
  if (!t.empty() && !is_space(t[0])) {
    if (starts_with_word(t, "INCLUDE")) {
      card.name = "INCLUDE";
      include_name(line, card);
      return true;
    }
    if (starts_with_word(t, "ENDDATA")) {
      card.name = "ENDDATA";
      return true;
    }
    if (starts_with_word(t, "BEGIN"))
      fail(line.number, "BEGIN inside the bulk data (a second BEGIN BULK, a superelement BEGIN SUPER, or an included "
                        "file with its own executive control); allowed: one BEGIN BULK, in the main file");
  }
  const std::string_view head = first_field(t);
  if (is_continuation(head))
    fail(line.number, fmt::format("continuation line '{}' with no card before it", trim(t.substr(0, std::min<std::size_t>(t.size(), 24)))));
  std::string_view name = head;
  if (name.back() == '*') name.remove_suffix(1);
  if (!name.empty() && name[0] == '=')
    fail(line.number, "replicated card ('=', '=='): not supported; write the cards out in full");
  bool valid = !name.empty() && name.size() <= 8 && is_alpha(name[0]);
  for (char c : name) valid = valid && (is_alpha(c) || is_digit(c));
  if (!valid)
    fail(line.number, fmt::format("'{}' is not a card name (allowed: up to 8 letters and digits, starting with a letter; "
                                  "executive or case control without BEGIN BULK?)",
                                  head));
  for (char c : name) card.name.push_back(upper(c));
  std::string_view mark;
  int mark_line = line.number;
  append_fields(line, true, card, mark);
  for (;;) {
    Line peek;
    std::size_t at = pos_;
    int number = line_;
    bool found = false;
    while (read_line(at, number, peek)) {
      at = peek.end;
      number = peek.number + 1;
      if (!is_blank(peek.text)) {
        found = true;
        break;
      }
    }
    if (!found) break;
    const std::string_view pt = peek.text;
    if (!pt.empty() && !is_space(pt[0]) && (starts_with_word(pt, "INCLUDE") || starts_with_word(pt, "ENDDATA"))) break;
    if (!is_continuation(first_field(pt))) break;
    pos_ = at;
    line_ = number;
    append_fields(peek, false, card, mark);
    mark_line = peek.number;
  }
  if (!mark.empty())
    fail(mark_line, fmt::format("{}: field 10 holds the continuation mark '{}' but no continuation line follows "
                                "(missing continuation)",
                                card.name, mark));
  return true;
}

}  // namespace pdamp::fem::mesh::nastran
