// Nastran bulk data, the first stage: numbers (Nastran reals with implied exponents) and the
// splitting of lines into cards in every format (small, large, free field, continuations).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/mesh/nastran_fields.hpp"

namespace {

using namespace pdamp::fem::mesh::nastran;

double real(const char* s) {
  double v = 0;
  const char* why = parse_real(s, v);
  EXPECT_EQ(why, nullptr) << s << ": " << (why ? why : "");
  return v;
}

std::string real_error(const char* s) {
  double v = 0;
  const char* why = parse_real(s, v);
  return why ? why : "";
}

// All cards of a text: name and data fields (as text), the fields' lines.
struct Split {
  std::string name;
  std::vector<std::string> fields;
  std::vector<int> lines;
  int line = 0;
  std::string text;
};
std::vector<Split> split(const std::string& text) {
  CardSplitter s(text, "deck.bdf");
  Card c;
  std::vector<Split> out;
  while (s.next(c)) {
    Split x{c.name, {}, {}, c.line, c.text};
    for (const Field& f : c.fields) {
      x.fields.emplace_back(f.text);
      x.lines.push_back(f.line);
    }
    // Trailing blanks are the layout's, not the card's.
    while (!x.fields.empty() && x.fields.back().empty()) x.fields.pop_back(), x.lines.pop_back();
    out.push_back(x);
  }
  return out;
}

// Fixed-format lines: the name (or continuation mark) in 8 columns, then fields of `width`.
std::string fixed(const std::string& head, const std::vector<std::string>& fields, std::size_t width = 8) {
  std::string line = head;
  line.resize(8, ' ');
  for (const std::string& f : fields) {
    std::string x = f;
    x.resize(width, ' ');
    line += x;
  }
  return line;
}

std::string split_error(const std::string& text) {
  try {
    split(text);
  } catch (const pdamp::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(NastranReal, PlainAndExponentForms) {
  // Exact decimal strings: from_chars rounds correctly, so equality with the C++ literal holds.
  EXPECT_EQ(real("1.0"), 1.0);
  EXPECT_EQ(real("1."), 1.0);
  EXPECT_EQ(real(".5"), 0.5);
  EXPECT_EQ(real("-.5"), -0.5);
  EXPECT_EQ(real("+2.5"), 2.5);
  EXPECT_EQ(real("1.E3"), 1e3);
  EXPECT_EQ(real("1.e-3"), 1e-3);
  EXPECT_EQ(real("2.5E+2"), 250.0);
  EXPECT_EQ(real("1E3"), 1e3);
}

TEST(NastranReal, ImpliedExponent) {
  EXPECT_EQ(real("1.-3"), 1e-3);
  EXPECT_EQ(real("7.85-9"), 7.85e-9);
  EXPECT_EQ(real("-2.+4"), -2e4);
  EXPECT_EQ(real("2.1+5"), 2.1e5);
  EXPECT_EQ(real(".3-1"), 0.03);
}

TEST(NastranReal, DoubleExponent) {
  EXPECT_EQ(real("1.0D-3"), 1e-3);
  EXPECT_EQ(real("1.0d+3"), 1e3);
  EXPECT_EQ(real("-3.D2"), -300.0);
}

TEST(NastranReal, IntegersInRealFields) { EXPECT_EQ(real("210000"), 210000.0); }

TEST(NastranReal, BadExponentsAndNonNumbers) {
  EXPECT_NE(real_error("1.0E").find("bad exponent"), std::string::npos);
  EXPECT_NE(real_error("1.-").find("bad exponent"), std::string::npos);
  EXPECT_NE(real_error("1.E+3.5").find("bad exponent"), std::string::npos);
  EXPECT_NE(real_error("1.0E+x").find("bad exponent"), std::string::npos);
  EXPECT_NE(real_error("1-3").find("decimal point"), std::string::npos);  // not an implied exponent
  EXPECT_NE(real_error("abc"), "");
  EXPECT_NE(real_error("."), "");
  EXPECT_NE(real_error("1..2"), "");
  EXPECT_NE(real_error("1.0 E3"), "");
  EXPECT_NE(real_error("1.+999"), "");  // beyond a double
}

TEST(NastranInteger, Fields) {
  long long v = 0;
  EXPECT_TRUE(parse_integer("123", v));
  EXPECT_EQ(v, 123);
  EXPECT_TRUE(parse_integer("-7", v));
  EXPECT_EQ(v, -7);
  EXPECT_TRUE(parse_integer("+7", v));
  EXPECT_FALSE(parse_integer("1.", v));
  EXPECT_FALSE(parse_integer("1e3", v));
  EXPECT_FALSE(parse_integer("", v));
  EXPECT_FALSE(parse_integer("12a", v));
  EXPECT_EQ(classify(""), FieldKind::Blank);
  EXPECT_EQ(classify("12"), FieldKind::Integer);
  EXPECT_EQ(classify("1.-3"), FieldKind::Real);
  EXPECT_EQ(classify("THRU"), FieldKind::String);
  EXPECT_EQ(classify("1.0E"), FieldKind::Invalid);
}

TEST(NastranSplit, SmallField) {
  const auto c = split("GRID    1       0       1.0     2.0     3.0     0\n");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].name, "GRID");
  EXPECT_EQ(c[0].fields, (std::vector<std::string>{"1", "0", "1.0", "2.0", "3.0", "0"}));
}

TEST(NastranSplit, LargeFieldWithStarContinuation) {
  const std::string text = fixed("GRID*", {"1", "0", "1.0", "2.0", "*G1"}, 16).substr(0, 72) + "*G1\n" +
                           fixed("*G1", {"3.0", "0"}, 16) + "\n";
  const auto c = split(text);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].name, "GRID");
  EXPECT_EQ(c[0].fields, (std::vector<std::string>{"1", "0", "1.0", "2.0", "3.0", "0"}));
  EXPECT_EQ(c[0].lines[4], 2);  // X3 is on the second line
}

TEST(NastranSplit, FreeField) {
  const auto c = split("GRID,1,0,1.0,2.0,3.0,0\ngrid, 2 , , 1., 2., 3.\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].fields, (std::vector<std::string>{"1", "0", "1.0", "2.0", "3.0", "0"}));
  EXPECT_EQ(c[1].name, "GRID");  // names are case-insensitive
  EXPECT_EQ(c[1].fields, (std::vector<std::string>{"2", "", "1.", "2.", "3."}));
}

TEST(NastranSplit, FreeFieldLargeAndContinuations) {
  // Free-field large: four data fields per line; a free-field continuation starting with ','.
  const auto c = split("GRID*,1,0,1.0,2.0,*\n*,3.0,0\nCORD2R,5,,0.,0.,0.,0.,0.,1.,+\n+,1.,0.,0.\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].fields, (std::vector<std::string>{"1", "0", "1.0", "2.0", "3.0", "0"}));
  EXPECT_EQ(c[1].fields.size(), 11u);
  EXPECT_EQ(c[1].fields[8], "1.");
  const auto d = split("SPC1,1,123,1,2,3,4,5,6\n,7,8\n");
  EXPECT_EQ(d[0].fields, (std::vector<std::string>{"1", "123", "1", "2", "3", "4", "5", "6", "7", "8"}));
}

TEST(NastranSplit, ExplicitAndImplicitContinuations) {
  const std::string text =
      "SPC1    1       123456  1       2       3       4       5       6       +A\n"
      "+A      7       8\n"
      "SPC1    2       123     11      12      13      14      15      16\n"
      "        17      18\n";
  const auto c = split(text);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].fields.size(), 10u);
  EXPECT_EQ(c[0].fields[8], "7");
  EXPECT_EQ(c[0].lines[8], 2);
  EXPECT_EQ(c[1].fields[9], "18");
  EXPECT_EQ(c[1].line, 3);
}

TEST(NastranSplit, MixedFormatsInOneCard) {
  // A large-field first line, a small-field continuation (it starts a new row of eight), a free one.
  const std::string text = fixed("CBAR*", {"7", "1", "1", "2"}, 16) + "*\n" + fixed("*", {"0.", "0.", "1."}, 16) + "\n" +
                           fixed("+", {"0", "0"}) + "\n";
  const auto c = split(text);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].fields, (std::vector<std::string>{"7", "1", "1", "2", "0.", "0.", "1.", "", "0", "0"}));
  const auto d = split("CBAR,7,1,1,2,0.,0.,1.\n+       0       0\n");
  EXPECT_EQ(d[0].fields, c[0].fields);
}

TEST(NastranSplit, CommentsBlankLinesTabsAndColumn80) {
  const std::string text =
      "$ a comment line\n"
      "\n"
      "GRID    1               1.0     2.0     3.0     $ trailing comment\n"
      "GRID\t2\t\t4.0\t5.0\t6.0\r\n"
      + fixed("GRID", {"3", "", "1.0", "2.0", "3.0", "", "", "", ""}) + "IGNORED-PAST-COLUMN-80\n";
  const auto c = split(text);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].fields, (std::vector<std::string>{"1", "", "1.0", "2.0", "3.0"}));
  EXPECT_EQ(c[1].fields, (std::vector<std::string>{"2", "", "4.0", "5.0", "6.0"}));
  EXPECT_EQ(c[1].line, 4);
  EXPECT_EQ(c[2].fields.size(), 5u);
}

TEST(NastranSplit, IncludeAndEnddata) {
  const auto c = split("INCLUDE 'sub/part one.bdf'\ninclude 'long/\n  name.bdf'\nENDDATA\n");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].name, "INCLUDE");
  EXPECT_EQ(c[0].text, "sub/part one.bdf");
  EXPECT_EQ(c[1].text, "long/name.bdf");
  EXPECT_EQ(c[2].name, "ENDDATA");
}

TEST(NastranSplit, MalformedLines) {
  // Each is one line naming the file and line.
  const std::string orphan = split_error("+A      7       8\n");
  EXPECT_EQ(orphan.rfind("deck.bdf:1: continuation line", 0), 0u) << orphan;
  const std::string missing = split_error("CORD2R  1               0.      0.      0.      0.      0.      1.      +C1\nGRID    1\n");
  EXPECT_EQ(missing.rfind("deck.bdf:1: CORD2R: field 10 holds the continuation mark '+C1'", 0), 0u) << missing;
  EXPECT_NE(missing.find("missing continuation"), std::string::npos);
  const std::string name = split_error("GR-ID   1\n");
  EXPECT_EQ(name.rfind("deck.bdf:1: 'GR-ID' is not a card name", 0), 0u) << name;
  const std::string control = split_error("SOL 103\n");
  EXPECT_NE(control.find("BEGIN BULK"), std::string::npos) << control;
  const std::string many = split_error("GRID,1,,1.,2.,3.,,,,,,7\n");
  EXPECT_EQ(many.rfind("deck.bdf:1: GRID: a free-field small-field line has 12 fields", 0), 0u) << many;
  const std::string begin = split_error("GRID    1\nBEGIN BULK\n");
  EXPECT_EQ(begin.rfind("deck.bdf:2: BEGIN inside the bulk data", 0), 0u) << begin;
  const std::string unclosed = split_error("INCLUDE 'never closed\n");
  EXPECT_EQ(unclosed.rfind("deck.bdf:1: INCLUDE: the quoted file name is not closed", 0), 0u) << unclosed;
  for (const std::string& e : {orphan, missing, name, many, begin}) EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(NastranSplit, FieldLabels) {
  EXPECT_EQ(field_label(0), "field 2");
  EXPECT_EQ(field_label(7), "field 9");
  EXPECT_EQ(field_label(8), "field 2 of continuation 1");
  EXPECT_EQ(field_label(19), "field 5 of continuation 2");
}

}  // namespace
