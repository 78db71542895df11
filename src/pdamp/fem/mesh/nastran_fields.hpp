#pragma once
// Nastran bulk data, first stage: text -> cards (a name and its data fields), and the field values
// (integers, Nastran reals, strings).
//
// Line formats (one card may mix them line by line):
//   small field  columns 1-8 name (or continuation mark), 9-72 eight fields of 8, 73-80 field 10
//   large field  name ending in '*' (or continuation line starting with '*'): columns 1-8, then
//                four fields of 16 (9-72), 73-80 field 10; two large lines make one row of 8
//   free field   any line holding a comma: fields separated by commas; a large-field name
//                ('GRID*,...') or '*' continuation takes four data fields per line, otherwise eight
// Continuation lines: field 1 starting with '+' or '*' (explicit), or blank (implicit). A
// continuation must follow its parent line directly (the markers are not matched; decks sorted
// with displaced continuations are not read). A parent whose field 10 holds a mark while no
// continuation follows is an error (a missing continuation).
// '$' starts a comment (to the end of the line); blank lines are skipped; tabs are expanded to
// the next multiple of 8 columns; characters past column 80 of a fixed-format line are ignored
// (as Nastran does). Names and string fields are case-insensitive.
// Statements the splitter hands back as cards of their own: INCLUDE (Card::text is the file name,
// quoted names may run over several lines) and ENDDATA.
//
// Field numbering (error messages): data field k (0-based) sits in row k / 8 and is field
// k % 8 + 2 of that row, row 0 being the card's first line and row r its r-th continuation.
//
// Reals (parse_real): [sign] digits [. digits] [exponent], the exponent written E/D [sign] digits
// or, Nastran's implied form, a bare sign and digits after a mantissa with a decimal point:
// 1.-3 = 1e-3, 7.85-9 = 7.85e-9, -2.+4 = -2e4, 1.0D-3 = 1e-3. A plain integer is accepted as a
// real too (most pre-processors never write one; Nastran itself would refuse it).
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace pdamp::fem::mesh::nastran {

struct Field {
  std::string_view text;  // trimmed, as written
  int line = 0;           // 1-based line of the file it is on
};

struct Card {
  std::string name;           // upper case, without the large-field '*'
  int line = 0;               // the card's first line
  std::vector<Field> fields;  // data fields, see the numbering above
  std::string text;           // INCLUDE: the file name
};

// What a field holds.
enum class FieldKind { Blank, Integer, Real, String, Invalid };
FieldKind classify(std::string_view field);

// Integer field: [sign] digits. Returns false if the text is not one (or out of range).
bool parse_integer(std::string_view field, long long& value);
// Nastran real (see above). Returns nullptr on success, else what is wrong ("bad exponent ...").
const char* parse_real(std::string_view field, double& value);

// "field 4" or "field 3 of continuation 1" for data field k.
std::string field_label(int k);

// Splits bulk-data text into cards, one at a time (the card's storage is reused: no allocation
// per field). The text must outlive the cards it hands out (fields are views into it).
class CardSplitter {
 public:
  CardSplitter(std::string_view text, std::string_view file_name, int first_line = 1);
  // The next card; false at the end of the text. Throws InputError on a malformed line. The
  // previous card's fields are invalid after this call.
  bool next(Card& card);

 private:
  struct Line {
    std::string_view text;  // comment and '\r' stripped, tabs expanded
    int number = 0;
    std::size_t end = 0;    // offset just past the line in the text
  };
  bool read_line(std::size_t from, int number, Line& line);  // false at end of text
  void append_fields(const Line& line, bool first, Card& card, std::string_view& mark);
  std::string_view include_name(Line& line, Card& card);
  [[noreturn]] void fail(int line, const std::string& what) const;

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::deque<std::string> expanded_;  // tab-expanded lines of the current card
  std::vector<std::string_view> tokens_;
};

}  // namespace pdamp::fem::mesh::nastran
