// Ours against the paper, row by row (the paper's Tables 1 and 2): a Markdown table for
// notes and reports, and the same rows as CSV.
#pragma once

#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace buoysim {

struct ComparisonRow {
  std::string caseLabel;  // e.g. "Table 1 case 1: H = 2 m, U = 0.30 m/s"
  std::string quantity;   // e.g. "mean tension"
  double ours = 0.0;
  double paper = std::numeric_limits<double>::quiet_NaN();  // NaN: not legible in the paper
  double alternative = std::numeric_limits<double>::quiet_NaN();  // ours another way (alternativeLabel)
};

struct ComparisonTable {
  std::string title;             // Markdown heading
  std::string valueUnit = "lbf"; // unit of ours and paper
  // Non-empty: a column of ComparisonRow::alternative after ours, e.g. "Ours, irregular".
  std::string alternativeLabel;
  std::string alternativeColumn;  // its CSV column name (with "_<unit>" appended)
  std::string alternativeNote;    // what it is, under the table
  std::vector<ComparisonRow> rows;
};

// 100 (ours - paper) / paper; NaN when the paper's value is missing or zero.
double differencePercent(const ComparisonRow& row);

std::string comparisonMarkdown(const ComparisonTable& table);

struct ComparisonFiles {
  std::filesystem::path markdown;
  std::filesystem::path csv;
};
// Writes <directory>/<name>.md and <name>.csv (case, quantity, ours_<unit>[, the alternative's
// column], paper_<unit>, difference_pct) atomically.
ComparisonFiles writeComparisonTable(const std::filesystem::path& directory,
                                     const std::string& name, const ComparisonTable& table);

}  // namespace buoysim
