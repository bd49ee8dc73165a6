// The rope's colour bar in a video, through the real binary: left automatic, it runs from 0
// to the next round number at or above the largest tension of the video window, which the
// run's own timeseries.csv gives (every element's tension at the video's frame times); a
// scale the scene sets is kept exactly. `run` writes it into summary.json and both `run` and
// `render` print it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/csv_table.hpp"
#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;

constexpr double kVideoStart_s = 10.0, kVideoEnd_s = 12.0;  // 20 frames at 10 fps: times of the 0.1 s grid

// The paper's system in a 3 m sea, its window's tensions far above 1.5 x the static ones
// (the scale a video took from its statics before), every element's tension recorded.
std::vector<std::string> paperInAStorm(const char* command, const fs::path& outputDir,
                                       std::vector<std::string> extra = {}) {
  std::vector<std::string> arguments{
      test::buoysimExecutable(), command, "scenes/paper.yaml", "-o", outputDir.string(),
      "--set", "simulation.duration_s=14", "--set", "line.elements=12", "--set", "waves.height_m=3",
      "--set", "waves.ramp_s=4", "--set", "simulation.analysis_start_s=0", "--set", "simulation.element_tensions=true",
      "--video-start", "10", "--video-duration", "2", "--fps", "10", "--width", "160", "--height", "90",
      "--msaa", "0"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

// The largest element tension in timeseries.csv over the video's frame times.
double windowMaxTension_N(const fs::path& outputDir) {
  const CsvTable table = CsvTable::read(outputDir / "timeseries.csv");
  double largest_N = 0.0;
  for (std::size_t row = 0; row < table.rowCount(); ++row) {
    const double t_s = table.number(row, table.columnIndex("time"));
    if (t_s < kVideoStart_s - 1e-9 || t_s > kVideoEnd_s - 0.05) continue;
    for (int e = 0; e < 12; ++e)
      largest_N = std::max(largest_N, table.number(row, table.columnIndex("tension_e" + std::to_string(e))));
  }
  return largest_N;
}

// The first of 1, 2, 2.5, 5 x 10^k N at or above value.
double nextRoundNumber(double value) {
  for (double decade = 1.0;; decade *= 10.0)
    for (const double factor : {1.0, 2.0, 2.5, 5.0})
      if (factor * decade >= value) return factor * decade;
}

TEST(VideoColourScale, AutomaticScaleHoldsTheWindowsLargestTensionUpToTheNextRoundNumber) {
  const fs::path out = test::freshTestDirectory() / "run";
  const test::ProcessResult result = test::runProcess(paperInAStorm("run", out));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json summary = nlohmann::json::parse(test::readFile(out / "summary.json"));
  const double largest_N = windowMaxTension_N(out);
  ASSERT_GT(largest_N, 1.5 * summary["statics"]["top_tension_N"].get<double>())
      << "the statics' scale would not hold this window";

  const nlohmann::json& scale = summary["video_colour_scale"];
  EXPECT_EQ(scale["from"], "video window");
  EXPECT_EQ(scale["min_N"], 0.0);
  // The preview pass integrates through the video's last frame only, the run to its end: their
  // adaptive steps differ, and the frames with them, within the integrator's tolerance (here a
  // few 1e-5 of the largest tension; up to ~4e-4 of a sample's).
  EXPECT_NEAR(scale["window_max_tension_N"].get<double>(), largest_N, 1e-3 * largest_N);
  EXPECT_GE(scale["max_N"].get<double>(), largest_N) << "the bar holds every tension drawn";
  EXPECT_EQ(scale["max_N"].get<double>(), nextRoundNumber(largest_N)) << "and ends at the next round number";
  const std::string bar = fmt::format("  colour bar: 0-{:g} kN, the round number at or above the video's largest "
                                      "tension, ", scale["max_N"].get<double>() / 1000.0);
  EXPECT_NE(result.out.find(bar), std::string::npos) << result.out;
}

TEST(VideoColourScale, TheScenesScaleIsKeptAndSaidToSaturate) {
  const fs::path out = test::freshTestDirectory() / "run";
  const test::ProcessResult result =
      test::runProcess(paperInAStorm("run", out, {"--set", "video.tension_max_N=600"}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json summary = nlohmann::json::parse(test::readFile(out / "summary.json"));
  const nlohmann::json& scale = summary["video_colour_scale"];
  EXPECT_EQ(scale["from"], "scene");
  EXPECT_EQ(scale["min_N"], 0.0);
  EXPECT_EQ(scale["max_N"], 600.0);
  EXPECT_NE(result.out.find("  colour bar: 0-0.6 kN, the scene's (video.tension_min_N, tension_max_N); the video's "
                            "largest tension "),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find(", above the bar: the rope saturates there\n"), std::string::npos) << result.out;
}

// `render` writes no summary; it prints the bar, and the same one as `run` of the same window.
TEST(VideoColourScale, RenderPrintsTheBarOfTheSameWindow) {
  const fs::path runOut = test::freshTestDirectory() / "run";
  const test::ProcessResult run = test::runProcess(paperInAStorm("run", runOut));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const test::ProcessResult render = test::runProcess(paperInAStorm("render", test::freshTestDirectory() / "render"));
  ASSERT_EQ(render.exitCode, 0) << render.err;
  const auto barLine = [](const std::string& out) {
    const std::size_t begin = out.find("  colour bar: ");
    return begin == std::string::npos ? std::string() : out.substr(begin, out.find('\n', begin) - begin);
  };
  EXPECT_FALSE(barLine(render.out).empty()) << render.out;
  EXPECT_EQ(barLine(render.out), barLine(run.out));
}

}  // namespace
}  // namespace buoysim::app
