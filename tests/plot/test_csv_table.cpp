#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plot/csv_table.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

TEST(CsvTable, RoundTripsNumbersExactlyAndQuotesText) {
  CsvTable table({{"label", "-"}, {"value_N", "N"}});
  const double awkward = 0.1 + 0.2;
  table.addRow({"a, \"quoted\" label", CsvTable::formatNumber(awkward)});
  table.addRow({"plain", CsvTable::formatNumber(std::numeric_limits<double>::quiet_NaN())});
  const CsvTable back = CsvTable::parse(table.toText());
  ASSERT_EQ(back.rowCount(), 2u);
  EXPECT_EQ(back.columns()[1].unit, "N");
  EXPECT_EQ(back.cell(0, 0), "a, \"quoted\" label");
  EXPECT_EQ(back.number(0, 1), awkward);
  EXPECT_TRUE(std::isnan(back.number(1, 1)));
}

TEST(CsvTable, HeaderThenUnitsThenData) {
  CsvTable table({{"time_s", "s"}, {"tension_kN", "kN"}});
  const double row[] = {1.5, 2.0};
  table.addNumericRow(row);
  EXPECT_EQ(table.toText(), "time_s,tension_kN\ns,kN\n1.5,2\n");
}

TEST(CsvTable, RejectsRowsOfTheWrongWidthAndMalformedText) {
  CsvTable table({{"a", "-"}, {"b", "-"}});
  EXPECT_THROW(table.addRow({"1"}), std::invalid_argument);
  EXPECT_THROW(CsvTable::parse("a,b\n-,-\n1,2,3\n"), std::runtime_error);
  EXPECT_THROW(CsvTable::parse("a,b\n"), std::runtime_error);
  const CsvTable lenient = CsvTable::parse("a\n-\n\"1,5\"\n5x\n");
  EXPECT_THROW(lenient.number(0, 0), std::runtime_error);  // "1,5" is not 1.5 nor 1
  EXPECT_THROW(lenient.number(1, 0), std::runtime_error);
}

TEST(CsvTable, WritesTheFileAtomicallyAndReadsItBack) {
  const auto dir = test::outputDirectory("csv_table");
  const auto path = dir / "table.csv";
  CsvTable table(std::vector<CsvColumn>{{"x", "-"}});
  const double row[] = {1.0};
  table.addNumericRow(row);
  table.writeAtomically(path);
  EXPECT_EQ(CsvTable::read(path).number(0, 0), 1.0);
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().filename(), "table.csv");
  }
}

}  // namespace
}  // namespace buoysim
