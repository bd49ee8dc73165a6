// A sweep over waves.seed (MODEL.md "Irregular seas"): each seed's run is the run of that seed
// alone, byte for byte; two runs of one seed are identical and two seeds differ; the ensemble
// summary holds the per-seed maxima and their Gumbel fit; a sweep of other keys has none.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "analysis/extreme_statistics.hpp"
#include "study/sweep_runner.hpp"
#include "scene/scene_loader.hpp"
#include "sweep_fixture.hpp"

namespace buoysim::study {
namespace {

using test::readText;
using test::scratchDir;
using test::writeSweepFile;

constexpr const char* kShortSea =
    "set:\n  simulation.duration_s: 40\n  simulation.analysis_start_s: 20\n  line.elements: 10\n"
    "  waves: {type: jonswap, height_m: 1.0, period_s: 8, spreading: 4, components: 30}\n";

TEST(SeedEnsemble, EachSeedIsItsRunAloneAndTheEnsembleFitsTheirMaxima) {
  const auto dir = scratchDir("seeds");
  const SweepDef sweep = loadSweep(writeSweepFile(dir, std::string(kShortSea) + "vary:\n  waves.seed: [1, 2, 3]\n").string());
  const SweepResult result = runSweep(sweep, dir / "sweep", Shard{}, 2, {});
  for (const RunOutcome& outcome : result.outcomes) ASSERT_EQ(outcome.status, RunStatus::Completed) << outcome.failure;

  // Seed 2 run alone, twice, through the same code path as a single run.
  const SceneDef alone = loadScene("scenes/paper.yaml", {"simulation.duration_s=40", "simulation.analysis_start_s=20",
                                                         "line.elements=10",
                                                         "waves={type: jonswap, height_m: 1.0, period_s: 8, spreading: 4, "
                                                         "components: 30}",
                                                         "waves.seed=2"});
  const std::vector<RunJob> jobs{{&alone, "scenes/paper.yaml", dir / "alone_a", false},
                                 {&alone, "scenes/paper.yaml", dir / "alone_b", false}};
  runInParallel(jobs, 2, {}, "alone");
  const std::string seed2 = readText(dir / "sweep" / "runs" / "run_001" / "timeseries.csv");
  EXPECT_EQ(readText(dir / "alone_a" / "timeseries.csv"), seed2);
  EXPECT_EQ(readText(dir / "alone_b" / "timeseries.csv"), seed2);
  EXPECT_NE(readText(dir / "sweep" / "runs" / "run_000" / "timeseries.csv"), seed2);

  ASSERT_TRUE(result.ensemble.has_value());
  std::ifstream in(*result.ensemble);
  const nlohmann::json ensemble = nlohmann::json::parse(in);
  ASSERT_EQ(ensemble.at("ensembles").size(), 1u);
  const nlohmann::json& only = ensemble.at("ensembles")[0];
  EXPECT_EQ(only.at("seeds"), 3);
  std::vector<double> maxima;
  for (std::size_t r = 0; r < 3; ++r) {
    maxima.push_back(result.outcomes[r].top_N.max());
    EXPECT_DOUBLE_EQ(only.at("runs")[r].at("max").at("N").get<double>(), maxima.back());
    EXPECT_EQ(only.at("runs")[r].at("seed").get<double>(), static_cast<double>(r + 1));
  }
  const GumbelFit fit = fitGumbelByMoments(maxima);
  EXPECT_NEAR(only.at("gumbel").at("mpm").at("N").get<double>(), fit.mostProbable(), 1e-9 * fit.mostProbable());
  EXPECT_NEAR(only.at("gumbel").at("p90").at("N").get<double>(), fit.quantile(0.9), 1e-9 * fit.quantile(0.9));
  EXPECT_GT(fit.scale, 0.0);  // three seeds, three maxima
  EXPECT_NE(readText(dir / "sweep" / "ensemble.md").find("3 seeds"), std::string::npos);
  // The sweep table carries T_z and the Rayleigh MPM of every run.
  const std::string table = readText(result.table);
  EXPECT_NE(table.find("top_tension_tz"), std::string::npos);
  EXPECT_NE(table.find("top_tension_mpm_lbf"), std::string::npos);
}

TEST(SeedEnsemble, ASweepThatKeepsTheSeedHasNoEnsemble) {
  const auto dir = scratchDir("noseeds");
  const SweepDef sweep = loadSweep(
      writeSweepFile(dir, "set:\n  simulation.duration_s: 20\n  simulation.analysis_start_s: 5\n  line.elements: 10\n"
                          "vary:\n  waves.height_m: [0.5, 1.0]\n")
          .string());
  const SweepResult result = runSweep(sweep, dir / "sweep", Shard{}, 2, {});
  EXPECT_FALSE(result.ensemble.has_value());
  EXPECT_FALSE(std::filesystem::exists(dir / "sweep" / "ensemble.json"));
}

}  // namespace
}  // namespace buoysim::study
