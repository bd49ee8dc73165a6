// `buoysim fit` as a user meets it: bad fit files refused with file:line:col before any run
// (and no output folder made), and a fit stopped after k evaluations (--stop-after, Ctrl-C)
// that, started again, reaches the same result with k fewer new evaluations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;

std::string header() {
  return "name: cli_fit\nscene: " + fs::absolute("scenes/paper.yaml").string() +
         "\nset: {line.elements: 10, simulation.duration_s: 60, simulation.analysis_start_s: 30}\n";
}

// A small fit: one parameter, one case, its two statistics as targets.
constexpr const char* kSmallFit =
    "parameters:\n"
    "  - {key: buoy.mass_kg, bounds: [150, 600], log: true, start: 200}\n"
    "cases:\n"
    "  - name: u050\n"
    "    set: {current.speed_m_s: 0.5}\n"
    "    targets:\n"
    "      - {output: top_tension, statistic: mean, value: 160, unit: lbf}\n"
    "      - {output: top_tension, statistic: std, value: 20, unit: lbf, weight: 0.5}\n"
    "search:\n"
    "  global: {algorithm: crs2, evaluations: 6, population: 4}\n"
    "  local: {algorithm: bobyqa, evaluations: 8}\n";

fs::path writeFit(const fs::path& dir, const std::string& body) {
  const fs::path path = dir / "test.fit.yaml";
  std::ofstream(path) << header() << body;
  return path;
}

struct BadFit {
  std::string name;
  std::string body;      // after the header (4 lines: name, scene, set)
  std::string where;     // "line:col"
  std::string fragment;  // of the message after "error: "
};

void PrintTo(const BadFit& bad, std::ostream* out) { *out << bad.name; }

class BadFitFile : public ::testing::TestWithParam<BadFit> {};

TEST_P(BadFitFile, IsRefusedWithItsPositionBeforeAnyRun) {
  const BadFit& bad = GetParam();
  const fs::path dir = test::freshTestDirectory();
  const fs::path path = writeFit(dir, bad.body);
  const fs::path out = dir / "out";
  const test::ProcessResult result =
      test::runProcess({test::buoysimExecutable(), "fit", path.string(), "-o", out.string()});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  const std::string expected = path.string() + ":" + bad.where + ": error: " + bad.fragment;
  EXPECT_NE(result.err.find(expected), std::string::npos) << "expected\n  " << expected << "\nin\n  " << result.err;
  EXPECT_FALSE(fs::exists(out)) << "a refused fit file created its output folder";
}

INSTANTIATE_TEST_SUITE_P(
    Messages, BadFitFile,
    ::testing::Values(
        BadFit{"unknown_key",
               "parameters:\n  - {key: buoy.mass_kg, bonds: [150, 600]}\ncases:\n  - name: a\n    targets:\n"
               "      - {output: top_tension, statistic: mean, value: 100}\n",
               "5:25", "unknown key 'bonds' in parameters[0] (did you mean 'bounds'?)"},
        BadFit{"unknown_scene_key",
               "parameters:\n  - {key: buoy.mass_kgg, bounds: [150, 600]}\ncases:\n  - name: a\n    targets:\n"
               "      - {output: top_tension, statistic: mean, value: 100}\n",
               "5:11", "parameters[0]: unknown key 'mass_kgg' in buoy (did you mean 'mass_kg'?)"},
        BadFit{"reversed_bounds",
               "parameters:\n  - {key: buoy.mass_kg, bounds: [600, 150]}\ncases:\n  - name: a\n    targets:\n"
               "      - {output: top_tension, statistic: mean, value: 100}\n",
               "5:33", "parameters[0].bounds: the lower bound 600 must be below the upper bound 150"},
        BadFit{"nonexistent_output",
               "parameters:\n  - {key: buoy.mass_kg, bounds: [150, 600]}\ncases:\n  - name: a\n    targets:\n"
               "      - {output: mid_tension, statistic: mean, value: 100}\n",
               "9:18", "cases[0].targets[0].output: expected one of top_tension, anchor_tension, buoy_draft_fraction, "
               "utilisation, found 'mid_tension'"},
        BadFit{"nonexistent_statistic",
               "parameters:\n  - {key: buoy.mass_kg, bounds: [150, 600]}\ncases:\n  - name: a\n    targets:\n"
               "      - {output: top_tension, statistic: median, value: 100}\n",
               "9:42", "cases[0].targets[0].statistic: expected one of mean, max, min, std, found 'median'"},
        BadFit{"constraint_on_no_case",
               "parameters:\n  - {key: buoy.mass_kg, bounds: [150, 600]}\ncases:\n  - name: calm\n    targets:\n"
               "      - {output: top_tension, statistic: mean, value: 100}\nconstraints:\n"
               "  - {case: clam, output: buoy_draft_fraction, statistic: max, at_most: 0.9}\n",
               "11:12", "constraints[0].case: no case named 'clam' (did you mean 'calm'?)"}),
    [](const ::testing::TestParamInfo<BadFit>& param) { return param.param.name; });

// A case's `set` that makes the scene's sinker a fixed anchor leaves the scene file's sinker
// keys meaningless: each is refused where the scene file wrote its value, once (not once per
// case), before any run.
TEST(FitCommand, ACaseSetThatLeavesTheScenesKeysMeaninglessIsRefusedAtThem) {
  const fs::path dir = test::freshTestDirectory();
  const fs::path path = dir / "sinker.fit.yaml";
  const std::string scene = fs::absolute("scenes/sinker_storm.yaml").string();
  std::ofstream(path) << "name: cli_fit\nscene: " << scene
                      << "\nparameters:\n  - {key: buoy.mass_kg, bounds: [500, 3000]}\ncases:\n"
                         "  - name: a\n    set: {anchor.type: fixed}\n    targets:\n"
                         "      - {output: top_tension, statistic: mean, value: 100}\n"
                         "  - name: b\n    set: {anchor.type: fixed, current.speed_m_s: 0.5}\n    targets:\n"
                         "      - {output: top_tension, statistic: mean, value: 120}\n";
  const fs::path out = dir / "out";
  const test::ProcessResult result =
      test::runProcess({test::buoysimExecutable(), "fit", path.string(), "-o", out.string()});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  const std::string expected = scene + ":50:12: error: key 'mass_kg' does not apply in anchor once the fit's and the "
                                       "case's set are applied: a 'fixed' anchor is a point";
  EXPECT_NE(result.err.find(expected), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find(scene + ":50:12:"), result.err.rfind(scene + ":50:12:")) << result.err;
  EXPECT_FALSE(fs::exists(out));
}

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The small fit, run whole into <dir>/whole: what a stopped and resumed one must reach.
struct WholeFit {
  fs::path dir;
  fs::path path;  // the fit file
  nlohmann::json report;
};

void runWholeFit(WholeFit& fit) {
  fit.dir = test::freshTestDirectory();
  fit.path = writeFit(fit.dir, kSmallFit);
  const test::ProcessResult whole =
      test::runProcess({test::buoysimExecutable(), "fit", fit.path.string(), "-o", (fit.dir / "whole").string()});
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  fit.report = readJson(fit.dir / "whole" / "fit_report.json");
}

TEST(FitCommand, ResumesAfterAStopWithThatManyFewerNewEvaluations) {
  WholeFit fit;
  ASSERT_NO_FATAL_FAILURE(runWholeFit(fit));
  const std::string exe = test::buoysimExecutable();
  const std::size_t total = fit.report["evaluations"]["total"].get<std::size_t>();
  EXPECT_EQ(fit.report["evaluations"]["new"].get<std::size_t>(), total);
  constexpr std::size_t kStopAfter = 5;
  ASSERT_GT(total, kStopAfter);

  const fs::path resumed = fit.dir / "resumed";
  const test::ProcessResult stopped =
      test::runProcess({exe, "fit", fit.path.string(), "-o", resumed.string(), "--stop-after", std::to_string(kStopAfter)});
  ASSERT_EQ(stopped.exitCode, 0) << stopped.err;
  EXPECT_NE(stopped.err.find("stopped after 5 new evaluations"), std::string::npos) << stopped.err;
  EXPECT_FALSE(fs::exists(resumed / "fit_report.json"));
  EXPECT_TRUE(fs::exists(resumed / "fit_cache.json"));

  const test::ProcessResult again = test::runProcess({exe, "fit", fit.path.string(), "-o", resumed.string()});
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.err.find("resuming: 5 evaluations"), std::string::npos) << again.err;
  const nlohmann::json report = readJson(resumed / "fit_report.json");
  EXPECT_EQ(report["evaluations"]["total"].get<std::size_t>(), total);
  EXPECT_EQ(report["evaluations"]["new"].get<std::size_t>(), total - kStopAfter);
  EXPECT_EQ(report["evaluations"]["from_cache"].get<std::size_t>(), kStopAfter);
  EXPECT_EQ(report["parameters"][0]["fitted"], fit.report["parameters"][0]["fitted"]);
  EXPECT_EQ(report["objective"]["after"], fit.report["objective"]["after"]);
  for (const char* file : {"fitted.yaml", "fit_report.md", "fit_convergence.png", "fit_convergence.svg",
                           "fit_convergence.csv"})
    EXPECT_TRUE(fs::exists(resumed / file)) << file;
  EXPECT_EQ(test::readFile(resumed / "fitted.yaml"), test::readFile(fit.dir / "whole" / "fitted.yaml"));
}

// Ctrl-C, raised by the binary itself at an exact sample of its runs (the test hook of
// study/interrupt.hpp; one thread, so the count is the same every time): exit 130, the
// evaluations finished before it in the cache, and the same command resumes from them.
TEST(FitCommand, CtrlCLeavesTheCacheResumable) {
  WholeFit fit;
  ASSERT_NO_FATAL_FAILURE(runWholeFit(fit));
  const std::string exe = test::buoysimExecutable();

  const fs::path resumed = fit.dir / "resumed";
  test::ProcessOptions interrupt;
  interrupt.environment = {"BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES=2000"};
  const test::ProcessResult stopped = test::runProcess(
      {exe, "fit", fit.path.string(), "-o", resumed.string(), "--threads", "1"}, interrupt);
  ASSERT_EQ(stopped.exitCode, 130) << stopped.err;
  const std::size_t kept = readJson(resumed / "fit_cache.json")["evaluations"].size();
  ASSERT_GT(kept, 0u);
  ASSERT_LT(kept, fit.report["evaluations"]["total"].get<std::size_t>());
  const std::string said = "interrupted after " + std::to_string(kept) + " evaluations";
  EXPECT_NE(stopped.err.find(said), std::string::npos) << stopped.err;
  EXPECT_FALSE(fs::exists(resumed / "fit_report.json"));

  const test::ProcessResult again = test::runProcess({exe, "fit", fit.path.string(), "-o", resumed.string()});
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.err.find("resuming: " + std::to_string(kept) + " evaluations"), std::string::npos) << again.err;
  const nlohmann::json report = readJson(resumed / "fit_report.json");
  EXPECT_EQ(report["evaluations"]["from_cache"].get<std::size_t>(), kept);
  EXPECT_EQ(report["parameters"], fit.report["parameters"]);
  EXPECT_EQ(test::readFile(resumed / "fitted.yaml"), test::readFile(fit.dir / "whole" / "fitted.yaml"));
}

}  // namespace
}  // namespace buoysim::app
