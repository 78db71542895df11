#include "pdamp/io/units.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace pdamp::io {

namespace {

constexpr std::array<std::string_view, 22> kUnits = {
    "s",       "m",      "kg",        "N",         "Pa",     "W",          "J",    "Hz",
    "dB",      "rad",    "percent",   "m_per_s",   "m_per_s2", "kg_per_m3", "N_s_per_m", "m_per_N",
    "m_per_s2_per_N", "s2", "kg_m2",  "per_s",     "N_per_m", "rad_per_s",
};

// Parts of a name that are units in some other spelling (compared without case), or "1".
constexpr std::array<std::string_view, 22> kUnitLike = {
    "1",  "s",  "m",   "kg",      "n",       "pa",      "w",   "j",  "hz",  "db",     "rad",
    "percent", "pct", "m2", "m3", "s2", "kgm2", "kgm3", "ns", "seconds", "second", "unit",
};

std::string lower(std::string_view s) {
  std::string o(s);
  for (char& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

}  // namespace

std::span<const std::string_view> unit_suffixes() { return kUnits; }

std::string_view unit_of(std::string_view name) {
  std::string_view best;
  for (std::string_view u : kUnits)
    if (name.size() > u.size() + 1 && name.ends_with(u) && name[name.size() - u.size() - 1] == '_' &&
        u.size() > best.size())
      best = u;
  return best;
}

std::string name_problem(std::string_view name) {
  if (name.empty()) return "empty name";
  const std::string_view unit = unit_of(name);
  const std::string_view stem = unit.empty() ? name : name.substr(0, name.size() - unit.size() - 1);
  std::size_t start = 0;
  while (start <= stem.size()) {
    const std::size_t end = std::min(stem.find('_', start), stem.size());
    const std::string part = lower(stem.substr(start, end - start));
    if (std::find(kUnitLike.begin(), kUnitLike.end(), part) != kUnitLike.end()) {
      if (part == "1") return "'_1' on a dimensionless quantity (write no suffix)";
      std::string why("'");
      why.append(stem.substr(start, end - start)).append("' is a unit not at the end of the name, or not in its one spelling");
      return why;
    }
    start = end + 1;
  }
  return "";
}

}  // namespace pdamp::io

namespace pdamp::io {

std::string marked(std::string_view name, std::string_view marker) {
  const std::string_view unit = unit_of(name);
  const std::string_view stem = unit.empty() ? name : name.substr(0, name.size() - unit.size() - 1);
  std::string out(stem);
  out.append("_").append(marker);
  return with_unit(out, unit);
}

std::string with_unit(std::string_view name, std::string_view unit) {
  std::string out(name);
  if (!unit.empty()) out.append("_").append(unit);
  return out;
}

}  // namespace pdamp::io
