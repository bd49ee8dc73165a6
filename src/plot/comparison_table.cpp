#include "plot/comparison_table.hpp"

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "plot/csv_table.hpp"

namespace buoysim {
namespace {

std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "—";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string signedPercent(double value) {
  if (std::isnan(value)) return "—";
  char text[64];
  std::snprintf(text, sizeof text, "%+.1f", value);
  return text;
}

// Markdown cells may not contain a bare '|'.
std::string markdownCell(const std::string& text) {
  std::string cell;
  for (char c : text) {
    if (c == '|') cell += '\\';
    cell += c;
  }
  return cell;
}

}  // namespace

double differencePercent(const ComparisonRow& row) {
  if (std::isnan(row.paper) || row.paper == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return 100.0 * (row.ours - row.paper) / row.paper;
}

std::string comparisonMarkdown(const ComparisonTable& table) {
  std::string md;
  if (!table.title.empty()) md += "### " + table.title + "\n\n";
  const bool alternative = !table.alternativeLabel.empty();
  // fmt rather than string concatenation: GCC 12 trips a false -Wrestrict on the latter.
  const std::string alternativeHeader =
      alternative ? fmt::format("{} ({}) | ", markdownCell(table.alternativeLabel), table.valueUnit) : std::string();
  md += fmt::format("| Case | Quantity | Ours ({0}) | {1}Paper ({0}) | Difference (%) |\n", table.valueUnit,
                    alternativeHeader);
  md += alternative ? "|---|---|---:|---:|---:|---:|\n" : "|---|---|---:|---:|---:|\n";
  for (const ComparisonRow& row : table.rows) {
    const std::string alternativeCell = alternative ? fmt::format("{} | ", fixed(row.alternative, 1)) : std::string();
    md += fmt::format("| {} | {} | {} | {}{} | {} |\n", markdownCell(row.caseLabel), markdownCell(row.quantity),
                      fixed(row.ours, 1), alternativeCell, fixed(row.paper, 1), signedPercent(differencePercent(row)));
  }
  md += "\nDifference = 100 (ours - paper) / paper; — where the paper's value is not legible.\n";
  if (alternative) md += fmt::format("\n{}: {}\n", markdownCell(table.alternativeLabel), table.alternativeNote);
  return md;
}

ComparisonFiles writeComparisonTable(const std::filesystem::path& directory,
                                     const std::string& name, const ComparisonTable& table) {
  const bool alternative = !table.alternativeLabel.empty();
  std::vector<CsvColumn> columns{{"case", "-"}, {"quantity", "-"}, {"ours_" + table.valueUnit, table.valueUnit}};
  if (alternative) columns.push_back({table.alternativeColumn + "_" + table.valueUnit, table.valueUnit});
  columns.push_back({"paper_" + table.valueUnit, table.valueUnit});
  columns.push_back({"difference_pct", "%"});
  CsvTable csv(std::move(columns));
  for (const ComparisonRow& row : table.rows) {
    std::vector<std::string> cells{row.caseLabel, row.quantity, CsvTable::formatNumber(row.ours)};
    if (alternative) cells.push_back(CsvTable::formatNumber(row.alternative));
    cells.push_back(CsvTable::formatNumber(row.paper));
    cells.push_back(CsvTable::formatNumber(differencePercent(row)));
    csv.addRow(std::move(cells));
  }
  ensureDirectory(directory);
  ComparisonFiles files{directory / (name + ".md"), directory / (name + ".csv")};
  writeFileAtomically(files.markdown, comparisonMarkdown(table));
  csv.writeAtomically(files.csv);
  return files;
}

}  // namespace buoysim
