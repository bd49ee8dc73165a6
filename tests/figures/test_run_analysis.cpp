// RunAnalysis against hand-made frames: window selection, per-element statistics, the
// mean profile, the envelope of the last wave period and the traces of the whole run.
#include <gtest/gtest.h>

#include "analysis/run_analysis.hpp"

namespace buoysim {
namespace {

// Two elements, three nodes; every quantity a simple function of time so that the
// expected statistics are worked out by hand.
Frame frameAt(double time_s) {
  Frame frame;
  frame.time_s = time_s;
  frame.nodeX_m = {10.0 + time_s, 5.0, 0.0};
  frame.nodeZ_m = {0.0, 30.0 - time_s, 60.0};
  frame.elementTension_N = {100.0 * time_s, 50.0};
  frame.elementStrain = {0.0, 0.0};
  return frame;
}

TEST(RunAnalysis, StatisticsAndMeanProfileCoverTheWindowOnly) {
  RunAnalysis analysis({2.0, 4.0, 3.0});
  for (int k = 0; k <= 5; ++k) EXPECT_TRUE(analysis(frameAt(k)));  // FrameSink-compatible

  EXPECT_EQ(analysis.time_s().size(), 6u);  // the traces hold the whole run
  EXPECT_EQ(analysis.topTension_N()[5], 500.0);
  EXPECT_EQ(analysis.anchorTension_N()[0], 50.0);

  EXPECT_EQ(analysis.windowSampleCount(), 3u);  // t = 2, 3, 4
  ASSERT_EQ(analysis.elementTension().size(), 2u);
  EXPECT_DOUBLE_EQ(analysis.elementMinTension_N()[0], 200.0);
  EXPECT_DOUBLE_EQ(analysis.elementMeanTension_N()[0], 300.0);
  EXPECT_DOUBLE_EQ(analysis.elementMaxTension_N()[0], 400.0);
  EXPECT_DOUBLE_EQ(analysis.elementMeanTension_N()[1], 50.0);
  EXPECT_DOUBLE_EQ(analysis.topTension().mean(), 300.0);
  EXPECT_DOUBLE_EQ(analysis.anchorTension().max(), 50.0);

  const std::vector<double> x = analysis.meanNodeX_m();
  const std::vector<double> z = analysis.meanNodeZ_m();
  ASSERT_EQ(x.size(), 3u);
  EXPECT_DOUBLE_EQ(x[0], 13.0);
  EXPECT_DOUBLE_EQ(z[1], 27.0);
  EXPECT_DOUBLE_EQ(z[2], 60.0);
}

TEST(RunAnalysis, EnvelopeSpansTheLastPeriodOfTheWindow) {
  RunAnalysis analysis({2.0, 4.0, 3.0});
  for (int k = 0; k <= 5; ++k) analysis.add(frameAt(k));
  const ProfileEnvelope& envelope = analysis.envelope();
  ASSERT_EQ(envelope.nodeCount(), 3u);
  EXPECT_DOUBLE_EQ(envelope.xMin_m[0], 13.0);  // t = 3
  EXPECT_DOUBLE_EQ(envelope.xMax_m[0], 14.0);  // t = 4; t = 5 is past the window
  EXPECT_DOUBLE_EQ(envelope.zMin_down_m[1], 26.0);
  EXPECT_DOUBLE_EQ(envelope.zMax_down_m[1], 27.0);
}

TEST(RunAnalysis, NothingBeforeTheWindow) {
  RunAnalysis analysis({10.0, 20.0, 15.0});
  analysis.add(frameAt(1.0));
  EXPECT_EQ(analysis.windowSampleCount(), 0u);
  EXPECT_TRUE(analysis.meanNodeX_m().empty());
  EXPECT_TRUE(analysis.envelope().empty());
}

TEST(RunAnalysis, RejectsFramesOfAnotherSize) {
  RunAnalysis analysis({0.0, 10.0, 0.0});
  analysis.add(frameAt(1.0));
  Frame shorter = frameAt(2.0);
  shorter.nodeX_m.pop_back();
  shorter.nodeZ_m.pop_back();
  EXPECT_THROW(analysis.add(shorter), std::invalid_argument);
}

TEST(AnalysisWindowFor, LastWavePeriodOrTheWholeWindow) {
  SimulationDef simulation;
  simulation.duration_s = 600.0;
  simulation.analysis_start_s = 100.0;
  WaveDef waves;
  waves.period_s = 10.0;
  const AnalysisWindow window = analysisWindowFor(simulation, waves);
  EXPECT_EQ(window.start_s, 100.0);
  EXPECT_EQ(window.end_s, 600.0);
  EXPECT_EQ(window.envelopeStart_s, 590.0);
  waves.type = WaveType::None;
  EXPECT_EQ(analysisWindowFor(simulation, waves).envelopeStart_s, 100.0);
}

}  // namespace
}  // namespace buoysim
