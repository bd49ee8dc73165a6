#include "static_coordinates.hpp"

namespace buoysim {

StaticCoordinates staticCoordinatesFor(const Model& model) {
  const CurrentProfile& current = model.ocean.current();
  if (current.isCalm()) return {true, Vec3::UnitX()};
  if (current.hasOneDirection()) return {true, horizontalHeading(current.direction_rad())};
  return {false, Vec3::UnitX()};
}

}  // namespace buoysim
