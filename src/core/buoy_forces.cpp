#include "buoy_forces.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

double buoyDraft_m(const Model& model, const Ocean& ocean, double x_m, double z_m, double t_s) {
  return std::clamp(z_m - ocean.surfaceZ_m(x_m, t_s), 0.0, model.buoy.height_m);
}

BuoyLoad buoyLoad(const Model& model, const Ocean& ocean, double t_s, Vec2 position_m, Vec2 velocity_m_s,
                  Vec2 waterVelocity_m_s) {
  const BuoyModel& buoy = model.buoy;
  const double draft_m = buoyDraft_m(model, ocean, position_m.x, position_m.z, t_s);
  const double halfRho = 0.5 * ocean.density_kg_m3();
  const double wx = waterVelocity_m_s.x - velocity_m_s.x;  // W: water relative to the buoy
  const double wz = waterVelocity_m_s.z - velocity_m_s.z;
  // eq. 27-28, component-wise, on the wetted side area and (while afloat) the waterplane.
  const double dragX_N = halfRho * buoy.dragX * buoy.diameter_m * draft_m * wx * std::abs(wx);
  const double dragZ_N = draft_m > 0.0 ? halfRho * buoy.dragZ * buoy.waterplaneArea_m2 * wz * std::abs(wz) : 0.0;
  const double weight_N = buoy.mass_kg * ocean.gravity_m_s2();
  return {{dragX_N, weight_N - buoy.buoyancyCoeff_N_m * draft_m + dragZ_N}, draft_m};  // eq. 26
}

double addBuoyForces(const Model& model, const Ocean& ocean, double t_s, const Kinematics& kin, NodeForces& forces) {
  const BuoyLoad load = buoyLoad(model, ocean, t_s, {kin.x_m[0], kin.z_m[0]}, {kin.vx_m_s[0], kin.vz_m_s[0]},
                                 {kin.waterVx_m_s[0], kin.waterVz_m_s[0]});
  forces.add(0, load.force_N.x, load.force_N.z);
  return load.draft_m;
}

}  // namespace buoysim
