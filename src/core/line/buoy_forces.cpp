#include "core/line/buoy_forces.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

double buoyDraft_m(const Model& model, const Ocean& ocean, const Vec3& position_m, double t_s) {
  return std::clamp(position_m.z() - ocean.surfaceZ_m(position_m.x(), position_m.y(), t_s), 0.0, model.buoy.height_m);
}

BuoyLoad buoyLoad(const Model& model, const Ocean& ocean, double t_s, const Vec3& position_m,
                  const Vec3& velocity_m_s, const Vec3& waterVelocity_m_s) {
  const BuoyModel& buoy = model.buoy;
  const double draft_m = buoyDraft_m(model, ocean, position_m, t_s);
  const double halfRho = 0.5 * ocean.density_kg_m3();
  const Vec3 w = waterVelocity_m_s - velocity_m_s;  // W: water relative to the buoy
  // eq. 27-28: the horizontal drag of an upright cylinder is isotropic, on the wetted side
  // area D_b s and the horizontal relative velocity W_h (MODEL.md, "Three dimensions");
  // the vertical drag acts on the waterplane area while the buoy is afloat.
  const double horizontalFactor = halfRho * buoy.dragX * buoy.diameter_m * draft_m;
  const double horizontalSpeed_m_s = horizontalLength(w);
  const double dragZ_N = draft_m > 0.0 ? halfRho * buoy.dragZ * buoy.waterplaneArea_m2 * w.z() * std::abs(w.z()) : 0.0;
  const double weight_N = buoy.mass_kg * ocean.gravity_m_s2();
  const Vec3 wind_N = buoyWindForce_N(model, position_m, velocity_m_s, draft_m);
  return {{horizontalFactor * w.x() * horizontalSpeed_m_s + wind_N.x(), horizontalFactor * w.y() * horizontalSpeed_m_s + wind_N.y(),
           weight_N - buoy.buoyancyCoeff_N_m * draft_m + dragZ_N},  // eq. 26
          draft_m};
}

// The wind on the dry side of the cylinder, D_b (H_b - s) with C_X, at the wind speed at the dry
// part's centre, (H_b - s) / 2 above the waterline: 1/2 rho_air C_X D_b (H_b - s) |W| W with W the
// wind relative to the buoy, horizontally. The mast is drawn only and carries none.
Vec3 buoyWindForce_N(const Model& model, const Vec3& position_m, const Vec3& velocity_m_s, double draft_m) {
  if (!model.wind.blows()) return Vec3::Zero();
  const BuoyModel& buoy = model.buoy;
  const double dry_m = buoy.height_m - draft_m;
  if (!(dry_m > 0.0)) return Vec3::Zero();
  const Vec3 centre_m = position_m - (draft_m + 0.5 * dry_m) * Vec3::UnitZ();
  Vec3 w = model.wind.velocity_m_s(centre_m) - velocity_m_s;
  w.z() = 0.0;
  return 0.5 * model.wind.airDensity_kg_m3() * buoy.dragX * buoy.diameter_m * dry_m * horizontalLength(w) * w;
}

// Of eq. 26-28: d/dZ (c_h s W_h |W_h|, -B_Z s) ds/dZ, and by the velocity (W = water - buoy):
// -c_h s (|W_h| I + W_h W_h^T / |W_h|) horizontally, -2 c_z |W_z| vertically while afloat.
BuoyLoadDerivatives buoyLoadDerivatives(const Model& model, const Ocean& ocean, double t_s, const Vec3& position_m,
                                        const Vec3& velocity_m_s, const Vec3& waterVelocity_m_s) {
  const BuoyModel& buoy = model.buoy;
  BuoyLoadDerivatives result;
  const double unclamped_m = position_m.z() - ocean.surfaceZ_m(position_m.x(), position_m.y(), t_s);
  const double draft_m = std::clamp(unclamped_m, 0.0, buoy.height_m);
  const double halfRho = 0.5 * ocean.density_kg_m3();
  const Vec3 w = waterVelocity_m_s - velocity_m_s;
  const double horizontalFactor_kg_m2 = halfRho * buoy.dragX * buoy.diameter_m;  // per metre of draft
  const double horizontalSpeed_m_s = horizontalLength(w);
  if (unclamped_m > 0.0 && unclamped_m < buoy.height_m) {  // ds/dZ = 1
    result.byPosition(0, 2) = horizontalFactor_kg_m2 * w.x() * horizontalSpeed_m_s;
    result.byPosition(1, 2) = horizontalFactor_kg_m2 * w.y() * horizontalSpeed_m_s;
    result.byPosition(2, 2) = -buoy.buoyancyCoeff_N_m;
  }
  if (horizontalSpeed_m_s > 0.0) {
    const double factor = horizontalFactor_kg_m2 * draft_m;
    result.byVelocity(0, 0) = -factor * (horizontalSpeed_m_s + w.x() * w.x() / horizontalSpeed_m_s);
    result.byVelocity(0, 1) = -factor * w.x() * w.y() / horizontalSpeed_m_s;
    result.byVelocity(1, 0) = result.byVelocity(0, 1);
    result.byVelocity(1, 1) = -factor * (horizontalSpeed_m_s + w.y() * w.y() / horizontalSpeed_m_s);
  }
  if (draft_m > 0.0) result.byVelocity(2, 2) = -2.0 * halfRho * buoy.dragZ * buoy.waterplaneArea_m2 * std::abs(w.z());
  if (model.wind.blows() && draft_m < buoy.height_m) {
    // The wind's drag by the dry area (ds/dZ = 1 while afloat) and by the buoy's horizontal
    // velocity; the wind's change with height is left out, as the water's gradients are.
    const double dry_m = buoy.height_m - draft_m;
    if (unclamped_m > 0.0 && unclamped_m < buoy.height_m) {
      const Vec3 wind_N = buoyWindForce_N(model, position_m, velocity_m_s, draft_m);
      result.byPosition(0, 2) -= wind_N.x() / dry_m;
      result.byPosition(1, 2) -= wind_N.y() / dry_m;
    }
    const Vec3 centre_m = position_m - (draft_m + 0.5 * dry_m) * Vec3::UnitZ();
    const Vec3 a = model.wind.velocity_m_s(centre_m) - velocity_m_s;
    const double speed_m_s = horizontalLength(a);
    if (speed_m_s > 0.0) {
      const double factor = 0.5 * model.wind.airDensity_kg_m3() * buoy.dragX * buoy.diameter_m * dry_m;
      result.byVelocity(0, 0) -= factor * (speed_m_s + a.x() * a.x() / speed_m_s);
      result.byVelocity(0, 1) -= factor * a.x() * a.y() / speed_m_s;
      result.byVelocity(1, 0) -= factor * a.x() * a.y() / speed_m_s;
      result.byVelocity(1, 1) -= factor * (speed_m_s + a.y() * a.y() / speed_m_s);
    }
  }
  return result;
}

double addBuoyForces(const Model& model, const Ocean& ocean, double t_s, const Kinematics& kin, NodeForces& forces) {
  const BuoyLoad load =
      buoyLoad(model, ocean, t_s, kin.position_m[0], kin.velocity_m_s[0], kin.waterVelocity_m_s[0]);
  forces.add(0, load.force_N);
  return load.draft_m;
}

}  // namespace buoysim
