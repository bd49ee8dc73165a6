#include "render/skyline_band.hpp"

#include <algorithm>

namespace buoysim {

NdcRows skylineRows(const CameraView& view, const SurfacePatch& patch, float margin) {
  // The drawn sea's height is a share (reliefWeight, the patch's fade) of eta, so it stands
  // no higher than max(eta, 0); beyond the patch it is flat at 0, seen at the horizon from
  // an eye above it and just over it from an eye in a trough below the mean level.
  if (view.orthographic || (patch.highestElevation_m() < view.eye_m.y() && view.eye_m.y() > 0.0f)) return {};
  const float horizon = view.horizonNdcY();
  float top = horizon;
  const std::vector<float>& texels = patch.surfaceLevels().front();
  const int n = patch.size();
  const auto spacing_m = static_cast<float>(patch.spacing_m());
  const Eigen::Vector2f origin_m = patch.origin_m().cast<float>();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float height_m = std::max(texels[static_cast<std::size_t>(SurfacePatch::kChannels * (j * n + i))], 0.0f);
      if (height_m <= view.eye_m.y()) continue;
      // World (x, y up, z) = physics (X, -Z, Y).
      const Eigen::Vector4f clip = view.clipFromWorld * Eigen::Vector4f(origin_m.x() + spacing_m * static_cast<float>(i), height_m,
                                                                          origin_m.y() + spacing_m * static_cast<float>(j), 1.0f);
      if (clip.w() <= 0.0f || std::abs(clip.x()) > 1.1f * clip.w()) continue;
      top = std::max(top, clip.y() / clip.w());
    }
  }
  if (view.eye_m.y() <= 0.0f) top = std::max(top, horizon + margin);  // the flat sea beyond the patch
  if (top <= horizon) return {};
  return {std::clamp(horizon - margin, -1.0f, 1.0f), std::clamp(top + margin, -1.0f, 1.0f)};
}

}  // namespace buoysim
