// The one rule for windows of time: inclusive ends with one tolerance, the cursor that picks
// frames at wanted times, the merge of the output grid with a video's times, and the frame
// collector behind the run's analysis and the video's preview; a sinker's motion over a run.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/frame_track.hpp"
#include "analysis/sinker_track.hpp"
#include "analysis/time_cursor.hpp"
#include "analysis/time_window.hpp"

namespace buoysim {
namespace {

Frame frameAt(double time_s, std::size_t nodes = 3) {
  Frame frame;
  frame.time_s = time_s;
  for (std::size_t i = 0; i < nodes; ++i) {
    frame.nodeX_m.push_back(10.0 * time_s + static_cast<double>(i));
    frame.nodeY_m.push_back(-time_s);
    frame.nodeZ_m.push_back(5.0 * static_cast<double>(i));
  }
  frame.elementTension_N = {100.0 + time_s, 50.0};
  return frame;
}

TEST(TimeWindow, HoldsBothEndsAndTimesRoundedAHairOutside) {
  const TimeWindow window{100.0, 600.0};
  EXPECT_TRUE(window.contains(100.0));
  EXPECT_TRUE(window.contains(600.0));
  EXPECT_TRUE(window.contains(1000 * 0.1));
  EXPECT_TRUE(window.contains(100.0 - 0.5 * kTimeTolerance_s));
  EXPECT_TRUE(window.contains(600.0 + 0.5 * kTimeTolerance_s));
  EXPECT_FALSE(window.contains(99.9));
  EXPECT_FALSE(window.contains(600.1));
  EXPECT_TRUE(TimeWindow{}.contains(-1.0e9)) << "unbounded by default";
  EXPECT_TRUE(TimeWindow{.start_s = 5.0}.contains(1.0e9));
}

TEST(SameTime, AVideoFrameAndAGridSampleAnUlpApart) {
  const double video_s = 120.0 + 3.0 / 30.0, grid_s = 1201 * 0.1;
  EXPECT_NE(video_s, grid_s);
  EXPECT_TRUE(sameTime(video_s, grid_s));
  EXPECT_FALSE(sameTime(120.1, 120.2));
}

TEST(TimeCursor, TakesEachWantedTimeOnceAndSkipsTheRest) {
  TimeCursor cursor({1.0, 2.0, 3.0});
  EXPECT_FALSE(cursor.take(0.5));
  EXPECT_TRUE(cursor.take(1.0));
  EXPECT_FALSE(cursor.take(1.0)) << "taken already";
  EXPECT_TRUE(cursor.take(2.0 + 0.5 * kTimeTolerance_s));
  EXPECT_FALSE(cursor.take(3.5)) << "3 passed without a frame";
  EXPECT_FALSE(cursor.take(4.0));
}

TEST(AtTimes, PassesOnTheFramesAtItsTimesAndAcceptsTheOthers) {
  std::vector<double> seen_s;
  const FrameSink sink = atTimes({1.0, 3.0}, [&](const Frame& frame) {
    seen_s.push_back(frame.time_s);
    return frame.time_s < 2.0;
  });
  EXPECT_TRUE(sink(frameAt(0.0)));
  EXPECT_TRUE(sink(frameAt(1.0)));
  EXPECT_TRUE(sink(frameAt(2.0)));
  EXPECT_FALSE(sink(frameAt(3.0))) << "the sink's own answer";
  EXPECT_EQ(seen_s, (std::vector<double>{1.0, 3.0}));
}

TEST(MergedFrameTimes, AVideoTimeOnTheGridIsTheGridsSample) {
  const std::vector<double> grid_s = {0.0, 0.1, 0.2, 3 * 0.1, 0.4};
  const std::vector<double> video_s = {0.05, 0.1, 9.0 / 30.0, 0.35, 0.5};
  ASSERT_NE(9.0 / 30.0, 3 * 0.1);
  EXPECT_EQ(mergedFrameTimes(grid_s, video_s), (std::vector<double>{0.0, 0.05, 0.1, 0.2, 3 * 0.1, 0.35, 0.4, 0.5}));
  EXPECT_EQ(mergedFrameTimes(grid_s, {}), grid_s);
  EXPECT_EQ(mergedFrameTimes({}, video_s), video_s);
  EXPECT_EQ(mergedFrameTimes(grid_s, grid_s), grid_s);
}

TEST(FrameTrack, KeepsTheFramesOfItsWindow) {
  FrameTrack track(TimeWindow{1.0, 2.0});
  EXPECT_FALSE(track.add(frameAt(0.0)));
  EXPECT_TRUE(track.add(frameAt(1.0)));
  EXPECT_TRUE(track.add(frameAt(2.0)));
  EXPECT_FALSE(track.add(frameAt(3.0)));
  EXPECT_EQ(track.time_s(), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(track.topTension_N(), (std::vector<double>{101.0, 102.0}));
  EXPECT_EQ(track.anchorTension_N(), (std::vector<double>{50.0, 50.0}));
  EXPECT_EQ(track.buoyX_m(), (std::vector<double>{10.0, 20.0}));
  EXPECT_EQ(track.buoyY_m(), (std::vector<double>{-1.0, -2.0}));
  EXPECT_EQ(track.buoyZ_m(), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(track.bottomX_m(), (std::vector<double>{12.0, 22.0}));  // node n: a sinker's track
  EXPECT_EQ(track.bottomY_m(), (std::vector<double>{-1.0, -2.0}));
  EXPECT_TRUE(track.nodeX_m().empty()) << "the top node only unless asked";
}

TEST(FrameTrack, KeepsEveryNodeFrameAfterFrameWhenAsked) {
  FrameTrack track(TimeWindow{}, true);
  track.add(frameAt(1.0));
  track.add(frameAt(2.0));
  EXPECT_EQ(track.nodeCount(), 3u);
  EXPECT_EQ(track.nodeX_m(), (std::vector<double>{10.0, 11.0, 12.0, 20.0, 21.0, 22.0}));
  EXPECT_EQ(track.nodeZ_m(), (std::vector<double>{0.0, 5.0, 10.0, 0.0, 5.0, 10.0}));
  EXPECT_THROW(track.add(frameAt(3.0, 2)), std::invalid_argument);
  Frame withoutY = frameAt(4.0);
  withoutY.nodeY_m.clear();
  EXPECT_THROW(track.add(withoutY), std::invalid_argument);
}

// A sinker (the last node) 5 m from its static place at t = 1 s, dragged 0.25 m within the
// window of t = 2-4 s, lifted off the bed at t = 3 s in it and at t = 5 s after it.
TEST(SinkerTrack, DragAndLiftOverTheWindowAndDisplacementOverTheRun) {
  const struct {
    double time_s, x_m, y_m, dragDistance_m, bedForce_N;
  } samples[] = {{0.0, 1.0, 2.0, 0.0, 900.0}, {1.0, 4.0, 6.0, 0.1, 800.0},  // 5 m away at t = 1
                 {2.0, 1.5, 2.0, 0.5, 700.0}, {3.0, 1.75, 2.0, 0.75, 0.0},
                 {4.0, 1.75, 2.0, 0.75, 600.0}, {5.0, 1.75, 2.0, 0.9, 0.0}};
  SinkerTrack track(TimeWindow{2.0, 4.0});
  for (const auto& sample : samples) {
    Frame frame = frameAt(sample.time_s);
    frame.nodeX_m.back() = sample.x_m;
    frame.nodeY_m.back() = sample.y_m;
    frame.nodeZ_m.back() = 60.1;
    frame.sinkerDragDistance_m = sample.dragDistance_m;
    frame.sinkerBedForce_N = sample.bedForce_N;
    track.add(frame);
  }
  const SinkerMotion motion = track.motion(1.0, 2.0);
  EXPECT_EQ(motion.frames, 6);
  EXPECT_EQ(motion.dragDistance_m, 0.9) << "the last frame's";
  EXPECT_EQ(motion.maxDisplacement_m, 5.0);
  EXPECT_EQ(motion.maxDisplacementTime_s, 1.0);
  EXPECT_EQ(motion.finalPosition_m, (std::array<double, 3>{1.75, 2.0, 60.1}));
  EXPECT_EQ(motion.windowSamples, 3);
  EXPECT_EQ(motion.windowDragDistance_m, 0.75 - 0.5) << "t = 4 s less t = 2 s";
  EXPECT_DOUBLE_EQ(motion.liftedFraction, 1.0 / 3.0) << "off the bed at t = 3 s; t = 5 s is after the window";
  EXPECT_EQ(track.motion(1.75, 2.0).maxDisplacement_m, std::hypot(4.0 - 1.75, 4.0));

  Frame withoutZ = frameAt(6.0);
  withoutZ.nodeZ_m.pop_back();
  EXPECT_THROW(track.add(withoutZ), std::invalid_argument);
  const SinkerMotion none = SinkerTrack(TimeWindow{10.0, 20.0}).motion(0.0, 0.0);
  EXPECT_EQ(none.frames, 0);
  EXPECT_EQ(none.windowSamples, 0);
  EXPECT_EQ(none.liftedFraction, 0.0);
}

}  // namespace
}  // namespace buoysim
