#include "core/body/spar_loads.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/body/spar_waterline.hpp"

namespace buoysim {

namespace {

Mat3 crossMatrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// The added mass tensor T (kg) of a point at offset d, as seen by the padeye's acceleration and
// the angular acceleration: the point's acceleration is J alpha with J = [I, -[d]x].
void addPointMass(Mat6& mass, const Vec3& offset_m, const Mat3& tensor_kg) {
  const Mat3 d = crossMatrix(offset_m);
  mass.topLeftCorner<3, 3>() += tensor_kg;
  mass.topRightCorner<3, 3>() -= tensor_kg * d;
  mass.bottomLeftCorner<3, 3>() += d * tensor_kg;
  mass.bottomRightCorner<3, 3>() -= d * tensor_kg * d;
}

Vec3 normalPart(const Vec3& v, const Vec3& axis) { return v - v.dot(axis) * axis; }

// The water's motion at one axis point, stretched as the strips' (Ocean::waterMotionsAlongAxis).
Ocean::WaterMotion axisPointMotion(const Ocean& ocean, double t_s, const SparPose& pose, const AxisWaterline& waterline,
                                   double s_m) {
  Ocean::WaterMotion water;
  ocean.waterMotionsAlongAxis(pose.keel_m(), pose.axis, s_m, 0.0, t_s, waterline.elevation_m, {&water, 1});
  return water;
}

}  // namespace

void addPointForce(Vec6& load, const Vec3& offset_m, const Vec3& force_N) {
  load.head<3>() += force_N;
  load.tail<3>() += offset_m.cross(force_N);
}

SparLoad sparLoad(const SparModel& spar, const Ocean& ocean, const Wind& wind, double t_s, const SparPose& pose) {
  SparLoad result;
  const double rho = ocean.density_kg_m3(), g = ocean.gravity_m_s2();
  const Vec3& e = pose.axis;
  const Mat3 normalProjector = Mat3::Identity() - e * e.transpose();
  const AxisWaterline waterline = axisWaterline(pose.keel_m(), pose.axis, [&ocean, t_s](double x_m, double y_m) {
    return ocean.elevation_m(x_m, y_m, t_s);
  });
  const double waterline_m = waterline.height_m;
  thread_local std::vector<Ocean::WaterMotion> stripWater;  // the wet strips' (no allocation per call)
  result.waterline_m = std::clamp(waterline_m, 0.0, spar.length_m);

  addPointForce(result.load, pose.offset_m(spar.centreOfMass_m), Vec3(0.0, 0.0, spar.mass_kg * g));

  for (const SparCylinder& cylinder : spar.cylinders) {
    const double wetTop_m = std::clamp(waterline_m, cylinder.base_m, cylinder.top_m);
    const double wet_m = wetTop_m - cylinder.base_m;
    if (wet_m > 0.0) {  // buoyancy at the wet part's centre
      result.submergedVolume_m3 += cylinder.area_m2 * wet_m;
      addPointForce(result.load, pose.offset_m(cylinder.base_m + 0.5 * wet_m),
                    Vec3(0.0, 0.0, -rho * g * cylinder.area_m2 * wet_m));
    }
    if (waterline_m > cylinder.base_m && waterline_m < cylinder.top_m) {  // the waterplane's moment
      const double secondMoment_m4 = std::numbers::pi * std::pow(cylinder.diameter_m, 4) / 64.0;
      // rho g I_wp sin(tilt) (1 + tan^2(tilt) / 2): with the buoyancy on the axis, the wall-sided
      // righting arm sin(tilt) (GM + BM tan^2(tilt) / 2), exact while the waterplane cuts this
      // cylinder's wall only; rho g I_wp tilt for small tilts.
      const double cos2 = std::max(e.z() * e.z(), 1e-4), tan2 = (1.0 - cos2) / cos2;
      result.load.tail<3>() += rho * g * secondMoment_m4 * (1.0 + 0.5 * tan2) * e.cross(-Vec3::UnitZ());
    }
    const double strip_m = (cylinder.top_m - cylinder.base_m) / cylinder.strips;
    // The strips wholly under water, at their midpoints, in one call along the axis.
    const int wholeWet = static_cast<int>(std::clamp(std::floor((waterline_m - cylinder.base_m) / strip_m), 0.0,
                                                     static_cast<double>(cylinder.strips)));
    stripWater.resize(static_cast<std::size_t>(wholeWet));
    ocean.waterMotionsAlongAxis(pose.keel_m(), e, cylinder.base_m + 0.5 * strip_m, strip_m, t_s, waterline.elevation_m,
                                stripWater);
    for (int i = 0; i < cylinder.strips; ++i) {
      const double a_m = cylinder.base_m + i * strip_m, b_m = a_m + strip_m;
      const double wetEnd_m = i < wholeWet ? b_m : std::clamp(waterline_m, a_m, b_m);
      if (wetEnd_m > a_m) {  // the strip's wet part
        const double length_m = wetEnd_m - a_m, s_m = 0.5 * (a_m + wetEnd_m);
        const Ocean::WaterMotion water =
            i < wholeWet ? stripWater[static_cast<std::size_t>(i)] : axisPointMotion(ocean, t_s, pose, waterline, s_m);
        const Vec3 w = normalPart(water.velocity_m_s - pose.pointVelocity_m_s(s_m), e);
        const double volume_m3 = cylinder.area_m2 * length_m;
        const Vec3 force_N = 0.5 * rho * cylinder.dragNormal * cylinder.diameter_m * length_m * w.norm() * w +
                             rho * volume_m3 * (1.0 + cylinder.addedMassNormal) *
                                 normalPart(water.acceleration_m_s2, e);
        addPointForce(result.load, pose.offset_m(s_m), force_N);
        addPointMass(result.addedMass, pose.offset_m(s_m), rho * cylinder.addedMassNormal * volume_m3 * normalProjector);
      }
      if (wetEnd_m < b_m && wind.blows()) {  // the strip's dry part
        const double length_m = b_m - wetEnd_m, s_m = 0.5 * (wetEnd_m + b_m);
        const Vec3 w = normalPart(wind.velocity_m_s(pose.point_m(s_m)) - pose.pointVelocity_m_s(s_m), e);
        addPointForce(result.load, pose.offset_m(s_m),
                      0.5 * wind.airDensity_kg_m3() * cylinder.dragNormal * cylinder.diameter_m * length_m * w.norm() * w);
      }
    }
  }

  for (const SparFace& face : spar.faces) {
    if (!(face.height_m < waterline_m)) continue;
    const Ocean::WaterMotion water = axisPointMotion(ocean, t_s, pose, waterline, face.height_m);
    const double wa = (water.velocity_m_s - pose.pointVelocity_m_s(face.height_m)).dot(e);
    // The strips' buoyancy already carries the hydrostatic head of the surface where the axis
    // pierces it, rho g eta: the face adds the rest of the wave's pressure, p_d - rho g eta.
    const double pressure_Pa = water.dynamicPressure_Pa - rho * g * waterline.elevation_m;
    const double axialForce_N = 0.5 * rho * face.dragAxial * face.area_m2 * std::abs(wa) * wa +
                                face.facing * pressure_Pa * face.area_m2 +
                                face.addedMass_kg * water.acceleration_m_s2.dot(e);
    addPointForce(result.load, pose.offset_m(face.height_m), axialForce_N * e);
    addPointMass(result.addedMass, pose.offset_m(face.height_m), face.addedMass_kg * e * e.transpose());
  }

  if (spar.superstructureArea_m2 > 0.0 && wind.blows()) {
    const double s_m = spar.superstructureCentre_m;
    const Vec3 w = wind.velocity_m_s(pose.point_m(s_m)) - pose.pointVelocity_m_s(s_m);
    addPointForce(result.load, pose.offset_m(s_m),
                  0.5 * wind.airDensity_kg_m3() * spar.superstructureDrag * spar.superstructureArea_m2 * w.norm() * w);
  }
  return result;
}

}  // namespace buoysim
