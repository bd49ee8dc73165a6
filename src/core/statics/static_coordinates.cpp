#include "core/statics/static_coordinates.hpp"

#include <cmath>

namespace buoysim {

namespace {

// A prescribed top off the vertical plane of the current pulls the line out of it.
bool topInPlane(const Model& model, const Vec3& heading) {
  if (!model.prescribedTop()) return true;
  const Vec3 top_m = model.top.at(0.0).position_m;
  const double across_m = std::abs(top_m.x() * heading.y() - top_m.y() * heading.x());
  return across_m <= 1e-12 * (1.0 + horizontalLength(top_m));
}

// The wind blows the buoy along its own direction: in the plane only if it blows along it.
bool windInPlane(const Model& model, const Vec3& heading) {
  if (model.prescribedTop() || !model.wind.blows()) return true;
  const Vec3 wind = model.wind.velocity_m_s(Vec3(0.0, 0.0, -1.0));
  return std::abs(wind.x() * heading.y() - wind.y() * heading.x()) <= 1e-12 * horizontalLength(wind);
}

}  // namespace

StaticCoordinates staticCoordinatesFor(const Model& model) {
  const CurrentProfile& current = model.ocean.current();
  if (current.isCalm() && !model.prescribedTop() && model.wind.blows()) {
    // Still water under a wind: the plane of the wind.
    const Vec3 wind = model.wind.velocity_m_s(Vec3(0.0, 0.0, -1.0));
    return {true, Vec3(wind / horizontalLength(wind))};
  }
  if (current.isCalm()) {
    // Still water: the plane through the anchor and a prescribed top (+X for a buoy).
    const Vec3 top_m = model.prescribedTop() ? model.top.at(0.0).position_m : Vec3::Zero();
    const double offset_m = horizontalLength(top_m);
    return {true, offset_m > 0.0 ? Vec3(top_m.x() / offset_m, top_m.y() / offset_m, 0.0) : Vec3(Vec3::UnitX())};
  }
  if (current.hasOneDirection()) {
    const Vec3 heading = horizontalHeading(current.direction_rad());
    if (topInPlane(model, heading) && windInPlane(model, heading)) return {true, heading};
  }
  return {false, Vec3::UnitX()};
}

}  // namespace buoysim
