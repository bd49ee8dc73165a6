#include "render/system_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/primitive_meshes.hpp"
#include "render/spar_mesh.hpp"
#include "render/system_palette.hpp"
#include "render/tube_mesh.hpp"

namespace buoysim {

namespace {

using palette::kDarkGrey;
using palette::kHullYellow;
using palette::kLightOff;
using palette::kLightOn;
const Eigen::Vector4f kClumpSteel(0.30f, 0.31f, 0.33f, 1.0f);
const Eigen::Vector4f kAnchorConcrete(0.86f, 0.84f, 0.79f, 1.0f);  // a fresh sinker block: it shows on the sand
constexpr int kTubeSides = 12;
constexpr int kHullSides = 40;
// Drawn rope width in pixels of a 720-line picture (resolution independent in the frame).
constexpr float kRopeRadiusPixels720 = 2.2f;

// The buoy's hull, the mast and the lamp at node 0 of the frame (the foam at its waterline
// is the sea's: water.frag).
void appendBuoy(const BuoyModel& buoy, const Frame& frame, const SystemLook& look, SystemMeshes& meshes) {
  const auto radius_m = static_cast<float>(0.5 * buoy.diameter_m);
  const auto height_m = static_cast<float>(buoy.height_m);
  const Eigen::Vector3f bottom = nodePosition(frame, 0);
  appendCylinder(bottom, radius_m, height_m, kHullSides, kHullYellow, meshes.solids, look.hullRows);
  const Eigen::Vector3f top = bottom + Eigen::Vector3f(0.0f, height_m, 0.0f);
  const auto mast_m = static_cast<float>(buoy.mastHeight_m);
  if (mast_m > 0.0f) {
    const float mastRadius_m = std::max(0.06f * radius_m, 0.5f * look.ropeRadius_m);
    appendCylinder(top, mastRadius_m, mast_m, 12, kDarkGrey, meshes.solids);
    const float lampRadius_m = std::max(0.12f * radius_m, 1.2f * look.ropeRadius_m);
    const Eigen::Vector3f lamp = top + Eigen::Vector3f(0.0f, mast_m + lampRadius_m, 0.0f);
    appendSphere(lamp, lampRadius_m, 16, look.lightOn ? kLightOn : kLightOff, meshes.glowing);
  }
}

}  // namespace

// The physics' (X, Y, Z down) in the renderer's y-up world (x = X, y = -Z, z = Y), which is
// right-handed like the physics frame.
Eigen::Vector3f worldPoint(const Vec3& physics_m) {
  return {static_cast<float>(physics_m.x()), static_cast<float>(-physics_m.z()), static_cast<float>(physics_m.y())};
}

Eigen::Vector3f nodePosition(const Frame& frame, int node) {
  const auto i = static_cast<std::size_t>(node);
  const double y_m = i < frame.nodeY_m.size() ? frame.nodeY_m[i] : 0.0;  // a frame without Y is planar
  return worldPoint(Vec3(frame.nodeX_m[i], y_m, frame.nodeZ_m[i]));
}

Eigen::Vector3f buoyCentre(const Model& model, const Frame& frame) {
  return nodePosition(frame, 0) + Eigen::Vector3f(0.0f, 0.5f * static_cast<float>(model.buoy.height_m), 0.0f);
}

double nodeTension_N(const Frame& frame, int node) {
  const auto& tension = frame.elementTension_N;
  const int elements = static_cast<int>(tension.size());
  if (elements == 0) return 0.0;
  const int above = std::clamp(node - 1, 0, elements - 1), below = std::clamp(node, 0, elements - 1);
  return 0.5 * (tension[static_cast<std::size_t>(above)] + tension[static_cast<std::size_t>(below)]);
}

SystemLook systemLookFor(const Model& model, float metresPerPixel, int height_px, double time_s) {
  SystemLook look;
  double ropeDiameter_m = 0.0;
  for (const double d : model.diameter_m) ropeDiameter_m = std::max(ropeDiameter_m, d);
  const float metresPerPixel720 = metresPerPixel * static_cast<float>(height_px) / 720.0f;
  look.ropeRadius_m = std::max(0.5f * static_cast<float>(ropeDiameter_m), kRopeRadiusPixels720 * metresPerPixel720);
  look.clumpRadius_m = 2.6f * look.ropeRadius_m;
  look.anchorHalfWidth_m = std::max(0.6f, 5.0f * look.ropeRadius_m);
  look.lightOn = model.hasSpar ? model.spar.lightCharacter.isOn(time_s) : std::fmod(std::max(time_s, 0.0), 4.0) < 0.5;
  return look;
}

void buildSystemMeshes(const Model& model, const Frame& frame, const TensionScale& scale, const SystemLook& look,
                       SystemMeshes& meshes) {
  MeshData& solids = meshes.solids;
  MeshData& glowing = meshes.glowing;
  solids.clear();
  meshes.rope.clear();
  glowing.clear();
  const int nodes = frame.nodeCount();
  if (nodes < 2) return;
  if (look.fairleadTop) {
    appendSphere(nodePosition(frame, 0), std::max(0.3f, 3.0f * look.ropeRadius_m), 20, kHullYellow, solids);
  } else if (model.hasSpar) {
    appendSpar(model.spar, sparPlacement(model.spar, frame), look, meshes);
  } else {
    appendBuoy(model.buoy, frame, look, meshes);
  }

  std::vector<Eigen::Vector3f> centres;
  std::vector<Eigen::Vector4f> colours;
  for (int i = 0; i < nodes; ++i) {
    centres.push_back(nodePosition(frame, i));
    const Eigen::Vector3f c = scale.colour(nodeTension_N(frame, i));
    colours.emplace_back(c.x(), c.y(), c.z(), 1.0f);
  }
  appendTube(centres, colours, look.ropeRadius_m, kTubeSides, meshes.rope);

  for (int i = 0; i < nodes && i < static_cast<int>(model.clumpNetWeight_N.size()); ++i) {
    if (model.clumpNetWeight_N[static_cast<std::size_t>(i)] != 0.0) {
      appendSphere(centres[static_cast<std::size_t>(i)], look.clumpRadius_m, 20, kClumpSteel, solids);
    }
  }
  const Eigen::Vector3f anchor = centres.back();
  const float half = look.anchorHalfWidth_m;
  appendBox(anchor + Eigen::Vector3f(0.0f, 0.35f * half, 0.0f), {half, 0.35f * half, 0.7f * half}, kAnchorConcrete, solids);
}

}  // namespace buoysim
