#include "core/body/spar_loads.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {

Mat3 crossMatrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Vec3 normalPart(const Vec3& v, const Vec3& axis) { return v - v.dot(axis) * axis; }

// The sums of spar_loads.hpp: point forces, and the added mass of strips and faces.
struct LoadSums {
  Vec3 force_N = Vec3::Zero();
  Vec3 armForce_Nm = Vec3::Zero();  // sum (s - s_P) F
  Vec3 moment_Nm = Vec3::Zero();    // the waterplane's, which no point force carries
  double stripMass_kg = 0.0, stripMassArm_kg_m = 0.0, stripMassArm2_kg_m2 = 0.0, faceMass_kg = 0.0;

  void addForce(double arm_m, const Vec3& force) {
    force_N += force;
    armForce_Nm += arm_m * force;
  }
  void addStripMass(double arm_m, double mass_kg) {
    stripMass_kg += mass_kg;
    stripMassArm_kg_m += mass_kg * arm_m;
    stripMassArm2_kg_m2 += mass_kg * arm_m * arm_m;
  }
};

}  // namespace

SparLoad sparLoad(const SparModel& spar, const Ocean& ocean, const SparWater& water, const Wind& wind,
                  const SparPose& pose) {
  SparLoad result;
  const double rho = ocean.density_kg_m3(), g = ocean.gravity_m_s2();
  const Vec3& e = pose.axis;
  const double waterline_m = axisHeightAtElevation_m(pose.keel_m(), e, water.waterline.elevation_m);
  result.waterline_m = std::clamp(waterline_m, 0.0, spar.length_m);
  // An axis point's velocity v_P + omega x (s - s_P) e = v_P + (s - s_P) (omega x e).
  const Vec3 spin_1_s = pose.angularVelocity_rad_s.cross(e);
  const auto arm_m = [&pose](double s_m) { return s_m - pose.padeyeHeight_m; };
  LoadSums sums;

  sums.addForce(arm_m(spar.centreOfMass_m), Vec3(0.0, 0.0, spar.mass_kg * g));

  for (const SparCylinder& cylinder : spar.cylinders) {
    const double wetTop_m = std::clamp(waterline_m, cylinder.base_m, cylinder.top_m);
    const double wet_m = wetTop_m - cylinder.base_m;
    if (wet_m > 0.0) {  // buoyancy at the wet part's centre
      result.submergedVolume_m3 += cylinder.area_m2 * wet_m;
      sums.addForce(arm_m(cylinder.base_m + 0.5 * wet_m), Vec3(0.0, 0.0, -rho * g * cylinder.area_m2 * wet_m));
    }
    if (waterline_m > cylinder.base_m && waterline_m < cylinder.top_m) {  // the waterplane's moment
      const double secondMoment_m4 = std::numbers::pi * std::pow(cylinder.diameter_m, 4) / 64.0;
      // rho g I_wp sin(tilt) (1 + tan^2(tilt) / 2): with the buoyancy on the axis, the wall-sided
      // righting arm sin(tilt) (GM + BM tan^2(tilt) / 2), exact while the waterplane cuts this
      // cylinder's wall only; rho g I_wp tilt for small tilts.
      const double cos2 = std::max(e.z() * e.z(), 1e-4), tan2 = (1.0 - cos2) / cos2;
      sums.moment_Nm += rho * g * secondMoment_m4 * (1.0 + 0.5 * tan2) * e.cross(-Vec3::UnitZ());
    }
    const double strip_m = stripLength_m(cylinder);
    for (int i = 0; i < cylinder.strips; ++i) {
      const double a_m = cylinder.base_m + i * strip_m, b_m = a_m + strip_m;
      const WetStrip wet = wetStrip(a_m, b_m, waterline_m);
      if (wet.wetEnd_m > a_m) {  // the strip's wet part: Morison drag, Froude-Krylov, added mass
        const double s_m = wet.midpoint_m(), l_m = arm_m(s_m);
        const Ocean::WaterMotion& motion = water.strip(cylinder.firstStrip + i);
        const Vec3 w = normalPart(motion.velocity_m_s - (pose.padeyeVelocity_m_s + l_m * spin_1_s), e);
        const double volume_m3 = cylinder.area_m2 * wet.length_m();
        sums.addForce(l_m, 0.5 * rho * cylinder.dragNormal * cylinder.diameter_m * wet.length_m() * w.norm() * w +
                               rho * volume_m3 * (1.0 + cylinder.addedMassNormal) *
                                   normalPart(motion.acceleration_m_s2, e));
        sums.addStripMass(l_m, rho * cylinder.addedMassNormal * volume_m3);
      }
      if (wet.wetEnd_m < b_m && wind.blows()) {  // the strip's dry part: the wind's drag
        const double length_m = b_m - wet.wetEnd_m, s_m = 0.5 * (wet.wetEnd_m + b_m), l_m = arm_m(s_m);
        const Vec3 w = normalPart(wind.velocity_m_s(pose.point_m(s_m)) - (pose.padeyeVelocity_m_s + l_m * spin_1_s), e);
        sums.addForce(l_m, 0.5 * wind.airDensity_kg_m3() * cylinder.dragNormal * cylinder.diameter_m * length_m *
                               w.norm() * w);
      }
    }
  }

  for (std::size_t f = 0; f < spar.faces.size(); ++f) {
    const SparFace& face = spar.faces[f];
    if (!(face.height_m < waterline_m)) continue;
    const Ocean::WaterMotion& motion = water.face(static_cast<int>(f));
    const double l_m = arm_m(face.height_m);
    const double wa = (motion.velocity_m_s - (pose.padeyeVelocity_m_s + l_m * spin_1_s)).dot(e);
    // The strips' buoyancy already carries the hydrostatic head of the surface where the axis
    // pierces it, rho g eta: the face adds the rest of the wave's pressure, p_d - rho g eta.
    const double pressure_Pa = motion.dynamicPressure_Pa - rho * g * water.waterline.elevation_m;
    const double axialForce_N = 0.5 * rho * face.dragAxial * face.area_m2 * std::abs(wa) * wa +
                                face.facing * pressure_Pa * face.area_m2 +
                                face.addedMass_kg * motion.acceleration_m_s2.dot(e);
    sums.force_N += axialForce_N * e;  // along the axis through the padeye: no moment about it
    sums.faceMass_kg += face.addedMass_kg;
  }

  if (spar.superstructureArea_m2 > 0.0 && wind.blows()) {
    const double s_m = spar.superstructureCentre_m, l_m = arm_m(s_m);
    const Vec3 w = wind.velocity_m_s(pose.point_m(s_m)) - (pose.padeyeVelocity_m_s + l_m * spin_1_s);
    sums.addForce(l_m, 0.5 * wind.airDensity_kg_m3() * spar.superstructureDrag * spar.superstructureArea_m2 *
                           w.norm() * w);
  }

  result.load.head<3>() = sums.force_N;
  result.load.tail<3>() = e.cross(sums.armForce_Nm) + sums.moment_Nm;
  const Mat3 normal = Mat3::Identity() - e * e.transpose(), cross = crossMatrix(e);
  result.addedMass.topLeftCorner<3, 3>() = sums.stripMass_kg * normal + sums.faceMass_kg * e * e.transpose();
  result.addedMass.topRightCorner<3, 3>() = -sums.stripMassArm_kg_m * cross;
  result.addedMass.bottomLeftCorner<3, 3>() = sums.stripMassArm_kg_m * cross;
  result.addedMass.bottomRightCorner<3, 3>() = sums.stripMassArm2_kg_m2 * normal;
  return result;
}

SparLoad sparLoad(const SparModel& spar, const Ocean& ocean, const Wind& wind, double t_s, const SparPose& pose) {
  SparWater water;
  sampleSparWater(spar, ocean, t_s, pose, water);
  return sparLoad(spar, ocean, water, wind, pose);
}

}  // namespace buoysim
