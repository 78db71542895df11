#pragma once
// Typed access to the data fields of one Nastran card, with errors that name the file, the line,
// the card, the field and what is allowed:
//   "plate.bdf:12: CQUAD4 field 4 (G2): 'l7' is not an integer (allowed: a GRID id > 0)"
// Field numbering as in nastran_fields.hpp (data field k is field k % 8 + 2 of row k / 8).
#include <string>
#include <string_view>

#include "pdamp/fem/mesh/nastran_fields.hpp"
#include "pdamp/fem/model.hpp"

namespace pdamp::fem::mesh::nastran {

// Where a card came from: the deck's file index and the card's first line.
struct Origin {
  int file = 0;
  int line = 0;
  const char* card = "";  // a static name ("CQUAD4")
};

// An id field, with where it is, for errors found after the whole deck is read (a missing node).
struct Ref {
  long long id = 0;
  int k = -1;    // data field index
  int line = 0;  // its line
};

// One-line errors in the card/field form; `file` is the file name as the user gave it.
[[noreturn]] void fail_field(const std::string& file, int line, std::string_view card, int k, std::string_view name,
                             std::string_view what);
[[noreturn]] void fail_card(const std::string& file, int line, std::string_view card, std::string_view what);

class CardView {
 public:
  CardView(const Card& card, const std::string& file, int file_index)
      : card_(card), file_(file), file_index_(file_index) {}

  const Card& card() const { return card_; }
  const std::string& file() const { return file_; }
  int size() const { return static_cast<int>(card_.fields.size()); }
  std::string_view text(int k) const { return k < size() ? card_.fields[static_cast<std::size_t>(k)].text : std::string_view{}; }
  bool blank(int k) const { return text(k).empty(); }
  int line(int k) const { return k < size() ? card_.fields[static_cast<std::size_t>(k)].line : card_.line; }
  FieldKind kind(int k) const { return classify(text(k)); }
  // The card's last non-blank data field + 1.
  int used() const;
  Origin origin(const char* name) const { return {file_index_, card_.line, name}; }

  long long integer(int k, const char* name, const char* allowed) const;
  long long integer_or(int k, const char* name, long long fallback, const char* allowed) const;
  // An id (integer > 0); blank gives `fallback` (0 = none) in ref_or.
  Ref ref(int k, const char* name, const char* what = "id") const;
  Ref ref_or(int k, const char* name, long long fallback, const char* what = "id") const;
  double real(int k, const char* name, const char* allowed) const;
  double real_or(int k, const char* name, double fallback, const char* allowed) const;
  // Component string ("123456": distinct digits 1-6) as a mask; blank gives 0 when allowed.
  ComponentMask components(int k, const char* name, bool blank_allowed) const;
  // A string field in upper case (blank gives "").
  std::string word(int k) const;

  [[noreturn]] void fail(int k, std::string_view name, std::string_view what) const;
  [[noreturn]] void fail_card(std::string_view what) const;
  // Refuses a non-blank field with "not supported: <why>".
  void require_blank(int k, const char* name, std::string_view why) const;
  // Refuses a field holding a nonzero number (blank and 0 pass).
  void require_zero(int k, const char* name, std::string_view why) const;

 private:
  [[noreturn]] void fail_missing(int k, std::string_view name, std::string_view allowed) const;
  const Card& card_;
  const std::string& file_;
  int file_index_;
};

}  // namespace pdamp::fem::mesh::nastran
