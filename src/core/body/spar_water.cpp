#include "core/body/spar_water.hpp"

namespace buoysim {

namespace {
const Ocean::WaterMotion kStillWater{};
}  // namespace

const Ocean::WaterMotion& SparWater::strip(int g) const {
  if (wetStrips == 0) return kStillWater;
  return strips[static_cast<std::size_t>(std::min(g, wetStrips - 1))];
}

const Ocean::WaterMotion& SparWater::face(int f) const {
  if (f < wetFaces) return faces[static_cast<std::size_t>(f)];
  return strip(wetStrips - 1);
}

void sampleSparWater(const SparModel& spar, const Ocean& ocean, double t_s, const SparPose& pose, SparWater& water) {
  const Vec3 keel_m = pose.keel_m();
  water.waterline = axisWaterline(keel_m, pose.axis, [&ocean, t_s](double x_m, double y_m) {
    return ocean.elevation_m(x_m, y_m, t_s);
  });
  const double waterline_m = water.waterline.height_m;
  water.strips.resize(static_cast<std::size_t>(spar.stripCount));
  water.faces.resize(spar.faces.size());
  water.heights_m.clear();
  water.slots.clear();
  water.wetStrips = water.wetFaces = 0;
  // The wet faces and strips in height order: a cylinder's base face (if any) below its strips.
  std::size_t face = 0;
  const auto takeFacesBelow = [&](double height_m) {
    for (; face < spar.faces.size() && spar.faces[face].height_m <= height_m; ++face) {
      if (!(spar.faces[face].height_m < waterline_m)) return;
      water.heights_m.push_back(spar.faces[face].height_m);
      water.slots.push_back(-1 - static_cast<int>(face));
      water.wetFaces = static_cast<int>(face) + 1;
    }
  };
  for (const SparCylinder& cylinder : spar.cylinders) {
    takeFacesBelow(cylinder.base_m);
    const double strip_m = stripLength_m(cylinder);
    for (int i = 0; i < cylinder.strips; ++i) {
      const double a_m = cylinder.base_m + i * strip_m;
      const WetStrip wet = wetStrip(a_m, a_m + strip_m, waterline_m);
      if (!(wet.wetEnd_m > a_m)) break;
      water.heights_m.push_back(wet.midpoint_m());
      water.slots.push_back(cylinder.firstStrip + i);
      water.wetStrips = cylinder.firstStrip + i + 1;
    }
  }
  takeFacesBelow(spar.length_m);
  water.motions.resize(water.heights_m.size());
  ocean.waterMotionsAlongAxis(keel_m, pose.axis, water.heights_m, t_s, water.waterline.elevation_m, water.motions,
                              water.sea);
  for (std::size_t p = 0; p < water.slots.size(); ++p) {
    const int slot = water.slots[p];
    (slot >= 0 ? water.strips[static_cast<std::size_t>(slot)] : water.faces[static_cast<std::size_t>(-1 - slot)]) =
        water.motions[p];
  }
}

}  // namespace buoysim
