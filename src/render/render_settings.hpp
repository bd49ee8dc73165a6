// What the renderer is told besides the frames: the picture's size and anti-aliasing, the
// colour scale of the tensions and where the camera stands. study/render_settings_from_scene
// builds it from a scene's video: and camera: blocks; the renderer knows no scene file (the
// encoder's settings, the frame times and the report layout's split are not its business).
#pragma once

#include <optional>

#include "render/colormap.hpp"

namespace buoysim {

// perspective: an orbit framing the whole system; side: the paper's X-Z plane, orthographic;
// top: a plan view from above, north (+X) up, east (+Y) right; follow: an orbit around the buoy.
enum class ViewPreset { Perspective, Side, Top, Follow };

struct CameraSettings {
  ViewPreset preset = ViewPreset::Perspective;
  double azimuth_deg = 45.0;    // around the vertical; 0 = the paper's side view (X to the right),
                                // positive swings the camera towards +X (counter-clockwise from above)
  double elevation_deg = 22.0;  // above the horizon
  double distance_m = 0.0;      // 0 = frame the whole system automatically
  double fov_deg = 55.0;        // vertical field of view (perspective)
  bool autoTarget = true;       // frame surface, buoy, rope and anchor; else look at the target
  double targetX_m = 0.0;
  double targetZ_down_m = 0.0;
};

struct RenderSettings {
  int width_px = 1280;  // made even and at least 16 (evenPixels)
  int height_px = 720;
  int msaa = 4;         // samples; 0 or 1 = off
  // The sea's relief: its mesh lifted to the drawn surface, so that crests hide what lies
  // behind them and break the horizon. Off, the mesh lies at the mean level under the same
  // shading, foam and waterlines (a comparison picture; frame_renderer.cpp).
  bool seaRelief = true;
  // The colour bar's tensions (a video's: study/video_colour_scale); none: covering the
  // reference frame's largest tension (TensionScale::covering).
  std::optional<TensionScale> tensionScale;
  CameraSettings camera;
};

}  // namespace buoysim
