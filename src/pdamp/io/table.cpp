#include "pdamp/io/table.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace pdamp::io {

void Table::add_row(std::vector<std::string> cells) {
  if (cells.size() != columns_.size())
    throw std::logic_error(fmt::format("table row has {} cells for {} columns", cells.size(), columns_.size()));
  rows_.push_back(std::move(cells));
}

// fmt's "{}" on a double is the shortest text that reads back to the same double (as
// std::to_chars): 0.1 is written "0.1", not "0.10000000000000001".
std::string Table::number(double v) { return fmt::format("{}", v); }

std::string Table::csv() const {
  std::string out;
  for (std::size_t c = 0; c < columns_.size(); ++c) out += (c ? "," : "") + columns_[c];
  out += '\n';
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) out += (c ? "," : "") + row[c];
    out += '\n';
  }
  return out;
}

}  // namespace pdamp::io
