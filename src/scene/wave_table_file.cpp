#include "scene/wave_table_file.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>

namespace buoysim {

namespace {

struct TableFormat {
  std::array<std::string_view, 2> names;
  std::array<std::string_view, 2> units;
  bool nonNegative;   // both columns >= 0
  bool constantStep;  // the first column at one step
};
constexpr TableFormat kSpectrumFormat{{"frequency", "density"}, {"Hz", "m^2/Hz"}, true, false};
constexpr TableFormat kRecordFormat{{"time", "elevation"}, {"s", "m"}, false, true};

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

class TableReader {
 public:
  TableReader(std::string file, ReadLog& log) : file_(std::move(file)), log_(log) {}

  // Rows of two numbers; false when a problem was logged.
  bool read(std::istream& in, const TableFormat& format, std::vector<double>& first, std::vector<double>& second) {
    int lineNumber = 0;
    int stage = 0;  // 0: header, 1: units, 2: rows
    int dataRows = 0;  // rows read before this one, good or not
    bool ok = true;
    for (std::string line; std::getline(in, line);) {
      ++lineNumber;
      const std::string_view content = trimmed(line);
      if (content.empty() || content.front() == '#') continue;
      const std::vector<Cell> cells = cellsOf(line);
      if (cells.size() != 2) {
        error(lineNumber, 1, fmt::format("expected 2 comma-separated columns, found {}", cells.size()));
        ok = false;
        continue;
      }
      if (stage < 2) {
        const auto& expected = stage == 0 ? format.names : format.units;
        for (size_t c = 0; c < 2; ++c)
          if (cells[c].text != expected[c]) {
            error(lineNumber, cells[c].column,
                  fmt::format("expected the {} line '{},{}', found '{}' in column {}", stage == 0 ? "header" : "units",
                              expected[0], expected[1], cells[c].text, c + 1));
            ok = false;
          }
        ++stage;
        continue;
      }
      std::array<double, 2> values{};
      bool rowOk = true;
      for (size_t c = 0; c < 2; ++c)
        if (!parseNumber(cells[c].text, values[c])) {
          error(lineNumber, cells[c].column, fmt::format("expected a finite number, found '{}'", cells[c].text));
          rowOk = false;
        }
      if (rowOk && !first.empty() && !(values[0] > first.back())) {
        error(lineNumber, cells[0].column, fmt::format("expected a {} above the previous row's {}, found {}",
                                                       format.names[0], first.back(), values[0]));
        rowOk = false;
      }
      // A record's samples at the step of its first two (the FFT needs one step).
      if (rowOk && format.constantStep && first.size() >= 2) {
        const double step = first[1] - first[0];
        const double expected = first[0] + static_cast<double>(dataRows) * step;
        if (!(std::abs(values[0] - expected) <= 1e-6 * step + 1e-9 * std::abs(expected))) {
          error(lineNumber, cells[0].column,
                fmt::format("expected time {} s (a constant step of {} s), found {}", expected, step, values[0]));
          rowOk = false;
        }
      }
      if (rowOk && format.nonNegative && (values[0] < 0.0 || values[1] < 0.0)) {
        const size_t c = values[0] < 0.0 ? 0 : 1;
        error(lineNumber, cells[c].column, fmt::format("expected a {} >= 0, found {}", format.names[c], values[c]));
        rowOk = false;
      }
      ++dataRows;
      if (!rowOk) {
        ok = false;
        continue;
      }
      first.push_back(values[0]);
      second.push_back(values[1]);
    }
    if (stage < 2) {
      error(lineNumber, 0, fmt::format("the file ends before its data: expected a header line '{},{}', a units line "
                                       "'{},{}', then rows", format.names[0], format.names[1], format.units[0],
                                       format.units[1]));
      ok = false;
    }
    return ok;
  }

 private:
  void error(int line, int column, std::string message) {
    log_.error({file_, line, column}, std::move(message), "waves.file");
  }
  std::string file_;
  ReadLog& log_;
};

}  // namespace

void readWaveTableFile(SceneDef& scene, const std::string& sceneSource, ReadLog& log) {
  WaveDef& waves = scene.model.waves;
  if (waves.type != WaveType::Spectrum && waves.type != WaveType::Record) return;
  if (log.failedAt("waves.file") || log.failedAt("waves.type")) return;
  const std::filesystem::path given(waves.file);
  const std::filesystem::path path =
      given.is_absolute() ? given : std::filesystem::path(sceneSource).parent_path() / given;
  const std::string shown = path.lexically_normal().string();
  std::error_code error;
  std::ifstream in;
  if (!std::filesystem::is_directory(path, error)) in.open(path, std::ios::binary);
  if (!in) {
    log.error(log.locate("waves.file", sceneSource),
              fmt::format("waves.file: cannot open '{}' (relative to the scene file's folder): {}", shown,
                          std::filesystem::is_directory(path, error) ? "a directory" : std::strerror(errno)),
              "waves.file");
    return;
  }
  TableReader reader(shown, log);
  if (waves.type == WaveType::Spectrum)
    reader.read(in, kSpectrumFormat, waves.spectrum.frequency_Hz, waves.spectrum.density_m2_Hz);
  else
    reader.read(in, kRecordFormat, waves.record.time_s, waves.record.elevation_m);
}

}  // namespace buoysim
