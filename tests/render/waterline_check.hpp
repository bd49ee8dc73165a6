// The check of a hull's waterline in a picture: down the column through the hull's face
// towards the eye, the first pixel unlike the dry hull above is where the simulated elevation
// there projects, within a pixel and a half (the sea's relief tests, the spar's).
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "core/model/model.hpp"
#include "pixel_checks.hpp"
#include "render/camera.hpp"
#include "video/rgba_image.hpp"

namespace buoysim::test {

// axis_xz: the hull's axis where it pierces the sea (world x, z); radius_m: the hull's there;
// dryAbove_px: how far above the expected waterline the dry hull is sampled; offset_m: the
// largest difference of the sea's two readings at t_s, which must show as pixels.
inline void expectWaterlineIsSimulated(const Model& model, const CameraView& view, const RgbaImage& image,
                                       const Eigen::Vector2f& axis_xz, float radius_m, double t_s, double dryAbove_px,
                                       double offset_m, const std::string& saved) {
  const Eigen::Vector2f towardsEye = (Eigen::Vector2f(view.eye_m.x(), view.eye_m.z()) - axis_xz).normalized();
  Eigen::Vector3f front(axis_xz.x() + radius_m * towardsEye.x(), 0.0f, axis_xz.y() + radius_m * towardsEye.y());
  front.y() = static_cast<float>(model.ocean.elevation_m(front.x(), front.z(), t_s));
  const Eigen::Vector2f expected = view.toPixel(front, image.width, image.height);
  const float metresPerPixel = view.metresPerPixel(front, image.height);
  ASSERT_GT(offset_m, 5.0 * metresPerPixel) << "a time when a wrong waterline would show";
  const Rgb dry = pixelAt(image, expected.x(), expected.y() - dryAbove_px);
  ASSERT_GT(dry.r, 150.0) << saved;
  ASSERT_LT(dry.b, 0.6 * dry.r) << saved;
  const double waterline = firstRowUnlike(image, expected.x(), expected.y() - dryAbove_px, expected.y() + 25.0, dry);
  EXPECT_NEAR(waterline, expected.y(), 1.5) << "offset of the readings " << offset_m << " m at t = " << t_s
                                            << " s, a pixel " << metresPerPixel << " m, in " << saved;
}

}  // namespace buoysim::test
