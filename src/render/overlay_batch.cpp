#include "render/overlay_batch.hpp"

#include <cstddef>

namespace buoysim {

namespace {

OverlayVertex vertex(const Eigen::Vector2f& position, const Eigen::Vector2f& uv, const Eigen::Vector4f& colour) {
  return {{position.x(), position.y()}, {uv.x(), uv.y()}, {colour.x(), colour.y(), colour.z(), colour.w()}};
}

}  // namespace

OverlayBatch::OverlayBatch()
    : mesh_(sizeof(OverlayVertex), {{2, offsetof(OverlayVertex, position_px)},
                                    {2, offsetof(OverlayVertex, uv)},
                                    {4, offsetof(OverlayVertex, colour)}}) {}

void OverlayBatch::clear() {
  vertices_.clear();
  indices_.clear();
}

void OverlayBatch::addRectangle(const Eigen::Vector2f& topLeft_px, const Eigen::Vector2f& bottomRight_px,
                                const Eigen::Vector4f& topLeftColour, const Eigen::Vector4f& topRightColour,
                                const Eigen::Vector4f& bottomRightColour, const Eigen::Vector4f& bottomLeftColour) {
  const auto first = static_cast<std::uint32_t>(vertices_.size());
  const Eigen::Vector2f solid(-1.0f, -1.0f);
  vertices_.push_back(vertex(topLeft_px, solid, topLeftColour));
  vertices_.push_back(vertex({bottomRight_px.x(), topLeft_px.y()}, solid, topRightColour));
  vertices_.push_back(vertex(bottomRight_px, solid, bottomRightColour));
  vertices_.push_back(vertex({topLeft_px.x(), bottomRight_px.y()}, solid, bottomLeftColour));
  indices_.insert(indices_.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
}

void OverlayBatch::addGlyph(const Eigen::Vector2f& topLeft_px, const Eigen::Vector2f& bottomRight_px,
                            const Eigen::Vector2f& uv0, const Eigen::Vector2f& uv1, const Eigen::Vector4f& colour) {
  const auto first = static_cast<std::uint32_t>(vertices_.size());
  vertices_.push_back(vertex(topLeft_px, uv0, colour));
  vertices_.push_back(vertex({bottomRight_px.x(), topLeft_px.y()}, {uv1.x(), uv0.y()}, colour));
  vertices_.push_back(vertex(bottomRight_px, uv1, colour));
  vertices_.push_back(vertex({topLeft_px.x(), bottomRight_px.y()}, {uv0.x(), uv1.y()}, colour));
  indices_.insert(indices_.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
}

void OverlayBatch::draw() {
  mesh_.upload(vertices_.data(), vertices_.size(), indices_);
  mesh_.draw();
}

}  // namespace buoysim
