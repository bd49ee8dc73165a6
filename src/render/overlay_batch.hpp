// Screen-space 2-D geometry drawn over the scene: glyph quads from a font atlas, solid
// panels and the colour bar's gradient. Coordinates in pixels, y down from the top left.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/gpu_mesh.hpp"

namespace buoysim {

struct OverlayVertex {
  float position_px[2];
  float uv[2];  // into the font atlas; u < 0 = solid colour
  float colour[4];
};

class OverlayBatch {
 public:
  OverlayBatch();

  void clear();
  // A rectangle with one colour per corner: top-left, top-right, bottom-right, bottom-left.
  void addRectangle(const Eigen::Vector2f& topLeft_px, const Eigen::Vector2f& bottomRight_px,
                    const Eigen::Vector4f& topLeftColour, const Eigen::Vector4f& topRightColour,
                    const Eigen::Vector4f& bottomRightColour, const Eigen::Vector4f& bottomLeftColour);
  void addRectangle(const Eigen::Vector2f& topLeft_px, const Eigen::Vector2f& bottomRight_px,
                    const Eigen::Vector4f& colour) {
    addRectangle(topLeft_px, bottomRight_px, colour, colour, colour, colour);
  }
  // A textured quad (a glyph): pixel corners and atlas coordinates.
  void addGlyph(const Eigen::Vector2f& topLeft_px, const Eigen::Vector2f& bottomRight_px, const Eigen::Vector2f& uv0,
                const Eigen::Vector2f& uv1, const Eigen::Vector4f& colour);

  // Uploads and draws with the overlay program in use and the atlas bound.
  void draw();

 private:
  std::vector<OverlayVertex> vertices_;
  std::vector<std::uint32_t> indices_;
  GpuMesh mesh_;
};

}  // namespace buoysim
