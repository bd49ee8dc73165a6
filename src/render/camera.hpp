// Where the picture is taken from. World frame (metres): x = X of the physics (north), y UP
// (= -Z_down), z = Y (east); right-handed. Presets: a 3-D perspective orbit
// (azimuth/elevation/distance around a target), the paper's 2-D side view (orthographic
// onto the X-Z plane, seen from the east), a plan view from above (orthographic, north up,
// east right) and a perspective orbit that follows the buoy. Automatic framing fits the
// system's points (SystemBounds) into the part of the picture the overlay leaves free.
#pragma once

#include <Eigen/Core>

#include "render/render_settings.hpp"
#include "render/system_bounds.hpp"

namespace buoysim {

struct CameraView {
  Eigen::Matrix4f clipFromWorld = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye_m = Eigen::Vector3f::Zero();  // the orthographic views' eye sits at the near plane
  Eigen::Vector3f target_m = Eigen::Vector3f::Zero();  // the point looked at (perspective)
  Eigen::Vector3f forward = -Eigen::Vector3f::UnitZ();
  Eigen::Vector3f right = Eigen::Vector3f::UnitX();
  Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  bool orthographic = false;  // the side and plan views
  bool section = false;       // the side view: a diagram of the X-Z plane cut through the sea
  float tanHalfFovY = 0.36f;  // perspective
  float aspect = 16.0f / 9.0f;
  float orthoHalfHeight_m = 50.0f;  // orthographic

  // Size of one pixel, in metres, of a surface facing the camera at a world point.
  float metresPerPixel(const Eigen::Vector3f& world_m, int height_px) const;

  // Normalised device coordinates (x, y in [-1, 1], y up) of a world point.
  Eigen::Vector2f toNdc(const Eigen::Vector3f& world_m) const;
  // Pixel coordinates (x right, y down from the top-left corner) of a world point.
  Eigen::Vector2f toPixel(const Eigen::Vector3f& world_m, int width_px, int height_px) const;
  // NDC height of the horizon (perspective) or of the mean water line (side view); above
  // the picture (> 1) in the plan view, which shows no sky.
  float horizonNdcY() const;
  // World direction the sky is sampled in at an NDC point (a gradient in the side view).
  Eigen::Vector3f skyDirection(float ndcX, float ndcY) const;
};

class CameraRig {
 public:
  // buoyHeight_m sets the follow preset's distance (8 of it and 12 m, unless the settings give one).
  CameraRig(const CameraSettings& camera, const SystemBounds& bounds, int width_px, int height_px, double buoyHeight_m);
  // The view of one frame; the follow preset orbits the buoy's centre (a spar's waterline point).
  CameraView viewAt(const Eigen::Vector3f& buoyCentre_m) const;
  // A perspective view with its eye lifted straight up to eyeHeight_m (when lower), still
  // looking at its target: a low camera kept above a crest that passes under it.
  CameraView raised(const CameraView& view, float eyeHeight_m) const;

 private:
  CameraView orbit(const Eigen::Vector3f& target_m, double distance_m) const;
  CameraView lookingAt(const Eigen::Vector3f& eye_m, const Eigen::Vector3f& target_m) const;
  // An orthographic view along `forward` that fits the bounds' box into the free region.
  CameraView orthographicView(const Eigen::Vector3f& forward, const Eigen::Vector3f& right,
                              const Eigen::Vector3f& up) const;
  void frameAutomatically();

  CameraSettings def_;
  SystemBounds bounds_;
  float aspect_;
  double buoyHeight_m_;
  Eigen::Vector3f target_m_ = Eigen::Vector3f::Zero();
  double distance_m_ = 100.0;
};

}  // namespace buoysim
