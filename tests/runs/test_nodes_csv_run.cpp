// Re-rendering an earlier run: buoysim's nodes.csv read back gives the run's positions, and
// the tensions replayed from them through the scene's laws follow the simulated ones.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/simulate_command.hpp"
#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "runs/nodes_csv_run.hpp"
#include "runs/run_file_error.hpp"
#include "scene/scene_loader.hpp"
#include "study/recorded_run.hpp"
#include "study/run_start.hpp"

namespace buoysim {
namespace {

struct RecordedPaperRun {
  SceneDef scene;
  std::filesystem::path dir;
  std::vector<Frame> frames;  // the simulation's own, at the output times
};

const RecordedPaperRun& paperRun() {
  static const RecordedPaperRun run = [] {
    RecordedPaperRun result;
    result.scene = loadScene("scenes/paper.yaml", {"simulation.duration_s=40", "simulation.analysis_start_s=10"});
    const Model model(result.scene.model);
    const StaticsResult statics = solveStatics(model);
    // One folder per test: ctest runs the tests of this file in parallel processes.
    result.dir = std::filesystem::temp_directory_path() /
                 (std::string("buoysim_test_nodes_csv_run_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(result.dir);
    study::recordRun(study::RunStart(result.scene), "scenes/paper.yaml", result.dir, {}, {});
    simulate(model, result.scene.simulation, statics.state, outputGrid(result.scene.simulation), [&](const Frame& frame) {
      result.frames.push_back(frame);
      return true;
    });
    return result;
  }();
  return run;
}

TEST(NodesCsvRun, ReadsThePositionsTheRunWrote) {
  const RecordedPaperRun& recorded = paperRun();
  const ExternalRun run = readNodesCsvRun(recorded.dir / "nodes.csv", recorded.scene);
  EXPECT_EQ(run.top, TopKind::Buoy);
  ASSERT_EQ(run.frames.size(), recorded.frames.size());
  for (std::size_t k = 0; k < run.frames.size(); k += 37) {
    EXPECT_DOUBLE_EQ(run.frames[k].time_s, recorded.frames[k].time_s);
    for (int i = 0; i < run.frames[k].nodeCount(); ++i) {
      // nodes.csv holds 10 significant digits.
      EXPECT_NEAR(run.frames[k].nodeX_m[i], recorded.frames[k].nodeX_m[i], 1e-7);
      EXPECT_NEAR(run.frames[k].nodeZ_m[i], recorded.frames[k].nodeZ_m[i], 1e-7);
    }
  }
}

// Replayed from positions 0.1 s apart, the top tension follows the simulation's: the
// stiffness part is exact, the damping part's strain rate a central difference.
TEST(NodesCsvRun, ReplayedTensionsFollowTheSimulatedOnes) {
  const RecordedPaperRun& recorded = paperRun();
  const ExternalRun run = readNodesCsvRun(recorded.dir / "nodes.csv", recorded.scene);
  double largestError_N = 0.0, sumError_N = 0.0, largest_N = 0.0;
  for (std::size_t k = 1; k + 1 < run.frames.size(); ++k) {
    const double error_N = std::abs(run.frames[k].topTension_N() - recorded.frames[k].topTension_N());
    largestError_N = std::max(largestError_N, error_N);
    sumError_N += error_N;
    largest_N = std::max(largest_N, recorded.frames[k].topTension_N());
    EXPECT_NEAR(run.frames[k].buoyDraft_m, recorded.frames[k].buoyDraft_m, 1e-6);
  }
  const double meanError_N = sumError_N / static_cast<double>(run.frames.size() - 2);
  EXPECT_LT(largestError_N, 0.03 * largest_N) << "mean error " << meanError_N << " N";
  EXPECT_LT(meanError_N, 0.005 * largest_N);
}

// With tension columns in the file, those are the tensions.
TEST(NodesCsvRun, TensionColumnsAreTakenAsWritten) {
  const RecordedPaperRun& recorded = paperRun();
  std::ifstream in(recorded.dir / "nodes.csv");
  std::ostringstream out;
  std::string line;
  const int elements = recorded.scene.model.line.elements;
  for (int row = 0; std::getline(in, line) && row < 5; ++row) {
    out << line;
    for (int e = 0; e < elements; ++e) out << (row == 0 ? ",tension_e" + std::to_string(e) : row == 1 ? ",N" : "," + std::to_string(100 * row + e));
    out << "\n";
  }
  const auto path = std::filesystem::temp_directory_path() / "buoysim_test_nodes_with_tensions.csv";
  std::ofstream(path) << out.str();
  const ExternalRun run = readNodesCsvRun(path, recorded.scene);
  ASSERT_EQ(run.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(run.frames[1].elementTension_N[7], 307.0);
}

TEST(NodesCsvRun, AFileOfAnotherLineOrCutShortIsRefused) {
  const RecordedPaperRun& recorded = paperRun();
  const auto message = [&](const SceneDef& scene, const std::filesystem::path& path) -> std::string {
    try {
      readNodesCsvRun(path, scene);
    } catch (const RunFileError& e) {
      return e.what();
    }
    return "(no error)";
  };
  SceneDef other = recorded.scene;
  other.model.line.elements = 20;
  EXPECT_NE(message(other, recorded.dir / "nodes.csv").find("the file has 41 nodes"), std::string::npos);
  std::ifstream in(recorded.dir / "nodes.csv");
  std::string header, units, row;
  std::getline(in, header);
  std::getline(in, units);
  std::getline(in, row);
  const auto cut = std::filesystem::temp_directory_path() / "buoysim_test_nodes_cut.csv";
  std::ofstream(cut) << header << "\n" << units << "\n" << row << "\n" << row.substr(0, row.size() / 2) << "\n";
  const std::string cutMessage = message(recorded.scene, cut);
  EXPECT_NE(cutMessage.find(cut.string() + ":4:"), std::string::npos) << cutMessage;
  EXPECT_NE(message(recorded.scene, recorded.dir / "timeseries.csv").find("expected a column x_0"), std::string::npos)
      << message(recorded.scene, recorded.dir / "timeseries.csv");
}

}  // namespace
}  // namespace buoysim
