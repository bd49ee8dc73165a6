#include "scene/data_table_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

namespace buoysim {

namespace {

struct Cell {
  std::string_view text;
  int column = 1;  // 1-based, of the cell's first character
};

std::string_view trimmed(std::string_view text) {
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<Cell> cellsOf(std::string_view line) {
  std::vector<Cell> cells;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    const size_t lead = raw.find_first_not_of(" \t");
    cells.push_back({trimmed(raw), static_cast<int>(start + (lead == std::string_view::npos ? 0 : lead)) + 1});
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// The whole cell must be a finite number, as in the scene file.
bool parseNumber(std::string_view text, double& value) {
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

std::string joined(const std::vector<std::string_view>& words) {
  return fmt::format("{}", fmt::join(words, ","));
}

std::string describeCounts(const std::vector<DataTableFormat>& formats) {
  std::vector<std::string> counts;
  for (const DataTableFormat& format : formats) counts.push_back(std::to_string(format.names.size()));
  return fmt::format("{}", fmt::join(counts, " or "));
}

class TableReader {
 public:
  TableReader(const std::string& file, const std::string& keyPath, ReadLog& log)
      : file_(file), keyPath_(keyPath), log_(log) {}

  bool read(std::istream& in, const std::vector<DataTableFormat>& formats, std::vector<std::vector<double>>& columns) {
    int lineNumber = 0;
    int stage = 0;     // 0: header, 1: units, 2: rows
    int dataRows = 0;  // rows read before this one, good or not
    const DataTableFormat* format = nullptr;
    bool ok = true;
    for (std::string line; std::getline(in, line);) {
      ++lineNumber;
      const std::string_view content = trimmed(line);
      if (content.empty() || content.front() == '#') continue;
      const std::vector<Cell> cells = cellsOf(line);
      if (format == nullptr) {
        const auto match = std::find_if(formats.begin(), formats.end(),
                                        [&](const DataTableFormat& f) { return f.names.size() == cells.size(); });
        if (match == formats.end()) {
          error(lineNumber, 1, fmt::format("expected {} comma-separated columns, found {}", describeCounts(formats),
                                           cells.size()));
          return false;
        }
        format = &*match;
        columns.assign(format->names.size(), {});
      }
      const size_t width = format->names.size();
      if (cells.size() != width) {
        error(lineNumber, 1, fmt::format("expected {} comma-separated columns, found {}", width, cells.size()));
        ok = false;
        continue;
      }
      if (stage < 2) {
        const auto& expected = stage == 0 ? format->names : format->units;
        for (size_t c = 0; c < width; ++c)
          if (cells[c].text != expected[c]) {
            error(lineNumber, cells[c].column,
                  fmt::format("expected the {} line '{}', found '{}' in column {}", stage == 0 ? "header" : "units",
                              joined(expected), cells[c].text, c + 1));
            ok = false;
          }
        ++stage;
        continue;
      }
      std::vector<double> values(width);
      bool rowOk = true;
      for (size_t c = 0; c < width; ++c)
        if (!parseNumber(cells[c].text, values[c])) {
          error(lineNumber, cells[c].column, fmt::format("expected a finite number, found '{}'", cells[c].text));
          rowOk = false;
        }
      std::vector<double>& first = columns[0];
      if (rowOk && !first.empty() && !(values[0] > first.back())) {
        error(lineNumber, cells[0].column, fmt::format("expected a {} above the previous row's {}, found {}",
                                                       format->names[0], first.back(), values[0]));
        rowOk = false;
      }
      // A record's samples at the step of its first two (the FFT needs one step).
      if (rowOk && format->constantStep && first.size() >= 2) {
        const double step = first[1] - first[0];
        const double expected = first[0] + static_cast<double>(dataRows) * step;
        if (!(std::abs(values[0] - expected) <= 1e-6 * step + 1e-9 * std::abs(expected))) {
          error(lineNumber, cells[0].column,
                fmt::format("expected time {} s (a constant step of {} s), found {}", expected, step, values[0]));
          rowOk = false;
        }
      }
      if (rowOk && format->nonNegative) {
        const auto negative = std::find_if(values.begin(), values.end(), [](double v) { return v < 0.0; });
        if (negative != values.end()) {
          const size_t c = static_cast<size_t>(negative - values.begin());
          error(lineNumber, cells[c].column, fmt::format("expected a {} >= 0, found {}", format->names[c], values[c]));
          rowOk = false;
        }
      }
      ++dataRows;
      if (!rowOk) {
        ok = false;
        continue;
      }
      for (size_t c = 0; c < width; ++c) columns[c].push_back(values[c]);
    }
    if (stage < 2) {
      const DataTableFormat& shown = format != nullptr ? *format : formats.front();
      error(lineNumber, 0, fmt::format("the file ends before its data: expected a header line '{}', a units line "
                                       "'{}', then rows", joined(shown.names), joined(shown.units)));
      ok = false;
    }
    return ok;
  }

 private:
  void error(int line, int column, std::string message) { log_.error({file_, line, column}, std::move(message), keyPath_); }
  const std::string& file_;
  const std::string& keyPath_;
  ReadLog& log_;
};

}  // namespace

std::filesystem::path dataFilePath(const std::string& given, const std::string& sceneSource) {
  const std::filesystem::path givenPath(given);
  return givenPath.is_absolute() ? givenPath : std::filesystem::path(sceneSource).parent_path() / givenPath;
}

std::optional<DataFile> openDataFile(const std::string& given, const std::string& sceneSource,
                                     const std::string& keyPath, ReadLog& log) {
  const std::filesystem::path path = dataFilePath(given, sceneSource);
  DataFile file;
  file.shown = path.lexically_normal().string();
  std::error_code error;
  if (!std::filesystem::is_directory(path, error)) file.stream.open(path, std::ios::binary);
  if (!file.stream) {
    log.error(log.locate(keyPath, sceneSource),
              fmt::format("{}: cannot open '{}' (relative to the scene file's folder): {}", keyPath, file.shown,
                          std::filesystem::is_directory(path, error) ? "a directory" : std::strerror(errno)),
              keyPath);
    return std::nullopt;
  }
  return file;
}

bool readDataTable(DataFile& file, const std::vector<DataTableFormat>& formats, const std::string& keyPath,
                   ReadLog& log, std::vector<std::vector<double>>& columns) {
  return TableReader(file.shown, keyPath, log).read(file.stream, formats, columns);
}

}  // namespace buoysim
