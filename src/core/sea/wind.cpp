#include "core/sea/wind.hpp"

#include <cmath>
#include <numbers>

#include "core/bearing.hpp"

namespace buoysim {

Wind::Wind(const WindDef& def)
    : speed_m_s_(def.speed_m_s),
      heading_(horizontalHeading(def.direction_deg * std::numbers::pi / 180.0)),
      referenceHeight_m_(def.reference_height_m),
      power_(def.profile == WindProfileType::Power),
      exponent_(def.power_exponent),
      airDensity_kg_m3_(def.air_density_kg_m3) {}

double Wind::direction_deg() const { return bearing_deg(heading_.x(), heading_.y()); }

Vec3 Wind::velocity_m_s(const Vec3& position_m) const {
  const double height_m = -position_m.z();
  if (speed_m_s_ == 0.0 || height_m <= 0.0) return Vec3::Zero();
  const double speed_m_s = power_ ? speed_m_s_ * std::pow(height_m / referenceHeight_m_, exponent_) : speed_m_s_;
  return speed_m_s * heading_;
}

}  // namespace buoysim
