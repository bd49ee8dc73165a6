#include "render/watch_circle_marks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {

constexpr float kDashLengthInWidths = 8.0f;  // dash and gap alike
constexpr int kMinDashes = 24;
constexpr int kSubdivisionsPerDash = 4;  // a dash follows the circle's curve
constexpr float kCrossArmInWidths = 6.0f;
constexpr float kSmallestRadiusInWidths = 4.0f;

// The strip of half-width w along the plan-view polyline (x, z) at height y.
void appendStrip(const Eigen::Vector2f* points, int count, float y_m, float halfWidth_m, const Eigen::Vector4f& colour,
                 MeshData& mesh) {
  const Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  const std::uint32_t first = mesh.nextIndex();
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2f along = points[std::min(i + 1, count - 1)] - points[std::max(i - 1, 0)];
    const Eigen::Vector2f side = Eigen::Vector2f(-along.y(), along.x()).normalized() * halfWidth_m;
    mesh.addVertex({points[i].x() - side.x(), y_m, points[i].y() - side.y()}, up, colour);
    mesh.addVertex({points[i].x() + side.x(), y_m, points[i].y() + side.y()}, up, colour);
  }
  for (int i = 0; i + 1 < count; ++i) {
    const auto a = first + 2 * static_cast<std::uint32_t>(i);
    mesh.addQuad(a, a + 1, a + 3, a + 2);
  }
}

// A dashed circle; nothing if it is too small to read as one.
void appendDashedCircle(const Eigen::Vector2f& centre, float radius_m, const WatchCircleLook& look, MeshData& mesh) {
  const float w = look.lineWidth_m;
  if (!(radius_m >= kSmallestRadiusInWidths * w)) return;
  const float circumference_m = 2.0f * std::numbers::pi_v<float> * radius_m;
  const int dashes = std::max(kMinDashes, static_cast<int>(circumference_m / (2.0f * kDashLengthInWidths * w)));
  for (int d = 0; d < dashes; ++d) {
    Eigen::Vector2f points[kSubdivisionsPerDash + 1];
    for (int i = 0; i <= kSubdivisionsPerDash; ++i) {
      // The dash takes the first half of its sector.
      const float turns = (static_cast<float>(d) + 0.5f * static_cast<float>(i) / kSubdivisionsPerDash) / static_cast<float>(dashes);
      const float angle = 2.0f * std::numbers::pi_v<float> * turns;
      points[i] = centre + radius_m * Eigen::Vector2f(std::cos(angle), std::sin(angle));
    }
    appendStrip(points, kSubdivisionsPerDash + 1, look.height_m, 0.5f * w, look.colour, mesh);
  }
}

}  // namespace

void appendWatchCircleMarks(const WatchCircle& circle, double anchorX_m, double anchorY_m,
                            const WatchCircleLook& look, MeshData& mesh) {
  // Plan-view points are (world x, world z) = (X, Y).
  const Eigen::Vector2f anchor(static_cast<float>(anchorX_m), static_cast<float>(anchorY_m));
  const Eigen::Vector2f mean(static_cast<float>(circle.meanX_m), static_cast<float>(circle.meanY_m));
  appendDashedCircle(anchor, static_cast<float>(circle.maxDistance_m), look, mesh);
  appendDashedCircle(mean, static_cast<float>(circle.radius95_m), look, mesh);
  const float arm_m = kCrossArmInWidths * look.lineWidth_m;
  for (const Eigen::Vector2f& direction : {Eigen::Vector2f(1.0f, 1.0f), Eigen::Vector2f(1.0f, -1.0f)}) {
    const Eigen::Vector2f half = arm_m * direction.normalized();
    const Eigen::Vector2f arm[] = {mean - half, mean + half};
    appendStrip(arm, 2, look.height_m, 0.75f * look.lineWidth_m, look.colour, mesh);
  }
}

}  // namespace buoysim
