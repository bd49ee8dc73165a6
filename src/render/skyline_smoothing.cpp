#include "render/skyline_smoothing.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>

namespace buoysim {

SkylineSmoothing::SkylineSmoothing(const std::filesystem::path& shaderDirectory)
    : program_(shaderDirectory, "upscale.vert", "smooth_edges.frag"), band_(2 * sizeof(float), {{2, 0}}) {}

void SkylineSmoothing::uploadBand(float bottom, float top) {
  const float corners[] = {-1.0f, bottom, 1.0f, bottom, 1.0f, top, -1.0f, top};
  const std::uint32_t quad[] = {0, 1, 2, 0, 2, 3};
  band_.upload(corners, 4, quad);
}

void SkylineSmoothing::smooth(const RenderTarget& target, const NdcRows& rows, int unit) {
  // A background row beyond the band, so that its bilinear reading (drawRows) finds it all.
  const float row = 2.0f / static_cast<float>(target.backgroundHeight());
  uploadBand(std::max(rows.bottom - row, -1.0f), std::min(rows.top + row, 1.0f));
  target.bindForSmoothing();
  program_.use();
  program_.set("picture", unit);
  program_.set("texel", Eigen::Vector2f(1.0f / static_cast<float>(target.backgroundWidth()), row / 2.0f));
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_2D, target.backgroundTexture());
  band_.draw();
}

void SkylineSmoothing::drawRows(const RenderTarget& target, const NdcRows& rows, int unit) {
  uploadBand(rows.bottom, rows.top);
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_2D, target.smoothedBackgroundTexture());
  band_.draw();
}

}  // namespace buoysim
