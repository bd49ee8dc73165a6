#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/range_figure.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

// PLplot is global state; the writers serialise on plplotMutex(), so figures written from
// several threads (as a sweep's workers would) all come out whole.
TEST(FigureWriter, FiguresFromSeveralThreadsAreAllComplete) {
  const auto dir = test::outputDirectory("concurrent");
  constexpr int kThreads = 4;
  std::vector<std::thread> threads;
  std::vector<std::string> errors(kThreads);
  for (int k = 0; k < kThreads; ++k) {
    threads.emplace_back([k, &dir, &errors] {
      try {
        TensionRangeFigure figure;
        figure.title = "Run " + std::to_string(k);
        for (int i = 0; i < 20; ++i) {
          figure.arcLength_m.push_back(4.0 * i);
          figure.meanTension_N.push_back(1000.0 + 100.0 * k - 5.0 * i);
          figure.minTension_N.push_back(900.0 + 100.0 * k - 5.0 * i);
          figure.maxTension_N.push_back(1100.0 + 100.0 * k - 5.0 * i);
        }
        FigureOutput output;
        output.directory = dir;
        output.name = "range_" + std::to_string(k);
        writeTensionRangeFigure(output, figure);
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(k)] = e.what();
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (int k = 0; k < kThreads; ++k) {
    EXPECT_EQ(errors[static_cast<std::size_t>(k)], "");
    test::expectPng(dir / ("range_" + std::to_string(k) + ".png"));
    test::expectSvg(dir / ("range_" + std::to_string(k) + ".svg"));
    EXPECT_EQ(CsvTable::read(dir / ("range_" + std::to_string(k) + ".csv")).rowCount(), 20u);
  }
  test::expectNoTemporaries(dir);
}

}  // namespace
}  // namespace buoysim
