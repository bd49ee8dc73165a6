// `buoysim render` drawing runs it did not simulate: the MoorDyn sample (tests/data/moordyn)
// and an earlier run's nodes.csv, as videos of the window asked for; and the refusals of
// files that are not such runs, with the file, line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../render/mp4_probe.hpp"
#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTinyVideo = {"--width", "96", "--height", "64", "--msaa", "0", "--fps", "4"};

std::vector<std::string> withTinyVideo(std::vector<std::string> arguments) {
  arguments.insert(arguments.end(), kTinyVideo.begin(), kTinyVideo.end());
  return arguments;
}

TEST(RenderExternal, MoorDynRunRendersTheWindowAsked) {
  const fs::path out = test::freshTestDirectory() / "moordyn";
  const auto result = test::runProcess(withTinyVideo(
      {test::buoysimExecutable(), "render", "--moordyn", "tests/data/moordyn/line_sample.txt",
       "tests/data/moordyn/line_sample_Line1.out", "-o", out.string(), "--video-start", "30", "--video-duration", "3"}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("501 frames recorded from 0.1 s to 50 s"), std::string::npos) << result.out;
  test::expectOurMp4(test::probeMp4(out / "line_sample.mp4"), {96, 64, 12, 4.0});
}

TEST(RenderExternal, EarlierRunsNodesRenderInTheirScene) {
  const fs::path folder = test::freshTestDirectory();
  const fs::path run = folder / "earlier";
  const auto simulated = test::runProcess({test::buoysimExecutable(), "simulate", "scenes/paper.yaml", "-o", run.string(),
                                           "--set", "simulation.duration_s=20", "--set", "simulation.analysis_start_s=5"});
  ASSERT_EQ(simulated.exitCode, 0) << simulated.err;
  const fs::path out = folder / "rerendered";
  const auto result = test::runProcess(withTinyVideo({test::buoysimExecutable(), "render", "scenes/paper.yaml", "--nodes",
                                                      (run / "nodes.csv").string(), "-o", out.string(), "--whole"}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  test::expectOurMp4(test::probeMp4(out / "paper.mp4"), {96, 64, 80, 4.0});  // 0, 0.25 ... 19.75 s
  // The scene's own window (from 120 s) holds nothing of a 20 s run: said, not drawn.
  const auto outside = test::runProcess(withTinyVideo({test::buoysimExecutable(), "render", "scenes/paper.yaml", "--nodes",
                                                       (run / "nodes.csv").string(), "-o", (out / "x").string()}));
  EXPECT_EQ(outside.exitCode, 2);
  EXPECT_NE(outside.err.find("recorded from 0 s to 20 s"), std::string::npos) << outside.err;
}

TEST(RenderExternal, WhatIsNotARunIsRefused) {
  const fs::path out = test::freshTestDirectory() / "refused";
  const auto mainFile = test::runProcess({test::buoysimExecutable(), "render", "--moordyn",
                                          "tests/data/moordyn/line_sample.txt", "tests/data/moordyn/line_sample.out",
                                          "-o", out.string()});
  EXPECT_EQ(mainFile.exitCode, 2);
  EXPECT_NE(mainFile.err.find("tests/data/moordyn/line_sample.out: error: expected a MoorDyn line output file"),
            std::string::npos)
      << mainFile.err;
  const auto sceneAsInput = test::runProcess({test::buoysimExecutable(), "render", "--moordyn", "scenes/paper.yaml",
                                              "tests/data/moordyn/line_sample_Line1.out", "-o", out.string()});
  EXPECT_EQ(sceneAsInput.exitCode, 2);
  EXPECT_NE(sceneAsInput.err.find("scenes/paper.yaml:1:1: error: expected a MoorDyn input file"), std::string::npos)
      << sceneAsInput.err;
  const auto noScene = test::runProcess({test::buoysimExecutable(), "render", "-o", out.string()});
  EXPECT_EQ(noScene.exitCode, 2);
  EXPECT_NE(noScene.err.find("render needs a scene file"), std::string::npos) << noScene.err;
  EXPECT_FALSE(fs::exists(out / "line_sample.mp4"));
}

}  // namespace
}  // namespace buoysim::app
