#include "plot/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "io/atomic_file.hpp"

namespace buoysim {
namespace {

bool needsQuoting(std::string_view field) {
  return field.find_first_of(",\"\n\r") != std::string_view::npos;
}

void appendField(std::string& out, std::string_view field) {
  if (!needsQuoting(field)) {
    out += field;
    return;
  }
  out += '"';
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void appendLine(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    appendField(out, fields[i]);
  }
  out += '\n';
}

// Splits text into records of fields, honouring quotes (which may span newlines).
std::vector<std::vector<std::string>> splitRecords(std::string_view text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false;
  bool fieldStarted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"' && field.empty()) {
      quoted = true;
      fieldStarted = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      fieldStarted = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(std::move(field));
      field.clear();
      records.push_back(std::move(record));
      record.clear();
      fieldStarted = false;
    } else {
      field += c;
      fieldStarted = true;
    }
  }
  if (quoted) throw std::runtime_error("CSV: unterminated quoted field");
  if (fieldStarted || !field.empty()) {
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace

CsvTable::CsvTable(std::vector<CsvColumn> columns) : columns_(std::move(columns)) {}

void CsvTable::addRow(std::vector<std::string> cells) {
  if (cells.size() != columns_.size()) {
    throw std::invalid_argument("CSV row has " + std::to_string(cells.size()) +
                                " cells for " + std::to_string(columns_.size()) + " columns");
  }
  rows_.push_back(std::move(cells));
}

void CsvTable::addNumericRow(std::span<const double> values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double v : values) cells.push_back(formatNumber(v));
  addRow(std::move(cells));
}

const std::string& CsvTable::cell(std::size_t row, std::size_t column) const {
  return rows_.at(row).at(column);
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& text = cell(row, column);
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw std::runtime_error("CSV: '" + text + "' in row " + std::to_string(row + 1) +
                             ", column '" + columns_.at(column).name + "' is not a number");
  }
  return value;
}

std::size_t CsvTable::columnIndex(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].name == name) return i;
  }
  throw std::out_of_range("CSV: no column '" + std::string(name) + "'");
}

std::vector<double> CsvTable::numericColumn(std::string_view name) const {
  const std::size_t column = columnIndex(name);
  std::vector<double> values;
  values.reserve(rows_.size());
  for (std::size_t row = 0; row < rows_.size(); ++row) values.push_back(number(row, column));
  return values;
}

std::string CsvTable::toText() const {
  std::string out;
  std::vector<std::string> names;
  std::vector<std::string> units;
  for (const CsvColumn& c : columns_) {
    names.push_back(c.name);
    units.push_back(c.unit);
  }
  appendLine(out, names);
  appendLine(out, units);
  for (const auto& row : rows_) appendLine(out, row);
  return out;
}

void CsvTable::writeAtomically(const std::filesystem::path& path) const {
  if (path.has_parent_path()) ensureDirectory(path.parent_path());
  writeFileAtomically(path, toText());
}

CsvTable CsvTable::parse(std::string_view text) {
  std::vector<std::vector<std::string>> records = splitRecords(text);
  if (records.size() < 2) throw std::runtime_error("CSV: missing header or units line");
  if (records[1].size() != records[0].size()) {
    throw std::runtime_error("CSV line 2: units line has " + std::to_string(records[1].size()) +
                             " fields for " + std::to_string(records[0].size()) + " columns");
  }
  std::vector<CsvColumn> columns;
  for (std::size_t i = 0; i < records[0].size(); ++i) {
    columns.push_back({records[0][i], records[1][i]});
  }
  CsvTable table(std::move(columns));
  for (std::size_t r = 2; r < records.size(); ++r) {
    if (records[r].size() != table.columns_.size()) {
      throw std::runtime_error("CSV line " + std::to_string(r + 1) + ": " +
                               std::to_string(records[r].size()) + " fields for " +
                               std::to_string(table.columns_.size()) + " columns");
    }
    table.rows_.push_back(std::move(records[r]));
  }
  return table;
}

CsvTable CsvTable::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str());
}

std::string CsvTable::formatNumber(double value) {
  if (std::isnan(value)) return {};
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (error != std::errc()) throw std::runtime_error("CSV: cannot format a number");
  return std::string(buffer, end);
}

}  // namespace buoysim
