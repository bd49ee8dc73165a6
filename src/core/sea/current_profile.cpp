#include "core/sea/current_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {

constexpr double kDegree_rad = std::numbers::pi / 180.0;

}  // namespace

CurrentProfile::CurrentProfile(const CurrentDef& def, double depth_m)
    : type_(def.profile), depth_m_(depth_m), inverseExponent_(1.0 / def.power_exponent) {
  if (type_ == CurrentProfileType::Table) {
    // Directions are unwrapped down the table so that interpolation turns the short way
    // round (350 deg then 10 deg turns through 0, not through 180).
    double previous_rad = 0.0;
    for (size_t r = 0; r < def.table.size(); ++r) {
      double direction_rad = def.table[r].direction_deg * kDegree_rad;
      if (r > 0) direction_rad = previous_rad + std::remainder(direction_rad - previous_rad, 2.0 * std::numbers::pi);
      rows_.push_back({def.table[r].depth_m, def.table[r].speed_m_s, direction_rad});
      previous_rad = direction_rad;
    }
    calm_ = std::all_of(rows_.begin(), rows_.end(), [](const Row& row) { return row.speed_m_s == 0.0; });
    // One direction when every moving row points the same way.
    oneDirection_ = true;
    bool first = true;
    for (const Row& row : rows_) {
      if (row.speed_m_s == 0.0) continue;
      if (first) {
        direction_rad_ = row.direction_rad;
        first = false;
      } else if (std::abs(std::remainder(row.direction_rad - direction_rad_, 2.0 * std::numbers::pi)) > 1e-12) {
        oneDirection_ = false;
      }
    }
    if (!oneDirection_) direction_rad_ = rows_.front().direction_rad;
    return;
  }
  speed_m_s_ = def.speed_m_s;
  direction_rad_ = def.direction_deg * kDegree_rad;
  heading_ = horizontalHeading(direction_rad_);
  uniform_m_s_ = speed_m_s_ * heading_;
  calm_ = speed_m_s_ == 0.0;
}

double CurrentProfile::speed_m_s(double z_m) const { return horizontalLength(velocity_m_s(z_m)); }

double CurrentProfile::surfaceDirection_deg() const {
  const double degrees = direction_rad_ / kDegree_rad;
  const double wrapped = std::fmod(degrees, 360.0);
  return wrapped < 0.0 ? wrapped + 360.0 : wrapped;
}

Vec3 CurrentProfile::velocity_m_s(double z_m) const {
  switch (type_) {
    case CurrentProfileType::Uniform:
      return uniform_m_s_;
    case CurrentProfileType::Power: {
      const double height_m = depth_m_ - std::clamp(z_m, 0.0, depth_m_);  // above the seabed
      return speed_m_s_ * std::pow(height_m / depth_m_, inverseExponent_) * heading_;
    }
    case CurrentProfileType::Table: {
      if (z_m <= rows_.front().depth_m) return rows_.front().speed_m_s * horizontalHeading(rows_.front().direction_rad);
      if (z_m >= rows_.back().depth_m) return rows_.back().speed_m_s * horizontalHeading(rows_.back().direction_rad);
      const auto below = std::upper_bound(rows_.begin(), rows_.end(), z_m,
                                          [](double z, const Row& row) { return z < row.depth_m; });
      const Row& lower = *below;
      const Row& upper = *(below - 1);
      const double w = (z_m - upper.depth_m) / (lower.depth_m - upper.depth_m);
      const double speed = upper.speed_m_s + w * (lower.speed_m_s - upper.speed_m_s);
      const double direction = upper.direction_rad + w * (lower.direction_rad - upper.direction_rad);
      return speed * horizontalHeading(direction);
    }
  }
  return Vec3::Zero();
}

}  // namespace buoysim
