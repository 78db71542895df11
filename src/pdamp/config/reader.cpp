#include "pdamp/config/reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "pdamp/config/schema.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/text.hpp"

namespace pdamp::config {

struct Document {
  std::string filename;
  toml::table root;
  toml::table resolved;
};

namespace {

std::string join(std::string_view a, std::string_view b) {
  if (a.empty()) return std::string(b);
  return fmt::format("{}.{}", a, b);
}

std::string line_prefix(const std::string& file, const toml::node* n) {
  if (n != nullptr && n->source().begin.line > 0) return fmt::format("{}:{}", file, n->source().begin.line);
  return file;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string unit_suffix(const KeySpec& s) {
  return (s.unit.empty() || s.unit == "1") ? std::string() : fmt::format(" {}", s.unit);
}

bool in_range(const KeySpec& s, double v) {
  if (!std::isfinite(v)) return false;
  if (s.min_exclusive ? !(v > s.min) : !(v >= s.min)) return false;
  if (s.max_exclusive ? !(v < s.max) : !(v <= s.max)) return false;
  return true;
}

bool is_choice(const KeySpec& s, std::string_view v) {
  if (s.choices.empty()) return true;
  std::string_view rest = s.choices;
  while (!rest.empty()) {
    const auto bar = rest.find('|');
    if (rest.substr(0, bar) == v) return true;
    if (bar == std::string_view::npos) break;
    rest.remove_prefix(bar + 1);
  }
  return false;
}

// An integer against the record's range, compared as an integer: a double holds integers exactly
// only up to 2^53, and the range of a seed is [0, 9e18]. The bounds of integer keys are whole
// numbers; a bound beyond the int64 range is no bound.
bool integer_in_range(const KeySpec& s, std::int64_t v) {
  constexpr double big = 9.2e18;  // below 2^63 = 9.223e18
  if (s.min > -big) {
    const auto lo = static_cast<std::int64_t>(std::ceil(s.min));
    if (s.min_exclusive ? !(v > lo) : !(v >= lo)) return false;
  }
  if (s.max < big) {
    const auto hi = static_cast<std::int64_t>(std::floor(s.max));
    if (s.max_exclusive ? !(v < hi) : !(v <= hi)) return false;
  }
  return true;
}

// Checks one value node against its record (type and range); "" when fine, else the problem.
std::string check_value(const KeySpec& s, const toml::node& n) {
  auto number_ok = [&](const toml::node& x, std::string& why) {
    if (!x.is_number()) { why = "expected a number"; return false; }
    const double v = x.value<double>().value_or(NAN);
    if (!in_range(s, v)) {
      why = fmt::format("value {} is out of range; allowed: {}{}", v, range_text(s), unit_suffix(s));
      return false;
    }
    return true;
  };
  std::string why;
  switch (s.type) {
    case ValueType::Real:
      number_ok(n, why);
      break;
    case ValueType::Integer:
      if (!n.is_integer()) {
        why = "expected an integer";
      } else if (const std::int64_t v = *n.value_exact<std::int64_t>(); !integer_in_range(s, v)) {
        why = fmt::format("value {} is out of range; allowed: {}{}", v, range_text(s), unit_suffix(s));
      }
      break;
    case ValueType::Boolean:
      if (!n.is_boolean()) why = "expected true or false";
      break;
    case ValueType::String:
      if (!n.is_string()) why = "expected a string";
      else if (!is_choice(s, *n.value<std::string>()))
        why = fmt::format("'{}' is not allowed; allowed: {}", echo(*n.value<std::string>()), range_text(s));
      break;
    case ValueType::Vec3: {
      const auto* a = n.as_array();
      if (a == nullptr || a->size() != 3) { why = "expected three numbers [x, y, z]"; break; }
      for (const auto& e : *a)
        if (!number_ok(e, why)) break;
      break;
    }
    case ValueType::RealList: {
      if (const auto* a = n.as_array()) {
        if (a->empty()) { why = "expected a number or a non-empty list of numbers"; break; }
        for (const auto& e : *a)
          if (!number_ok(e, why)) break;
      } else {
        number_ok(n, why);
      }
      break;
    }
    case ValueType::Table:
      if (!n.is_table()) why = "expected a table";
      break;
    case ValueType::TableArray:
      if (!n.is_array_of_tables()) why = fmt::format("expected one or more [[{}]] tables", s.path);
      break;
  }
  return why;
}

[[noreturn]] void unknown_key(const Document& doc, const toml::node& n, const std::string& display,
                              const std::string& spec_path) {
  // Suggest the nearest known key at the same level.
  const auto parent = spec_path.substr(0, spec_path.rfind('.') == std::string::npos ? 0 : spec_path.rfind('.'));
  const auto leaf = spec_path.substr(spec_path.rfind('.') == std::string::npos ? 0 : spec_path.rfind('.') + 1);
  std::string best;
  std::size_t best_d = 4;
  std::vector<std::string> siblings;
  for (const auto& s : case_schema()) {
    const std::string_view p = s.path;
    const auto dot = p.rfind('.');
    const std::string_view sp = dot == std::string_view::npos ? std::string_view{} : p.substr(0, dot);
    const std::string_view sl = dot == std::string_view::npos ? p : p.substr(dot + 1);
    if (sp != parent) continue;
    siblings.emplace_back(sl);
    const auto d = edit_distance(leaf, sl);
    if (d < best_d) { best_d = d; best = sl; }
  }
  std::string hint = best.empty() ? fmt::format("known keys here: {}", fmt::join(siblings, ", "))
                                  : fmt::format("did you mean '{}'?", best);
  // Bounded as a whole: a long list of siblings must not push the line past its limit.
  throw InputError(one_line(fmt::format("{}: unknown key '{}'; {}", line_prefix(doc.filename, &n), echo(display), hint)));
}

// Walks the document, checking every key against the schema.
void validate(const Document& doc, const toml::table& t, const std::string& spec_prefix,
              const std::string& display_prefix) {
  for (const auto& [k, v] : t) {
    const std::string spec_path = join(spec_prefix, k.str());
    const std::string display = join(display_prefix, k.str());
    const KeySpec* s = find_key(spec_path);
    if (s == nullptr) {
      if (const RetiredKey* r = find_retired_key(spec_path))
        throw InputError(fmt::format("{}: {}: is no longer read; {}", line_prefix(doc.filename, &v), echo(display),
                                     r->replacement));
      unknown_key(doc, v, display, spec_path);
    }
    if (const std::string why = check_value(*s, v); !why.empty())
      throw InputError(fmt::format("{}: {}: {}", line_prefix(doc.filename, &v), echo(display), why));
    if (s->type == ValueType::Table) {
      validate(doc, *v.as_table(), spec_path, display);
    } else if (s->type == ValueType::TableArray) {
      std::size_t i = 0;
      for (const auto& e : *v.as_array())
        validate(doc, *e.as_table(), spec_path, fmt::format("{}[{}]", display, i++));
    }
  }
}

toml::node_view<const toml::node> parse_default(const KeySpec& s, toml::table& holder) {
  holder = toml::parse(fmt::format("v = {}", s.default_toml));
  return toml::node_view<const toml::node>(holder.get("v"));
}

}  // namespace

Section::Section(std::shared_ptr<Document> doc, const toml::table* table, toml::table* resolved,
                 std::string spec_path, std::string display_path)
    : doc_(std::move(doc)), table_(table), resolved_(resolved), spec_path_(std::move(spec_path)),
      display_path_(std::move(display_path)) {}

const std::string& Section::file() const { return doc_->filename; }
const toml::table& Section::resolved_root() const { return doc_->resolved; }

const KeySpec& Section::spec(std::string_view key) const {
  const KeySpec* s = find_key(join(spec_path_, key));
  if (s == nullptr) throw std::logic_error(fmt::format("key '{}' is read but not in the schema", join(spec_path_, key)));
  return *s;
}

const toml::node* Section::node(std::string_view key) const {
  return table_ == nullptr ? nullptr : table_->get(key);
}

std::string Section::where(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr && table_ != nullptr) n = table_;
  return fmt::format("{}: {}", line_prefix(doc_->filename, n), join(display_path_, key));
}

void Section::fail(std::string_view key, std::string_view message) const {
  throw InputError(fmt::format("{}: {}", where(key), message));
}

void Section::fail(std::string_view message) const {
  throw InputError(fmt::format("{}: {}: {}", line_prefix(doc_->filename, table_),
                               display_path_.empty() ? std::string("(top level)") : display_path_, message));
}

bool Section::has(std::string_view key) const { return node(key) != nullptr; }

void Section::record(std::string_view key, const toml::node& value) const {
  if (resolved_ == nullptr) return;
  value.visit([&](const auto& v) { resolved_->insert_or_assign(key, v); });
}

namespace {
// Finds the node for a key: the file's, or the schema default; null when optional and absent.
struct Lookup {
  toml::table holder;
  const toml::node* n = nullptr;
};
}  // namespace

#define PDAMP_LOOKUP(key, required)                                                             \
  const KeySpec& s = spec(key);                                                                 \
  Lookup lk;                                                                                    \
  lk.n = node(key);                                                                             \
  if (lk.n == nullptr) {                                                                        \
    if (s.default_toml.empty())                                                                 \
      throw InputError(fmt::format("{}: {}: required key is missing ({}{}: {})",                \
                                   line_prefix(doc_->filename, table_), join(display_path_, key), \
                                   range_text(s), unit_suffix(s), s.doc));                      \
    if (s.default_toml != "-") lk.n = parse_default(s, lk.holder).node();                       \
  }                                                                                             \
  if (lk.n == nullptr && (required))                                                            \
    throw std::logic_error(fmt::format("key '{}' has no default; read it as optional", s.path));

double Section::real(std::string_view key) const {
  PDAMP_LOOKUP(key, true)
  record(key, *lk.n);
  return lk.n->value<double>().value();
}

std::int64_t Section::integer(std::string_view key) const {
  PDAMP_LOOKUP(key, true)
  record(key, *lk.n);
  return lk.n->value<std::int64_t>().value();
}

bool Section::boolean(std::string_view key) const {
  PDAMP_LOOKUP(key, true)
  record(key, *lk.n);
  return lk.n->value<bool>().value();
}

std::string Section::string(std::string_view key) const {
  PDAMP_LOOKUP(key, true)
  record(key, *lk.n);
  return lk.n->value<std::string>().value();
}

Vec3 Section::vec3(std::string_view key) const {
  PDAMP_LOOKUP(key, true)
  record(key, *lk.n);
  const auto& a = *lk.n->as_array();
  return {a[0].value<double>().value(), a[1].value<double>().value(), a[2].value<double>().value()};
}

std::vector<double> Section::real_list(std::string_view key) const {
  PDAMP_LOOKUP(key, true)
  record(key, *lk.n);
  std::vector<double> out;
  if (const auto* a = lk.n->as_array()) {
    for (const auto& e : *a) out.push_back(e.value<double>().value());
  } else {
    out.push_back(lk.n->value<double>().value());
  }
  return out;
}

std::optional<double> Section::optional_real(std::string_view key) const {
  PDAMP_LOOKUP(key, false)
  if (lk.n == nullptr) return std::nullopt;
  record(key, *lk.n);
  return lk.n->value<double>().value();
}

std::optional<std::int64_t> Section::optional_integer(std::string_view key) const {
  PDAMP_LOOKUP(key, false)
  if (lk.n == nullptr) return std::nullopt;
  record(key, *lk.n);
  return lk.n->value<std::int64_t>().value();
}

std::optional<std::string> Section::optional_string(std::string_view key) const {
  PDAMP_LOOKUP(key, false)
  if (lk.n == nullptr) return std::nullopt;
  record(key, *lk.n);
  return lk.n->value<std::string>().value();
}

std::optional<Vec3> Section::optional_vec3(std::string_view key) const {
  if (!has(key) && spec(key).default_toml == "-") return std::nullopt;
  return vec3(key);
}

std::optional<std::vector<double>> Section::optional_real_list(std::string_view key) const {
  if (!has(key) && spec(key).default_toml == "-") return std::nullopt;
  return real_list(key);
}

#undef PDAMP_LOOKUP

Section Section::table(std::string_view key) const {
  const KeySpec& s = spec(key);
  if (s.type != ValueType::Table) throw std::logic_error(fmt::format("'{}' is not a table", s.path));
  const toml::node* n = node(key);
  if (n == nullptr && s.default_toml.empty())
    throw InputError(fmt::format("{}: {}: required table is missing ({})", line_prefix(doc_->filename, table_),
                                 join(display_path_, key), s.doc));
  toml::table* sub = nullptr;
  if (resolved_ != nullptr) {
    auto [it, inserted] = resolved_->insert(key, toml::table{});
    sub = it->second.as_table();
  }
  return Section(doc_, n == nullptr ? nullptr : n->as_table(), sub, join(spec_path_, key),
                 join(display_path_, key));
}

std::vector<Section> Section::table_array(std::string_view key) const {
  const KeySpec& s = spec(key);
  if (s.type != ValueType::TableArray) throw std::logic_error(fmt::format("'{}' is not a table array", s.path));
  const toml::node* n = node(key);
  std::vector<Section> out;
  if (n == nullptr) {
    if (s.default_toml.empty())
      throw InputError(fmt::format("{}: {}: at least one [[{}]] table is required ({})",
                                   line_prefix(doc_->filename, table_), join(display_path_, key), key, s.doc));
    return out;
  }
  toml::array* sub = nullptr;
  if (resolved_ != nullptr) {
    auto [it, inserted] = resolved_->insert(key, toml::array{});
    sub = it->second.as_array();
  }
  std::size_t i = 0;
  for (const auto& e : *n->as_array()) {
    toml::table* r = nullptr;
    if (sub != nullptr) {
      sub->push_back(toml::table{});
      r = sub->back().as_table();
    }
    out.emplace_back(doc_, e.as_table(), r, join(spec_path_, key), fmt::format("{}[{}]", join(display_path_, key), i++));
  }
  return out;
}

namespace {
// Applies one "a.b[i].c=value" override to the parsed document.
void apply_override(toml::table& root, const std::string& filename, const std::string& setting) {
  const auto eq = setting.find('=');
  auto bad = [&](std::string_view why) {
    return InputError(fmt::format("{}: --set '{}': {}", filename, echo(setting), why));
  };
  if (eq == std::string::npos || eq == 0) throw bad("expected key=value, e.g. run.seed=2");
  const std::string path = setting.substr(0, eq);
  toml::table value;
  try {
    value = toml::parse("v = " + setting.substr(eq + 1));
  } catch (const toml::parse_error& e) {
    throw bad(fmt::format("the value is not valid TOML ({}); quote strings: key=\"text\"", echo(e.description())));
  }
  toml::table* t = &root;
  std::size_t start = 0;
  for (;;) {
    const auto dot = path.find('.', start);
    std::string seg = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (seg.empty()) throw bad("empty key segment");
    std::optional<std::size_t> index;
    if (const auto br = seg.find('['); br != std::string::npos) {
      if (seg.back() != ']') throw bad("malformed index");
      const std::string digits = seg.substr(br + 1, seg.size() - br - 2);
      if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos)
        throw bad("the index in [...] must be a whole number from 0 to 999999, e.g. damper[0].particles.count=100");
      index = static_cast<std::size_t>(std::stoul(digits));
      seg = seg.substr(0, br);
    }
    if (dot == std::string::npos) {
      if (index) throw bad("the last segment cannot carry an index");
      t->insert_or_assign(seg, *value.get("v"));
      return;
    }
    toml::node* next = t->get(seg);
    if (index) {
      auto* arr = next ? next->as_array() : nullptr;
      if (arr == nullptr || *index >= arr->size() || !(*arr)[*index].is_table())
        throw bad(fmt::format("there is no [[{}]] block number {} in the file", echo(seg), *index));
      t = (*arr)[*index].as_table();
    } else {
      if (next == nullptr) next = &t->insert(seg, toml::table{}).first->second;
      if (!next->is_table()) throw bad(fmt::format("'{}' is not a table", echo(seg)));
      t = next->as_table();
    }
    start = dot + 1;
  }
}
}  // namespace

Section open_case_text(std::string_view text, const std::string& filename, const std::vector<std::string>& overrides) {
  auto doc = std::make_shared<Document>();
  doc->filename = filename;
  try {
    doc->root = toml::parse(text, filename);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: malformed TOML: {}", filename, e.source().begin.line,
                                 e.source().begin.column, echo(e.description(), 160)));
  }
  for (const auto& o : overrides) apply_override(doc->root, filename, o);
  validate(*doc, doc->root, "", "");
  return Section(doc, &doc->root, &doc->resolved, "", "");
}

Section open_case_file(const std::string& filename, const std::vector<std::string>& overrides) {
  std::ifstream in(filename, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open case file", filename));
  std::ostringstream ss;
  ss << in.rdbuf();
  return open_case_text(ss.str(), filename, overrides);
}

std::string resolved_toml(const Section& root) {
  std::ostringstream ss;
  ss << "# Resolved configuration: every value pdamp used, defaults included.\n";
  ss << toml::toml_formatter(root.resolved_root());
  return ss.str();
}

}  // namespace pdamp::config
