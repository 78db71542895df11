#include "pdamp/fem/mesh/nastran_card_view.hpp"

#include <fmt/format.h>

#include "pdamp/core/error.hpp"

namespace pdamp::fem::mesh::nastran {

void fail_field(const std::string& file, int line, std::string_view card, int k, std::string_view name,
                std::string_view what) {
  throw InputError(fmt::format("{}:{}: {} {} ({}): {}", file, line, card, field_label(k), name, what));
}

void fail_card(const std::string& file, int line, std::string_view card, std::string_view what) {
  throw InputError(fmt::format("{}:{}: {}: {}", file, line, card, what));
}

int CardView::used() const {
  int n = size();
  while (n > 0 && blank(n - 1)) --n;
  return n;
}

void CardView::fail(int k, std::string_view name, std::string_view what) const {
  fail_field(file_, line(k), card_.name, k, name, what);
}

void CardView::fail_card(std::string_view what) const { nastran::fail_card(file_, card_.line, card_.name, what); }

void CardView::fail_missing(int k, std::string_view name, std::string_view allowed) const {
  if (k >= size() && k >= 8)
    fail(k, name, fmt::format("missing: the card needs continuation line {} (allowed: {})", k / 8, allowed));
  fail(k, name, fmt::format("blank (allowed: {})", allowed));
}

long long CardView::integer(int k, const char* name, const char* allowed) const {
  const std::string_view t = text(k);
  if (t.empty()) fail_missing(k, name, allowed);
  long long v = 0;
  if (!parse_integer(t, v)) fail(k, name, fmt::format("'{}' is not an integer (allowed: {})", t, allowed));
  return v;
}

long long CardView::integer_or(int k, const char* name, long long fallback, const char* allowed) const {
  return blank(k) ? fallback : integer(k, name, allowed);
}

Ref CardView::ref(int k, const char* name, const char* what) const {
  const std::string allowed = fmt::format("{} > 0", what);
  const long long v = integer(k, name, allowed.c_str());
  if (v <= 0 || v > 999999999) fail(k, name, fmt::format("{} (allowed: {} up to 999999999)", v, allowed));
  return {v, k, line(k)};
}

Ref CardView::ref_or(int k, const char* name, long long fallback, const char* what) const {
  if (blank(k)) return {fallback, k, line(k)};
  return ref(k, name, what);
}

double CardView::real(int k, const char* name, const char* allowed) const {
  const std::string_view t = text(k);
  if (t.empty()) fail_missing(k, name, allowed);
  double v = 0;
  if (const char* why = parse_real(t, v)) fail(k, name, fmt::format("'{}': {} (allowed: {})", t, why, allowed));
  return v;
}

double CardView::real_or(int k, const char* name, double fallback, const char* allowed) const {
  return blank(k) ? fallback : real(k, name, allowed);
}

ComponentMask CardView::components(int k, const char* name, bool blank_allowed) const {
  const std::string_view t = text(k);
  const char* allowed = "distinct digits 1-6, e.g. 123456";
  if (t.empty()) {
    if (blank_allowed) return 0;
    fail_missing(k, name, allowed);
  }
  ComponentMask m = 0;
  for (char c : t) {
    if (c < '1' || c > '6') {
      if (c == '0' && t.size() == 1 && blank_allowed) return 0;
      fail(k, name, fmt::format("'{}' is not a component list (allowed: {})", t, allowed));
    }
    const ComponentMask bit = 1u << (c - '1');
    if (m & bit) fail(k, name, fmt::format("'{}' names component {} twice (allowed: {})", t, c, allowed));
    m |= bit;
  }
  return m;
}

std::string CardView::word(int k) const {
  std::string s(text(k));
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

void CardView::require_blank(int k, const char* name, std::string_view why) const {
  if (!blank(k)) fail(k, name, fmt::format("'{}': not supported ({})", text(k), why));
}

void CardView::require_zero(int k, const char* name, std::string_view why) const {
  if (blank(k)) return;
  const double v = real(k, name, "a number");
  if (v != 0.0) fail(k, name, fmt::format("{:g}: not supported ({})", v, why));
}

}  // namespace pdamp::fem::mesh::nastran
