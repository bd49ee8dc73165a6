#include "csv_writer.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace buoysim {

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<CsvColumn> columns)
    : file_(path), columns_(std::move(columns)) {
  std::string header;
  for (size_t c = 0; c < columns_.size(); ++c) header += (c ? "," : "") + columns_[c].name;
  header += "\n";
  for (size_t c = 0; c < columns_.size(); ++c) header += (c ? "," : "") + columns_[c].unit;
  header += "\n";
  file_.write(header);
}

void CsvWriter::writeRow(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw std::logic_error(fmt::format("CSV row has {} values for {} columns", values.size(), columns_.size()));
  line_.clear();
  for (size_t c = 0; c < values.size(); ++c) {
    if (c) line_ += ',';
    fmt::format_to(std::back_inserter(line_), "{:.10g}", values[c]);
  }
  line_ += '\n';
  file_.write(line_);
}

}  // namespace buoysim
