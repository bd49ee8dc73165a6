// RunAnalysis against hand-made frames: window selection, per-element statistics, the
// mean profile, the buoy's track, the envelope of the last wave period, the traces of the
// whole run, and the profiles' plane: X itself for a line along +X, a line along another
// heading drawn at its own distances, a twisted line flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/run_analysis.hpp"

namespace buoysim {
namespace {

// Two elements, three nodes; every quantity a simple function of time so that the
// expected statistics are worked out by hand.
Frame frameAt(double time_s) {
  Frame frame;
  frame.time_s = time_s;
  frame.nodeX_m = {10.0 + time_s, 5.0, 0.0};
  frame.nodeY_m = {0.0, 0.0, 0.0};
  frame.nodeZ_m = {0.0, 30.0 - time_s, 60.0};
  frame.elementTension_N = {100.0 * time_s, 50.0};
  frame.elementStrain = {0.0, 0.0};
  return frame;
}

TEST(RunAnalysis, StatisticsAndMeanProfileCoverTheWindowOnly) {
  RunAnalysis analysis({2.0, 4.0, 3.0}, MooringSite{});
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
  RunAnalysis analysis({2.0, 4.0, 3.0}, MooringSite{});
  for (int k = 0; k <= 5; ++k) analysis.add(frameAt(k));
  const ProfileEnvelope envelope = analysis.planeProfile().envelope;
  ASSERT_EQ(envelope.nodeCount(), 3u);
  EXPECT_DOUBLE_EQ(envelope.xMin_m[0], 13.0);  // t = 3
  EXPECT_DOUBLE_EQ(envelope.xMax_m[0], 14.0);  // t = 4; t = 5 is past the window
  EXPECT_DOUBLE_EQ(envelope.zMin_down_m[1], 26.0);
  EXPECT_DOUBLE_EQ(envelope.zMax_down_m[1], 27.0);
}

TEST(RunAnalysis, NothingBeforeTheWindow) {
  RunAnalysis analysis({10.0, 20.0, 15.0}, MooringSite{});
  analysis.add(frameAt(1.0));
  EXPECT_EQ(analysis.windowSampleCount(), 0u);
  EXPECT_TRUE(analysis.meanNodeX_m().empty());
  EXPECT_TRUE(analysis.trackTime_s().empty());
  const PlaneProfile profile = analysis.planeProfile();
  EXPECT_TRUE(profile.envelope.empty());
  EXPECT_TRUE(profile.along_m.empty());
  EXPECT_TRUE(profile.plane.isPlusX());
  EXPECT_FALSE(profile.leavesPlane);
}

TEST(RunAnalysis, RejectsFramesOfAnotherSize) {
  RunAnalysis analysis({0.0, 10.0, 0.0}, MooringSite{});
  analysis.add(frameAt(1.0));
  Frame shorter = frameAt(2.0);
  shorter.nodeX_m.pop_back();
  shorter.nodeY_m.pop_back();
  shorter.nodeZ_m.pop_back();
  EXPECT_THROW(analysis.add(shorter), std::invalid_argument);
  Frame withoutY = frameAt(3.0);
  withoutY.nodeY_m.clear();
  EXPECT_THROW(analysis.add(withoutY), std::invalid_argument);
}

TEST(RunAnalysis, TrackAndMeanYCoverTheWindowOnly) {
  RunAnalysis analysis({2.0, 4.0, 3.0}, MooringSite{});
  for (int k = 0; k <= 5; ++k) {
    Frame frame = frameAt(k);
    frame.nodeY_m = {-2.0 * k, 1.0, 0.0};
    analysis.add(frame);
  }
  EXPECT_EQ(analysis.trackTime_s(), (std::vector<double>{2.0, 3.0, 4.0}));
  EXPECT_EQ(analysis.trackX_m(), (std::vector<double>{12.0, 13.0, 14.0}));
  EXPECT_EQ(analysis.trackY_m(), (std::vector<double>{-4.0, -6.0, -8.0}));
  EXPECT_DOUBLE_EQ(analysis.meanNodeY_m()[0], -6.0);
  EXPECT_DOUBLE_EQ(analysis.meanNodeY_m()[1], 1.0);
}

// Along +X the profiles are the 2-D ones: s is X and the envelope of s is that of X, to
// the last bit.
TEST(RunAnalysis, AlongPlusXThePlaneProfileIsXItself) {
  RunAnalysis analysis({2.0, 4.0, 3.0}, MooringSite{});
  ProfileEnvelope ofX;
  for (int k = 0; k <= 5; ++k) {
    const Frame frame = frameAt(k + 0.1 * k * k);
    analysis.add(frame);
    if (frame.time_s >= 3.0 && frame.time_s <= 4.0) ofX.include(frame.nodeX_m, frame.nodeZ_m);
  }
  const PlaneProfile profile = analysis.planeProfile();
  EXPECT_TRUE(profile.plane.isPlusX());
  EXPECT_EQ(profile.along_m, analysis.meanNodeX_m());
  EXPECT_EQ(profile.z_down_m, analysis.meanNodeZ_m());
  EXPECT_EQ(profile.envelope.xMin_m, ofX.xMin_m);
  EXPECT_EQ(profile.envelope.xMax_m, ofX.xMax_m);
  EXPECT_EQ(profile.envelope.zMin_down_m, ofX.zMin_down_m);
  EXPECT_EQ(profile.maxAbsOffPlane_m, 0.0);
  EXPECT_FALSE(profile.leavesPlane);
}

// The frames of frameAt turned by heading_deg about the anchor at (ax, ay).
Frame turned(Frame frame, double heading_deg, double ax, double ay) {
  const double c = std::cos(heading_deg * std::numbers::pi / 180.0);
  const double s = std::sin(heading_deg * std::numbers::pi / 180.0);
  for (std::size_t i = 0; i < frame.nodeX_m.size(); ++i) {
    const double x = frame.nodeX_m[i], y = frame.nodeY_m[i];
    frame.nodeX_m[i] = ax + c * x - s * y;
    frame.nodeY_m[i] = ay + s * x + c * y;
  }
  return frame;
}

TEST(RunAnalysis, ALineAlongAnotherHeadingIsDrawnAtItsOwnDistances) {
  MooringSite site;
  site.anchorX_m = 4.0;
  site.anchorY_m = -3.0;
  RunAnalysis straight({2.0, 4.0, 3.0}, MooringSite{});
  RunAnalysis analysis({2.0, 4.0, 3.0}, site);
  for (int k = 0; k <= 5; ++k) {
    straight.add(frameAt(k));
    analysis.add(turned(frameAt(k), 137.0, site.anchorX_m, site.anchorY_m));
  }
  const PlaneProfile expected = straight.planeProfile();
  const PlaneProfile profile = analysis.planeProfile();
  EXPECT_NEAR(profile.plane.heading_deg(), 137.0, 1e-9);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(profile.along_m[i], expected.along_m[i], 1e-12) << i;
    EXPECT_NEAR(profile.envelope.xMin_m[i], expected.envelope.xMin_m[i], 1e-12) << i;
    EXPECT_NEAR(profile.envelope.xMax_m[i], expected.envelope.xMax_m[i], 1e-12) << i;
    EXPECT_NEAR(profile.offPlane_m[i], 0.0, 1e-12) << i;
  }
  EXPECT_LT(profile.maxAbsOffPlane_m, 1e-12);
  EXPECT_FALSE(profile.leavesPlane);
}

// The middle node pulled 2 m to the side (a current turning with depth) in every frame:
// the line leaves the plane; pulled 0.2 m it does not (0.3 m for 60 m of water).
TEST(RunAnalysis, ATwistedLineLeavesThePlane) {
  for (const auto& [side_m, leaves] : {std::pair{2.0, true}, std::pair{0.2, false}}) {
    RunAnalysis analysis({2.0, 4.0, 3.0}, MooringSite{});
    for (int k = 0; k <= 5; ++k) {
      Frame frame = frameAt(k);
      frame.nodeY_m[1] = side_m;
      analysis.add(frame);
    }
    const PlaneProfile profile = analysis.planeProfile();
    EXPECT_TRUE(profile.plane.isPlusX());
    EXPECT_DOUBLE_EQ(profile.offPlane_m[1], side_m);
    EXPECT_DOUBLE_EQ(profile.maxAbsOffPlane_m, side_m);
    EXPECT_DOUBLE_EQ(profile.offPlaneThreshold_m, 0.3);
    EXPECT_EQ(profile.leavesPlane, leaves) << side_m;
    // Seen from above, the band swept holds the pulled node.
    const PlanOutline outline = sweptPlanOutline(profile);
    EXPECT_EQ(outline.x_m.size(), 6u);
    EXPECT_NEAR(*std::max_element(outline.y_m.begin(), outline.y_m.end()), side_m, 1e-12);
  }
}

// Only the envelope's frames stray: the sweep counts, as well as the mean line.
TEST(RunAnalysis, AnEnvelopeFrameOffThePlaneCounts) {
  RunAnalysis analysis({2.0, 4.0, 3.5}, MooringSite{});
  for (int k = 0; k <= 5; ++k) {
    Frame frame = frameAt(k);
    if (k == 4) frame.nodeY_m[1] = 0.6;  // in the envelope window; the mean moves 0.2 m
    analysis.add(frame);
  }
  const PlaneProfile profile = analysis.planeProfile();
  EXPECT_DOUBLE_EQ(profile.maxAbsOffPlaneMean_m, 0.2);
  EXPECT_DOUBLE_EQ(profile.maxAbsOffPlane_m, 0.6);
  EXPECT_TRUE(profile.leavesPlane);
}

TEST(MooringSiteOf, TheAnchorTheDepthAndTheSurfaceCurrent) {
  ModelDef def;
  def.line.segments.push_back(SegmentDef{});
  def.current.speed_m_s = 0.4;
  def.current.direction_deg = 250.0;
  const MooringSite site = mooringSiteOf(Model(def));
  EXPECT_EQ(site.anchorX_m, 0.0);
  EXPECT_EQ(site.waterDepth_m, def.water.depth_m);
  ASSERT_TRUE(site.fallbackDirection_deg.has_value());
  EXPECT_NEAR(*site.fallbackDirection_deg, 250.0, 1e-9);
  def.current.speed_m_s = 0.0;
  EXPECT_FALSE(mooringSiteOf(Model(def)).fallbackDirection_deg.has_value());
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
