#include "render/water_rings.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace buoysim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Rings halve their sectors towards the eye at most this many times (the outer count is a
// multiple of 2^kHalvings).
constexpr int kHalvings = 4;
// Beyond the sampled edges of the picture: the azimuths and the nearest ring get this much room.
constexpr double kAzimuthMargin_rad = 0.08;
constexpr double kNearMargin = 0.85;
constexpr int kEdgeSamples = 16;

double wrapped(double angle_rad) { return std::remainder(angle_rad, kTwoPi); }  // into [-pi, pi]

}  // namespace

WaterRings::WaterRings(const CameraView& view, double patchSpacing_m, double reliefReach_m, double amplitude_m,
                       double heave_m, double pixel_rad, double flatBeyond_m)
    : pixel_rad_(pixel_rad), flatBeyond_m_(flatBeyond_m) {
  eyeHeight_m_ = std::max(static_cast<double>(view.eye_m.y()), 0.0);
  const double lowEye_m = eyeHeight_m_ - heave_m;
  layout_.minCell_m = 0.5 * patchSpacing_m;
  // The rays along the picture's edges: where they meet the crests (y = amplitude, the
  // nearest water) and the troughs (y = -amplitude, the farthest), and their azimuths.
  const double forwardAzimuth_rad = std::atan2(view.forward.z(), view.forward.x());
  double nearest_m = std::numeric_limits<double>::max(), farthest_m = 0.0;
  double lowAzimuth_rad = 0.0, highAzimuth_rad = 0.0;
  bool horizon = false;
  const auto look = [&](float ndcX, float ndcY) {
    const Eigen::Vector3f d = (view.forward + view.right * (ndcX * view.tanHalfFovY * view.aspect) +
                               view.up * (ndcY * view.tanHalfFovY))
                                  .normalized();
    const double level = std::hypot(d.x(), d.z());
    if (level > 1e-6) {
      const double azimuth_rad = wrapped(std::atan2(d.z(), d.x()) - forwardAzimuth_rad);
      lowAzimuth_rad = std::min(lowAzimuth_rad, azimuth_rad);
      highAzimuth_rad = std::max(highAzimuth_rad, azimuth_rad);
    }
    if (d.y() > -1e-4f) {
      horizon = true;
      return;
    }
    const double down = -d.y();
    nearest_m = std::min(nearest_m, std::max(lowEye_m - amplitude_m, 0.0) / down * level);
    farthest_m = std::max(farthest_m, (eyeHeight_m_ + amplitude_m) / down * level);
  };
  for (int s = 0; s <= kEdgeSamples; ++s) {
    const float a = -1.0f + 2.0f * static_cast<float>(s) / kEdgeSamples;
    look(a, -1.0f);
    look(a, 1.0f);
    look(-1.0f, a);
    look(1.0f, a);
  }
  // Straight down in the picture: the sea all round the eye's ground point.
  const Eigen::Vector4f nadir = view.clipFromWorld * Eigen::Vector4f(view.eye_m.x(), view.eye_m.y() - 1.0f, view.eye_m.z(), 1.0f);
  const bool nadirVisible =
      nadir.w() > 0.0f && std::abs(nadir.x()) <= nadir.w() && std::abs(nadir.y()) <= nadir.w();
  double span_rad = highAzimuth_rad - lowAzimuth_rad + 2.0 * kAzimuthMargin_rad;
  if (nadirVisible || span_rad >= kTwoPi) {
    span_rad = kTwoPi;
    layout_.firstAzimuth_rad = forwardAzimuth_rad - std::numbers::pi;
    nearest_m = 0.0;
  } else {
    layout_.firstAzimuth_rad = forwardAzimuth_rad + lowAzimuth_rad - kAzimuthMargin_rad;
  }
  layout_.lastAzimuth_rad = layout_.firstAzimuth_rad + span_rad;
  layout_.horizonVisible = horizon;
  layout_.nearest_m = nearest_m == std::numeric_limits<double>::max() ? 0.0 : kNearMargin * nearest_m;
  const double visibleEnd_m = horizon ? std::numeric_limits<double>::max() : 1.1 * farthest_m;
  layout_.reliefEnd_m = std::min(reliefReach_m, visibleEnd_m);
  layout_.coverEnd_m = horizon ? kHorizonReach_m : visibleEnd_m;
  const int wanted = static_cast<int>(std::ceil(span_rad / kArcPerDistance));
  const int multiple = 1 << kHalvings;
  layout_.sectors = std::max(multiple, (wanted + multiple - 1) / multiple * multiple);
}

// A pixel's footprint grows with the distance from the eye, not from its ground point; a
// ring's depth dr at distance r, seen from the eye's height h, spans h dr / r^2 on the screen.
double WaterRings::depthAt(double r_m) const {
  const double onePixel_m = pixel_rad_ * r_m * r_m / std::max(eyeHeight_m_, 1.0);
  return std::max({layout_.minCell_m, kDepthPerDistance * std::hypot(r_m, eyeHeight_m_), onePixel_m});
}

double WaterRings::arcAt(double r_m) const {
  const double perDistance = r_m < flatBeyond_m_ ? kArcPerDistance : kFlatArcPerDistance;
  return std::max(layout_.minCell_m, perDistance * std::hypot(r_m, eyeHeight_m_));
}

std::vector<double> WaterRings::radii() const {
  std::vector<double> radii{layout_.nearest_m};
  double r_m = layout_.nearest_m, step_m = depthAt(r_m);
  while (r_m < layout_.reliefEnd_m) {
    step_m = depthAt(r_m);
    r_m += step_m;
    radii.push_back(r_m);
  }
  while (r_m < layout_.coverEnd_m) {
    step_m *= kFarGrowth;
    r_m = std::min(r_m + step_m, layout_.coverEnd_m);
    radii.push_back(r_m);
  }
  if (layout_.horizonVisible) radii.push_back(kHorizonRing_m);
  return radii;
}

void WaterRings::build(WaterGrid& grid) const {
  grid.vertices.clear();
  grid.indices.clear();
  const std::vector<double> radii = this->radii();
  const double span_rad = layout_.lastAzimuth_rad - layout_.firstAzimuth_rad;
  const bool fullTurn = span_rad >= kTwoPi - 1e-9;
  // Per ring: its vertices' indices and their azimuths (from the first azimuth, in
  // sectors of the outer rings' size), in order; a full turn repeats its first vertex at
  // the end. A ring at radius 0 (the eye's ground point in view) is its vertices all in one
  // place: the triangles to the next make a fan.
  struct Ring {
    std::vector<std::uint32_t> index;
    std::vector<double> azimuth;
  };
  std::vector<Ring> rings(radii.size());
  int previous = 0;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double r_m = radii[k];
    const double depth_m = k + 1 < radii.size() ? radii[k + 1] - radii[k] : radii[k] - radii[k - 1];
    // The fewest sectors (the most, halved at most kHalvings times) whose arc is no wider
    // than wanted; from one ring to the next at most twice as many or half as many.
    int count = layout_.sectors;
    for (int h = 0; h < kHalvings && count % 2 == 0 && r_m * span_rad / (count / 2) <= arcAt(r_m); ++h) count /= 2;
    if (k > 0) count = std::clamp(count, previous / 2, 2 * previous);
    previous = count;
    const double sector = static_cast<double>(layout_.sectors) / count;  // in outer sectors
    const auto cell = static_cast<float>(std::min(depth_m, std::max(r_m * span_rad / count, layout_.minCell_m)));
    // Every other ring of a wedge is turned by a quarter of its sector (a half would line up
    // with the next ring's vertices where it has twice as many), so that no edge runs
    // straight out from the eye but at the wedge's sides: seen from near the water such
    // edges stand upright in the picture, and a crest's outline would step along them.
    const bool turned = !fullTurn && k % 2 == 1;
    Ring& ring = rings[k];
    const auto add = [&](double azimuth) {
      const double angle_rad = layout_.firstAzimuth_rad + span_rad * azimuth / layout_.sectors;
      ring.index.push_back(static_cast<std::uint32_t>(grid.vertices.size()));
      ring.azimuth.push_back(azimuth);
      grid.vertices.push_back({static_cast<float>(r_m * std::cos(angle_rad)), static_cast<float>(r_m * std::sin(angle_rad)), cell});
    };
    if (turned) add(0.0);
    for (int s = 0; s < count; ++s) add(sector * (s + (turned ? 0.25 : 0.0)));
    if (fullTurn) {
      ring.index.push_back(ring.index.front());
      ring.azimuth.push_back(layout_.sectors);
    } else {
      add(layout_.sectors);
    }
  }
  // Between two rings, a zip: each triangle advances along whichever ring's next vertex
  // comes first in azimuth.
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
    const Ring &inner = rings[k], &outer = rings[k + 1];
    std::size_t i = 0, j = 0;
    while (i + 1 < inner.index.size() || j + 1 < outer.index.size()) {
      const bool innerNext = j + 1 == outer.index.size() ||
                             (i + 1 < inner.index.size() && inner.azimuth[i + 1] <= outer.azimuth[j + 1]);
      if (innerNext) {
        grid.indices.insert(grid.indices.end(), {inner.index[i], outer.index[j], inner.index[i + 1]});
        ++i;
      } else {
        grid.indices.insert(grid.indices.end(), {inner.index[i], outer.index[j], outer.index[j + 1]});
        ++j;
      }
    }
  }
}

}  // namespace buoysim
