// The box the cameras frame (system_bounds.hpp): every node, the buoy from below its waterline
// to the lamp with the waves' reach, and the anchor block, for any element count. (The buoy's
// first corners were once pushed from a reference into the very vector they grew, read after
// its reallocation: at 30 elements the box reached 1e16 m and the side view went black.)
#include <gtest/gtest.h>

#include <algorithm>

#include "render/system_bounds.hpp"
#include "render/system_mesh.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

TEST(SystemBounds, HoldTheNodesAndTheBuoyAtEveryElementCount) {
  for (int elements = 2; elements <= 130; ++elements) {
    ModelDef def = test::paperModelDef();
    def.line.elements = elements;
    def.line.clumps.clear();
    const Model model(def);
    const Frame frame = test::syntheticFrame(model, 0.0);
    const double amplitude_m = 0.5;
    const SystemBounds bounds = systemBounds(model, frame, amplitude_m);
    Eigen::Vector3f low = nodePosition(frame, 0), high = low;
    for (int i = 0; i < frame.nodeCount(); ++i) {
      low = low.cwiseMin(nodePosition(frame, i));
      high = high.cwiseMax(nodePosition(frame, i));
    }
    // The buoy reaches D/2 + a sideways and H + mast + lamp + a up; the anchor block 1 m.
    const float reach_m = static_cast<float>(0.5 * model.buoy.diameter_m + amplitude_m) + 1.0f;
    const float up_m = static_cast<float>(model.buoy.height_m + model.buoy.mastHeight_m + amplitude_m) + 1.0f;
    SCOPED_TRACE(elements);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(bounds.min_m[k], low[k]);
      EXPECT_GE(bounds.max_m[k], high[k]);
      EXPECT_GE(bounds.min_m[k], low[k] - reach_m);
      EXPECT_LE(bounds.max_m[k], high[k] + (k == 1 ? up_m : reach_m));
    }
  }
}

}  // namespace
}  // namespace buoysim
