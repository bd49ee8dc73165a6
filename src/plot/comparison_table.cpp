#include "plot/comparison_table.hpp"

#include <cmath>
#include <cstdio>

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
  md += "| Case | Quantity | Ours (" + table.valueUnit + ") | Paper (" + table.valueUnit +
        ") | Difference (%) |\n";
  md += "|---|---|---:|---:|---:|\n";
  for (const ComparisonRow& row : table.rows) {
    md += "| " + markdownCell(row.caseLabel) + " | " + markdownCell(row.quantity) + " | " +
          fixed(row.ours, 1) + " | " + fixed(row.paper, 1) + " | " +
          signedPercent(differencePercent(row)) + " |\n";
  }
  md += "\nDifference = 100 (ours - paper) / paper; — where the paper's value is not legible.\n";
  return md;
}

ComparisonFiles writeComparisonTable(const std::filesystem::path& directory,
                                     const std::string& name, const ComparisonTable& table) {
  CsvTable csv({{"case", "-"},
                {"quantity", "-"},
                {"ours_" + table.valueUnit, table.valueUnit},
                {"paper_" + table.valueUnit, table.valueUnit},
                {"difference_pct", "%"}});
  for (const ComparisonRow& row : table.rows) {
    csv.addRow({row.caseLabel, row.quantity, CsvTable::formatNumber(row.ours),
                CsvTable::formatNumber(row.paper), CsvTable::formatNumber(differencePercent(row))});
  }
  ensureDirectory(directory);
  ComparisonFiles files{directory / (name + ".md"), directory / (name + ".csv")};
  writeFileAtomically(files.markdown, comparisonMarkdown(table));
  csv.writeAtomically(files.csv);
  return files;
}

}  // namespace buoysim
