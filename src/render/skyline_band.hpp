// Where the sea's outline can stand against the sky in a picture: the rows from just under
// the horizon up to the highest point any crest of the drawn sea reaches in the view. The
// background picture is drawn without multisampling at a fraction of the size, so a nearly
// level outline there (the crests a low eye sees above the horizon) comes out as flat runs
// joined by whole-pixel steps; only these rows need their edges smoothed (smooth_edges.frag).
// An eye above every crest sees the sea end at the horizon and no rows at all.
#pragma once

#include "render/camera.hpp"
#include "render/surface_patch.hpp"

namespace buoysim {

// A horizontal band of the picture in normalised device coordinates (y up).
struct NdcRows {
  float bottom = 0.0f, top = 0.0f;
  bool empty() const { return top <= bottom; }
};

// The band for `view` (perspective) over `patch`'s sea at its last advance, with `margin`
// (NDC, e.g. two of the background's rows) above and below; empty for the orthographic
// views and when no crest stands above the horizon.
NdcRows skylineRows(const CameraView& view, const SurfacePatch& patch, float margin);

}  // namespace buoysim
