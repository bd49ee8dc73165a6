// A CSV table held in memory, in the project's format: a header line of column names, a
// units line, then data rows. Unlike the streaming CsvWriter (10 significant digits), it
// takes text cells and writes numbers in the shortest form that reads back to the same
// double, so a figure's table parsed back holds exactly the values that were plotted.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/csv_writer.hpp"  // CsvColumn: a column name (with its convention) and its unit

namespace buoysim {

class CsvTable {
 public:
  CsvTable() = default;
  explicit CsvTable(std::vector<CsvColumn> columns);

  // Cells are text; a row must have one cell per column (throws std::invalid_argument).
  void addRow(std::vector<std::string> cells);
  void addNumericRow(std::span<const double> values);

  const std::vector<CsvColumn>& columns() const { return columns_; }
  std::size_t rowCount() const { return rows_.size(); }
  const std::string& cell(std::size_t row, std::size_t column) const;
  // The cell as a number; an empty cell reads as NaN. Throws if the text is not a number.
  double number(std::size_t row, std::size_t column) const;
  // Index of the named column; throws std::out_of_range if absent.
  std::size_t columnIndex(std::string_view name) const;
  // A whole numeric column (NaN for empty cells).
  std::vector<double> numericColumn(std::string_view name) const;

  std::string toText() const;
  // Creates the parent directory if needed; the file appears only when complete.
  void writeAtomically(const std::filesystem::path& path) const;

  // Parses text written by toText (quoted fields allowed). Throws std::runtime_error
  // naming the line on a malformed table.
  static CsvTable parse(std::string_view text);
  static CsvTable read(const std::filesystem::path& path);

  // Shortest round-trip text of a double; NaN is written as an empty cell.
  static std::string formatNumber(double value);

 private:
  std::vector<CsvColumn> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace buoysim
