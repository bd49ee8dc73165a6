// Everything a scene file says: the physical model, the run, and how to draw it.
#pragma once

#include <string>

#include "core/model/model_def.hpp"

namespace buoysim {

// What a video frame shows: the 3-D view alone, or the 3-D view with live report panels
// (the rope profile over its envelope so far, the top-tension trace with a cursor) in a
// strip on the right.
enum class VideoLayout { Plain, Report };

struct VideoDef {
  double start_s = 120.0;     // first frame time (simulated)
  double duration_s = 60.0;   // negative = to the end of the simulation
  double fps = 30.0;          // frames per simulated second, independent of the solver step
  int width = 1280;           // pixels (made even for yuv420p)
  int height = 720;
  int msaa = 4;               // samples; 0 or 1 = off
  bool mp4 = true;            // write <name>.mp4
  bool png = false;           // write frames/frame_000001.png ...
  int crf = 20;               // x264 constant rate factor (0 lossless .. 51)
  std::string preset = "veryfast";  // x264 preset
  std::string title;          // overlay title; empty = the scene's name
  double tension_min_N = 0.0;  // colour bar bottom, N
  double tension_max_N = 0.0;  // colour bar top, N; <= tension_min_N = automatic (study/video_colour_scale)
  VideoLayout layout = VideoLayout::Plain;
  double panel_fraction = 0.4;  // report layout: the share of the width given to the panels
};

// perspective: an orbit framing the whole system; side: the paper's X-Z plane, orthographic;
// top: a plan view from above, north (+X) up, east (+Y) right; follow: an orbit around the buoy.
enum class CameraPreset { Perspective, Side, Top, Follow };

struct CameraDef {
  CameraPreset preset = CameraPreset::Perspective;
  // The default perspective looks from the buoy's side, down the line towards the anchor
  // and the sun: the buoy near and large enough to see it heave, the line and the seabed
  // beyond it, and the sun's glitter on the sea.
  double azimuth_deg = 45.0;    // around the vertical axis; 0 = the paper's side view (X to the right),
                                // positive swings the camera towards +X (counter-clockwise from above)
  double elevation_deg = 22.0;  // above the horizon
  double distance_m = 0.0;      // 0 = frame the whole system automatically
  double fov_deg = 55.0;        // vertical field of view (perspective)
  double target_x_m = 0.0;      // look-at point (X, depth Z down) when not automatic
  double target_z_m = 0.0;
  bool auto_target = true;      // frame surface, buoy, rope and anchor
};

// What the run's statistics report beyond mean/std/max/min (MODEL.md "Irregular seas").
struct AnalysisDef {
  double storm_duration_s = 10800.0;  // T_s of the Rayleigh most probable maximum (3 h)
};

struct SceneDef {
  std::string name = "scene";  // output/<name>/ by default
  std::string description;
  ModelDef model;
  SimulationDef simulation;
  AnalysisDef analysis;
  VideoDef video;
  CameraDef camera;
};

}  // namespace buoysim
