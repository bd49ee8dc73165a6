#include "render/spar_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "core/body/spar_frame.hpp"
#include "core/body/spar_pose.hpp"
#include "core/body/spar_waterline.hpp"
#include "render/primitive_meshes.hpp"
#include "render/system_palette.hpp"

namespace buoysim {

namespace {

using palette::kDarkGrey;
using palette::kHullYellow;

constexpr int kHullSides = 40;
constexpr int kFittingSides = 12;
constexpr float kRingLength_m = 0.25f;     // the longest ring of a wall along the hull
constexpr float kLanternRadius_m = 0.15f;  // a small marine lantern's lens, ~0.3 m across

// The body's axes in the world frame: x, y and e (up the hull).
struct WorldAxes {
  Eigen::Vector3f across, beside, along;
};

WorldAxes worldAxes(const SparPlacement& placement) {
  return {worldPoint(placement.rotation.col(0)), worldPoint(placement.rotation.col(1)), worldPoint(placement.axis())};
}

// The cylinders' walls and the faces between them, from the keel up.
void appendHull(const SparModel& spar, const SparPlacement& placement, const WorldAxes& axes, MeshData& solids) {
  const SparCylinder& deck = sparDeck(spar);
  const SparCylinder* below = nullptr;
  for (const SparCylinder& cylinder : spar.cylinders) {
    const Eigen::Vector4f& colour = cylinder.base_m < deck.base_m ? kDarkGrey : kHullYellow;
    const auto radius_m = static_cast<float>(0.5 * cylinder.diameter_m);
    const auto length_m = static_cast<float>(cylinder.top_m - cylinder.base_m);
    const Eigen::Vector3f base = worldPoint(placement.point_m(cylinder.base_m));
    const int rings = std::max(1, static_cast<int>(std::ceil(length_m / kRingLength_m)));
    appendCylinderWall(base, axes.along, axes.across, axes.beside, radius_m, length_m, kHullSides, rings, colour,
                       solids);
    // The face at its base: the keel's disc, or the annulus of the step from the one below,
    // facing down when this one is wider (in its colour), up when narrower (in the one below's).
    const float belowRadius_m = below == nullptr ? 0.0f : static_cast<float>(0.5 * below->diameter_m);
    if (below == nullptr) {
      appendDisc(base, axes.across, axes.beside, radius_m, kHullSides, -axes.along, colour, solids);
    } else if (radius_m != belowRadius_m) {
      const bool wider = radius_m > belowRadius_m;
      const float inner_m = std::min(radius_m, belowRadius_m), outer_m = std::max(radius_m, belowRadius_m);
      const Eigen::Vector4f& faceColour = wider ? colour : (below->base_m < deck.base_m ? kDarkGrey : kHullYellow);
      appendRing(base, axes.across, axes.beside, {inner_m, inner_m}, {outer_m, outer_m}, kHullSides,
                 wider ? Eigen::Vector3f(-axes.along) : axes.along, faceColour, solids);
    }
    below = &cylinder;
  }
  const SparCylinder& top = spar.cylinders.back();
  appendDisc(worldPoint(placement.point_m(top.top_m)), axes.across, axes.beside,
             static_cast<float>(0.5 * top.diameter_m), kHullSides, axes.along, kHullYellow, solids);
}

// The day-mark board, the mast up to it and to the lantern, and the lantern.
void appendTopside(const SparModel& spar, const SparPlacement& placement, const WorldAxes& axes, const SystemLook& look,
                   SystemMeshes& meshes) {
  const SparCylinder& top = spar.cylinders.back();
  const double side_m = std::sqrt(spar.superstructureArea_m2);
  double mastTop_m = spar.lightHeight_m;
  if (side_m > 0.0) {
    mastTop_m = std::max(mastTop_m, spar.superstructureCentre_m + 0.5 * side_m);
    Eigen::Matrix3f boardAxes;
    boardAxes << axes.across, axes.along, axes.beside;  // x_b, e, y_b: right-handed as x, -z, y
    const auto half_m = static_cast<float>(0.5 * side_m);
    appendBox(worldPoint(placement.point_m(spar.superstructureCentre_m)), boardAxes,
              {half_m, half_m, std::max(0.015f, 0.02f * half_m)}, kHullYellow, meshes.solids);
  }
  if (mastTop_m > top.top_m) {
    const float topRadius_m = static_cast<float>(0.5 * top.diameter_m);
    const float mastRadius_m = std::min(topRadius_m, std::max(0.35f * topRadius_m, 0.5f * look.ropeRadius_m));
    appendCylinderWall(worldPoint(placement.point_m(top.top_m)), axes.along, axes.across, axes.beside, mastRadius_m,
                       static_cast<float>(mastTop_m - top.top_m), kFittingSides, 1, kDarkGrey, meshes.solids);
  }
  appendSphere(worldPoint(placement.point_m(spar.lightHeight_m)), lanternRadius_m(look), 16,
               look.lightOn ? palette::kLightOn : palette::kLightOff, meshes.glowing);
}

// The shackle at the padeye, and the bridle up to the keel when the padeye hangs below it.
void appendPadeye(const SparModel& spar, const SparPlacement& placement, const WorldAxes& axes, const SystemLook& look,
                  MeshData& solids) {
  const Eigen::Vector3f padeye = worldPoint(placement.point_m(spar.padeye_m));
  if (spar.padeye_m < 0.0) {
    appendCylinderWall(padeye, axes.along, axes.across, axes.beside, 0.6f * look.ropeRadius_m,
                       static_cast<float>(-spar.padeye_m), kFittingSides, 1, kDarkGrey, solids);
  }
  appendSphere(padeye, 1.4f * look.ropeRadius_m, kFittingSides, kDarkGrey, solids);
}

}  // namespace

SparPlacement sparPlacement(const SparModel& spar, const Frame& frame) {
  SparPlacement placement;
  if (frame.spar) {
    const Frame::Spar& pose = *frame.spar;
    placement.keel_m = Vec3(pose.keel_m[0], pose.keel_m[1], pose.keel_m[2]);
    placement.rotation = eulerRotation(Vec3(pose.angles_rad[0], pose.angles_rad[1], pose.angles_rad[2]));
  } else {
    const double y_m = frame.nodeY_m.empty() ? 0.0 : frame.nodeY_m[0];
    placement.keel_m = Vec3(frame.nodeX_m[0], y_m, frame.nodeZ_m[0] + spar.padeye_m);
  }
  return placement;
}

double sparWaterline_m(const SparPlacement& placement, const SurfaceField& sea, double t_s) {
  return axisWaterline(placement.keel_m, placement.axis(),
                       [&sea, t_s](double x_m, double y_m) { return sea.elevation_m(x_m, y_m, t_s); })
      .height_m;
}

Eigen::Vector3f sparWaterlinePoint(const SparModel& spar, const SparPlacement& placement, const SurfaceField& sea,
                                   double t_s) {
  return worldPoint(placement.point_m(std::clamp(sparWaterline_m(placement, sea, t_s), 0.0, spar.length_m)));
}

double sparHeight_m(const SparModel& spar) {
  return std::max({spar.length_m, spar.superstructureCentre_m + 0.5 * std::sqrt(spar.superstructureArea_m2),
                   spar.lightHeight_m + kLanternRadius_m});
}

float lanternRadius_m(const SystemLook& look) { return std::max(kLanternRadius_m, 1.2f * look.ropeRadius_m); }

void appendSpar(const SparModel& spar, const SparPlacement& placement, const SystemLook& look, SystemMeshes& meshes) {
  const WorldAxes axes = worldAxes(placement);
  appendHull(spar, placement, axes, meshes.solids);
  appendTopside(spar, placement, axes, look, meshes);
  appendPadeye(spar, placement, axes, look, meshes.solids);
}

}  // namespace buoysim
