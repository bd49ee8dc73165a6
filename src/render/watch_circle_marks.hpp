// The watch circle drawn on the water in the plan view (camera preset `top`), as a harbour
// authority's chart shows it: a dashed circle about the anchor through the buoy's furthest
// position (the circle it stays inside), and a dashed ring of the 95 % radius about the
// buoy's mean position with a cross at that position. Flat strips in the world frame
// (x = X north, y up, z = Y east), facing up.
#pragma once

#include <Eigen/Core>

#include "analysis/watch_circle.hpp"
#include "render/mesh_data.hpp"

namespace buoysim {

struct WatchCircleLook {
  float height_m = 1.0f;     // world y of the marks: above the highest crest
  float lineWidth_m = 0.1f;  // a few pixels of the plan view
  Eigen::Vector4f colour = Eigen::Vector4f(0.98f, 0.90f, 0.62f, 1.0f);
};

// Appends the marks of `circle` (its largest distance, mean position and radius95_m,
// physics X and Y) about the anchor at (anchorX_m, anchorY_m). A circle narrower than a
// few line widths is left out: the cross then marks the mean position alone.
void appendWatchCircleMarks(const WatchCircle& circle, double anchorX_m, double anchorY_m,
                            const WatchCircleLook& look, MeshData& mesh);

}  // namespace buoysim
