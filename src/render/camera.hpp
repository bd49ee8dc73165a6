// Where the picture is taken from. World frame (metres): x = X of the physics (right),
// y UP (= -Z_down), z across the waves, towards the side-view camera. Presets: a 3-D
// perspective orbit (azimuth/elevation/distance around a target), the paper's 2-D side
// view (orthographic onto the X-Z plane) and a perspective orbit that follows the buoy.
// Automatic framing fits the whole system (surface, buoy and mast, rope, anchor) into
// the part of the picture the overlay leaves free.
#pragma once

#include <Eigen/Core>

#include "scene/scene_def.hpp"

namespace buoysim {

// The region the camera must show, in the world frame's x-y plane.
struct SystemBounds {
  double xMin_m = 0.0;
  double xMax_m = 0.0;
  double yMin_m = 0.0;  // the seabed, -h
  double yMax_m = 0.0;  // the mast top
};

struct CameraView {
  Eigen::Matrix4f clipFromWorld = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye_m = Eigen::Vector3f::Zero();  // the side view's eye sits at the near plane
  Eigen::Vector3f forward = -Eigen::Vector3f::UnitZ();
  Eigen::Vector3f right = Eigen::Vector3f::UnitX();
  Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  bool orthographic = false;
  float tanHalfFovY = 0.36f;  // perspective
  float aspect = 16.0f / 9.0f;
  float orthoHalfHeight_m = 50.0f;  // side view

  // Size of one pixel, in metres, of a surface facing the camera at a world point.
  float metresPerPixel(const Eigen::Vector3f& world_m, int height_px) const;

  // Normalised device coordinates (x, y in [-1, 1], y up) of a world point.
  Eigen::Vector2f toNdc(const Eigen::Vector3f& world_m) const;
  // Pixel coordinates (x right, y down from the top-left corner) of a world point.
  Eigen::Vector2f toPixel(const Eigen::Vector3f& world_m, int width_px, int height_px) const;
  // NDC height of the horizon (perspective) or of the mean water line (side view).
  float horizonNdcY() const;
  // World direction the sky is sampled in at an NDC point (a gradient in the side view).
  Eigen::Vector3f skyDirection(float ndcX, float ndcY) const;
};

class CameraRig {
 public:
  CameraRig(const CameraDef& def, const SystemBounds& bounds, int width_px, int height_px, double buoyHeight_m);
  // The view of one frame; the follow preset orbits the buoy's centre.
  CameraView viewAt(const Eigen::Vector3f& buoyCentre_m) const;
  const CameraDef& def() const { return def_; }

 private:
  CameraView orbit(const Eigen::Vector3f& target_m, double distance_m) const;
  CameraView sideView() const;
  void frameAutomatically();

  CameraDef def_;
  SystemBounds bounds_;
  float aspect_;
  double buoyHeight_m_;
  Eigen::Vector3f target_m_ = Eigen::Vector3f::Zero();
  double distance_m_ = 100.0;
};

}  // namespace buoysim
