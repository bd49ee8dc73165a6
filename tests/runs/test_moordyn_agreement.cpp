// scenes/fairlead_airy.yaml against the MoorDyn v2.7.1 sample of the same system
// (tests/data/moordyn/README.md): set to the sample's 20 segments, its damping (BA = -1 gave
// 857.3 N s) and its driver's fairlead track (the surface particle of the H 1 m, T 10 s wave at
// x = 34 m with the phase of x = 0, ramped over 20 s), buoysim and MoorDyn must agree on the
// fairlead tension and load and on where the nodes go, over the sample's 50 s.
//
// Why they cannot agree exactly (so the tolerances below): MoorDyn evaluates drag at the nodes
// with averaged tangents (buoysim per element, at its midpoint), moves the fairlead along
// straight 0.02 s secants (so its velocity jumps 50 times a second), starts from a dynamic
// relaxation converged to 1e-4 and integrates with RK2 at 1 ms; and its Te excludes damping
// (compared here with buoysim's EA max(strain, 0) of the same segment).
//
// MoorDyn damps every segment, slack or taut, and lets that damping push. The scene's damping
// acts at every strain too (damping_acts: always) but never pushes; the paper's law
// (while_taut) damps only taut elements. Both must agree with the sample.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <string>
#include <vector>

#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "analysis/statistics.hpp"
#include "runs/moordyn_run.hpp"
#include "runs/text_table.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim {
namespace {

const std::filesystem::path kSample = "tests/data/moordyn";

// The main output file's FAIRTEN1 column (the size of the net force on the fairlead node),
// after its lines of names and units; a malformed row throws at its file:line:col.
std::vector<std::pair<double, double>> fairleadTensions(const std::filesystem::path& file) {
  const TextTable table(file);
  std::vector<std::pair<double, double>> rows;
  for (int line = 3; line <= table.lineCount(); ++line) {
    const std::vector<TextField> fields = table.fields(line, FieldSeparator::Blanks);
    if (fields.empty()) continue;
    if (fields.size() < 2) table.fail(line, fields.front().column, "expected the time and FAIRTEN1");
    rows.emplace_back(table.number(line, fields[0], "a time"), table.number(line, fields[1], "a tension"));
  }
  EXPECT_GE(rows.size(), 500u) << file;  // 0.1-50 s every 0.1 s
  return rows;
}

struct Window {
  RunningStatistics ours, theirs;
};

class MoorDynAgreement : public ::testing::TestWithParam<const char*> {};

TEST_P(MoorDynAgreement, FairleadAiryMatchesTheMoorDynSample) {
  const double omega = 2.0 * std::numbers::pi / 10.0;
  const double k = solveDispersion(omega, 60.0, 9.81);
  SceneDef scene = loadScene(
      "scenes/fairlead_airy.yaml",
      {"line.elements=20", "line.segments[0].damping_Ns=857.321", "top.motion=sinusoid", "top.ramp_s=20",
       fmt::format("top.x={{amplitude_m: {:.17g}, period_s: 10, phase_deg: 0}}", 0.5 / std::tanh(k * 60.0)),
       "top.z={amplitude_m: 0.5, period_s: 10, phase_deg: -90}", "simulation.duration_s=50", "simulation.analysis_start_s=20",
       "simulation.output_dt_s=0.02", "simulation.integrator.rtol=1e-7", "simulation.integrator.atol=1e-7",
       fmt::format("line.segments[0].damping_acts={}", GetParam())});
  // The sample's own seabed (kBot, cBot on each node's d l), as a MoorDyn replay reads it.
  const MoorDynInput input = readMoorDynInput(kSample / "line_sample.txt");
  scene.model.seabed.stiffness_Pa_m = input.seabedStiffness_Pa_m;
  scene.model.seabed.damping_Pa_s_m = input.seabedDamping_Pa_s_m;
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  std::vector<Frame> ours;
  const SimulationResult result = simulate(model, scene.simulation, statics.state, outputGrid(scene.simulation),
                                           [&](const Frame& frame) {
                                             ours.push_back(frame);
                                             return true;
                                           });
  ASSERT_EQ(result.status, RunStatus::Completed) << result.failure;
  const auto oursAt = [&](double t_s) -> const Frame& {
    const auto index = static_cast<size_t>(std::lround(t_s / scene.simulation.output_dt_s));
    EXPECT_NEAR(ours.at(index).time_s, t_s, 1e-6);  // MoorDyn's rows fall on the 0.02 s coupling steps
    return ours.at(index);
  };

  // The start: buoysim's statics against MoorDyn's relaxed line (its first row, at rest).
  const ExternalRun moordyn = readMoorDynRun(kSample / "line_sample.txt", kSample / "line_sample_Line1.out");
  const Frame& first = moordyn.frames.front();
  EXPECT_NEAR(statics.frame.topTension_N(), first.topTension_N(), 0.005 * first.topTension_N());
  EXPECT_NEAR(statics.frame.anchorTension_N(), first.anchorTension_N(), 0.005 * first.anchorTension_N());

  // Segment tensions at the fairlead (elastic part) and node positions over the motion (20-50 s).
  Window top, load;
  double squaredOffset_m2 = 0.0, largestOffset_m = 0.0;
  int positions = 0;
  for (const Frame& theirs : moordyn.frames) {
    if (theirs.time_s < 20.0) continue;
    const Frame& frame = oursAt(theirs.time_s);
    top.ours.add(model.axialStiffness_N[0] * std::max(frame.elementStrain[0], 0.0));
    top.theirs.add(theirs.topTension_N());
    for (int i = 0; i < frame.nodeCount(); ++i) {
      const double dx = frame.nodeX_m[i] - theirs.nodeX_m[i], dz = frame.nodeZ_m[i] - theirs.nodeZ_m[i];
      squaredOffset_m2 += dx * dx + dz * dz + std::pow(frame.nodeY_m[i] - theirs.nodeY_m[i], 2);
      largestOffset_m = std::max(largestOffset_m, std::hypot(dx, dz));
      ++positions;
    }
  }
  for (const auto& [time_s, tension_N] : fairleadTensions(kSample / "line_sample.out")) {
    if (time_s < 20.0) continue;
    const auto& f = oursAt(time_s).fairleadForce_N;
    load.ours.add(std::hypot(f[0], f[1], f[2]));
    load.theirs.add(tension_N);
  }
  const double rms_m = std::sqrt(squaredOffset_m2 / positions);
  std::printf("damping_acts %s\n", GetParam());
  std::printf("MoorDyn sample, 20-50 s: top segment tension mean %.1f / %.1f N, max %.1f / %.1f N, std %.1f / %.1f N\n",
              top.ours.mean(), top.theirs.mean(), top.ours.max(), top.theirs.max(), top.ours.standardDeviation(),
              top.theirs.standardDeviation());
  std::printf("  fairlead load mean %.1f / %.1f N, max %.1f / %.1f N, std %.1f / %.1f N; node offsets rms %.3f m, "
              "largest %.3f m\n",
              load.ours.mean(), load.theirs.mean(), load.ours.max(), load.theirs.max(), load.ours.standardDeviation(),
              load.theirs.standardDeviation(), rms_m, largestOffset_m);
  // Measured, while_taut: means 0.5 % (segment) and 1.4 % (load) apart, maxima 0.9-1.0 %,
  // standard deviations 1.6 % and 0.7 %; nodes 4.1 cm apart (rms) over 70 m, 0.30 m at worst
  // (the slack upper line at a trough, where the two drag formulations part most). Always:
  // means 1.6 % and 1.7 %, maxima 0.8-0.9 %, standard deviations 0.3 % and 0.4 %; nodes 3.6 cm
  // (rms), 0.20 m at worst. The tolerances leave a margin of 1.2-1.5 over those differences,
  // well inside what a modelling error (a drag coefficient or area off by 10 %, an added mass
  // missing) would move.
  for (const Window* window : {&top, &load}) {
    EXPECT_NEAR(window->ours.mean(), window->theirs.mean(), 0.02 * window->theirs.mean());
    EXPECT_NEAR(window->ours.max(), window->theirs.max(), 0.02 * window->theirs.max());
    EXPECT_NEAR(window->ours.standardDeviation(), window->theirs.standardDeviation(),
                0.025 * window->theirs.standardDeviation());
  }
  EXPECT_LT(rms_m, 0.06);
  EXPECT_LT(largestOffset_m, 0.45);
}

INSTANTIATE_TEST_SUITE_P(DampingLaws, MoorDynAgreement, ::testing::Values("while_taut", "always"),
                         [](const auto& testInfo) { return std::string(testInfo.param); });

}  // namespace
}  // namespace buoysim
