// Line-by-line reading of the plain-text tables other runs come in: fields split on commas
// (CSV) or on blanks (MoorDyn's fixed-width columns), each field with its 1-based column,
// numbers read strictly (the whole field, finite), every problem a RunFileError at the
// field's file:line:col.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace buoysim {

struct TextField {
  std::string_view text;
  int column = 1;  // 1-based, of the field's first character
};

enum class FieldSeparator { Comma, Blanks };

class TextTable {
 public:
  // Reads the whole file; throws RunFileError if it cannot be opened.
  explicit TextTable(const std::filesystem::path& path);

  const std::string& file() const { return file_; }
  int lineCount() const { return static_cast<int>(lines_.size()); }
  // Line `line` (1-based) without its line end.
  std::string_view line(int line) const { return lines_.at(static_cast<std::size_t>(line - 1)); }
  std::vector<TextField> fields(int line, FieldSeparator separator) const;

  // The field as a finite number; otherwise RunFileError "expected <what>, found '...'".
  double number(int line, const TextField& field, std::string_view what = "a number") const;
  // Throws RunFileError at (line, column) with message.
  [[noreturn]] void fail(int line, int column, const std::string& message) const;

 private:
  std::string file_;
  std::string text_;
  std::vector<std::string_view> lines_;
};

}  // namespace buoysim
