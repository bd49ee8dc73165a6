// The wind over the sea (issue 21): a steady velocity that grows with the height above the
// mean surface (uniform, or the power law of DNV-RP-C205 3.2.2), blowing towards
// direction_deg. It loads a spar's dry strips and superstructure; the water knows nothing of it.
#pragma once

#include "core/model/model_def.hpp"
#include "core/vec3.hpp"

namespace buoysim {

class Wind {
 public:
  Wind() = default;
  explicit Wind(const WindDef& def);

  bool blows() const { return speed_m_s_ > 0.0; }
  // At the reference height (the profile's speed_m_s), and where it blows to, as a bearing
  // from north (+X) towards east (+Y), as the current's (core/bearing.hpp).
  double referenceSpeed_m_s() const { return speed_m_s_; }
  double referenceHeight_m() const { return referenceHeight_m_; }
  bool growsWithHeight() const { return power_; }  // the power law; uniform otherwise
  double direction_deg() const;
  double airDensity_kg_m3() const { return airDensity_kg_m3_; }
  // The air's velocity at a point (Z down): 0 at and below the mean surface.
  Vec3 velocity_m_s(const Vec3& position_m) const;

 private:
  double speed_m_s_ = 0.0;
  Vec3 heading_ = Vec3::UnitX();
  double referenceHeight_m_ = 10.0;
  bool power_ = false;
  double exponent_ = 0.12;
  double airDensity_kg_m3_ = 1.225;
};

}  // namespace buoysim
