#pragma once
// A tidy table written as CSV: a header of "name_unit" columns (io/units.hpp: the one spelling of
// each unit; a dimensionless column has no suffix), then one row per record. Numbers are written
// in the shortest form that reads back to the same double.
#include <string>
#include <vector>

namespace pdamp::io {

class Table {
 public:
  explicit Table(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  // A row of numbers and/or text cells, in column order.
  void add_row(std::vector<std::string> cells);
  static std::string number(double v);
  std::string csv() const;
  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace pdamp::io
