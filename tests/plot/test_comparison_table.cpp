#include <gtest/gtest.h>

#include <cmath>

#include "file_checks.hpp"
#include "plot/comparison_table.hpp"
#include "plot/csv_table.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

ComparisonTable tableOne() {
  ComparisonTable table;
  table.title = "Table 1: tension at the buoy, ours vs Driscoll & Nahon (1996) simulation";
  table.rows = {{"H = 2 m, U = 0.30 m/s", "mean", 148.2, 152.0},
                {"H = 2 m, U = 0.30 m/s", "std", 12.5, 11.0},
                {"H = 1 m, U | 0.15 m/s", "max", 110.0, std::nan("")}};
  return table;
}

TEST(ComparisonTable, DifferenceIsRelativeToThePaper) {
  EXPECT_DOUBLE_EQ(differencePercent({"c", "q", 110.0, 100.0}), 10.0);
  EXPECT_TRUE(std::isnan(differencePercent({"c", "q", 1.0, std::nan("")})));
  EXPECT_TRUE(std::isnan(differencePercent({"c", "q", 1.0, 0.0})));
}

TEST(ComparisonTable, MarkdownAndCsvHoldEveryRow) {
  const ComparisonTable table = tableOne();
  const auto dir = test::outputDirectory("comparison");
  const ComparisonFiles files = writeComparisonTable(dir, "table1", table);

  const std::string md = test::readFile(files.markdown);
  EXPECT_NE(md.find("| Case | Quantity | Ours (lbf) | Paper (lbf) | Difference (%) |"),
            std::string::npos);
  EXPECT_NE(md.find("| H = 2 m, U = 0.30 m/s | mean | 148.2 | 152.0 | -2.5 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| H = 2 m, U = 0.30 m/s | std | 12.5 | 11.0 | +13.6 |"), std::string::npos);
  EXPECT_NE(md.find("| H = 1 m, U \\| 0.15 m/s | max | 110.0 | — | — |"), std::string::npos);

  const CsvTable csv = CsvTable::read(files.csv);
  ASSERT_EQ(csv.rowCount(), table.rows.size());
  EXPECT_EQ(csv.columns()[2].name, "ours_lbf");
  EXPECT_EQ(csv.columns()[4].unit, "%");
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    EXPECT_EQ(csv.cell(i, 0), table.rows[i].caseLabel);
    EXPECT_EQ(csv.cell(i, 1), table.rows[i].quantity);
    EXPECT_EQ(csv.number(i, 2), table.rows[i].ours);
  }
  EXPECT_EQ(csv.number(0, 3), 152.0);
  EXPECT_TRUE(std::isnan(csv.number(2, 3)));
  EXPECT_NEAR(csv.number(0, 4), 100.0 * (148.2 - 152.0) / 152.0, 1e-12);
}

}  // namespace
}  // namespace buoysim
