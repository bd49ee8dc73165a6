// The record the design checks read (analysis/checks/mooring_recorder.hpp), from frames written
// by hand: the pull on the anchor split along the last element, the line grounded by the seabed's
// own contact rule, the point buoy's freeboard, and only the analysis window's frames.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/checks/mooring_recorder.hpp"

namespace buoysim {
namespace {

// 30 m of chain in three 10 m elements, in 20 m of water; a 2.5 m point buoy.
Model threeElementModel() {
  ModelDef def;
  def.water.depth_m = 20.0;
  def.buoy.height_m = 2.5;
  def.line.elements = 3;
  SegmentDef chain;
  chain.law = TensionLaw::Linear;
  chain.chain = true;
  chain.length_m = 30.0;
  chain.axial_stiffness_N = 1.0e7;
  def.line.segments = {chain};
  return Model(def);
}

// Anchor at (10, 0, 20); node 2 on the bed 0.01 m deep 8 m from it; node 1 lifted; the buoy.
Frame frameAt(double time_s, double node2Z_m) {
  Frame frame;
  frame.time_s = time_s;
  frame.nodeX_m = {-5.0, -2.0, 2.0, 10.0};
  frame.nodeY_m = {1.0, 0.0, 0.0, 0.0};
  frame.nodeZ_m = {0.0, 12.0, node2Z_m, 20.0};
  frame.elementTension_N = {3000.0, 2000.0, 1000.0};
  frame.buoyDraft_m = 0.75;
  return frame;
}

TEST(MooringRecorder, RecordsWhatTheChecksNeedOverTheWindow) {
  const Model model = threeElementModel();
  MooringRecorder recorder(model, TimeWindow{1.0, 2.0}, 1.0);
  recorder.add(frameAt(0.0, 20.01));  // before the window
  recorder.add(frameAt(1.0, 20.01));
  recorder.add(frameAt(2.0, 14.0));   // node 2 lifted 6 m: the last element pulls up
  const MooringRecord& record = recorder.record();
  ASSERT_EQ(record.time_s.size(), 2u);
  EXPECT_EQ(record.time_s[0], 1.0);
  EXPECT_EQ(record.elementTension_N[2][1], 1000.0);
  // (dx, dz) = (-8, 0.01): horizontal 1000 x 8 / |.|, upward -1000 x 0.01 / |.| (down).
  const double length_m = std::hypot(8.0, 0.01);
  EXPECT_NEAR(record.anchorHorizontal_N[0], 1000.0 * 8.0 / length_m, 1e-9);
  EXPECT_NEAR(record.anchorUpward_N[0], -1000.0 * 0.01 / length_m, 1e-9);  // 20.01 - 20 rounds
  // (dx, dz) = (-8, -6): a 3-4-5 triangle, 800 N along, 600 N up.
  EXPECT_DOUBLE_EQ(record.anchorHorizontal_N[1], 800.0);
  EXPECT_DOUBLE_EQ(record.anchorUpward_N[1], 600.0);
  EXPECT_EQ(record.groundedLength_m[0], 10.0);  // element 2: its upper node is in contact
  EXPECT_EQ(record.groundedLength_m[1], 0.0);
  EXPECT_EQ(record.freeboard_m[0], 1.75);       // H_b - draft
  EXPECT_TRUE(record.tilt_deg.empty());
  EXPECT_EQ(record.anchorX_m, 10.0);
  EXPECT_EQ(record.buoyX_m[0], -5.0);
  EXPECT_EQ(record.buoyY_m[0], 1.0);
}

// A node exactly at the bed has no penetration: not in contact, and the grounded run stops there.
TEST(MooringRecorder, GroundedLengthStopsAtTheFirstNodeOutOfContact) {
  const Model model = threeElementModel();
  MooringRecorder recorder(model, TimeWindow{}, 1.0);
  Frame frame = frameAt(0.0, 20.01);
  frame.nodeZ_m[1] = 20.0;
  recorder.add(frame);
  frame.nodeZ_m[1] = 20.02;
  recorder.add(frame);
  EXPECT_EQ(recorder.record().groundedLength_m[0], 10.0);
  EXPECT_EQ(recorder.record().groundedLength_m[1], 20.0);
}

TEST(MooringRecorder, RefusesAFrameOfAnotherLine) {
  const Model model = threeElementModel();
  MooringRecorder recorder(model, TimeWindow{}, 1.0);
  Frame frame = frameAt(0.0, 20.01);
  frame.elementTension_N.pop_back();
  EXPECT_THROW(recorder.add(frame), std::invalid_argument);
}

}  // namespace
}  // namespace buoysim
