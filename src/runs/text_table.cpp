#include "runs/text_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "runs/run_file_error.hpp"

namespace buoysim {

TextTable::TextTable(const std::filesystem::path& path) : file_(path.string()) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunFileError(file_, 0, 0, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text_ = buffer.str();
  std::string_view rest(text_);
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines_.push_back(line);
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
}

std::vector<TextField> TextTable::fields(int line, FieldSeparator separator) const {
  const std::string_view text = this->line(line);
  std::vector<TextField> result;
  if (separator == FieldSeparator::Comma) {
    std::size_t start = 0;
    while (true) {
      const std::size_t end = text.find(',', start);
      result.push_back({text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start),
                        static_cast<int>(start) + 1});
      if (end == std::string_view::npos) break;
      start = end + 1;
    }
    return result;
  }
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    if (i >= text.size()) break;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    result.push_back({text.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return result;
}

double TextTable::number(int line, const TextField& field, std::string_view what) const {
  std::string_view text = field.text;
  int column = field.column;
  while (!text.empty() && text.front() == ' ') {
    text.remove_prefix(1);
    ++column;
  }
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  double value = 0.0;
  const char* first = text.data();
  if (!text.empty() && text.front() == '+') ++first;  // from_chars takes no '+'
  const auto [end, error] = std::from_chars(first, text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    fail(line, column, "expected " + std::string(what) + ", found '" + std::string(text) + "'");
  return value;
}

void TextTable::fail(int line, int column, const std::string& message) const {
  throw RunFileError(file_, line, column, message);
}

}  // namespace buoysim
