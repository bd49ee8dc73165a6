#include "study/render_settings_from_scene.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim::study {

namespace {

ViewPreset viewPresetOf(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Side: return ViewPreset::Side;
    case CameraPreset::Top: return ViewPreset::Top;
    case CameraPreset::Follow: return ViewPreset::Follow;
    case CameraPreset::Perspective: break;
  }
  return ViewPreset::Perspective;
}

}  // namespace

RenderSettings renderSettingsFor(const VideoDef& video, const CameraDef& camera) {
  RenderSettings settings;
  settings.width_px = video.width;
  settings.height_px = video.height;
  settings.msaa = video.msaa;
  if (video.tension_max_N > video.tension_min_N)
    settings.tensionScale = TensionScale{video.tension_min_N, video.tension_max_N};
  settings.camera.preset = viewPresetOf(camera.preset);
  settings.camera.azimuth_deg = camera.azimuth_deg;
  settings.camera.elevation_deg = camera.elevation_deg;
  settings.camera.distance_m = camera.distance_m;
  settings.camera.fov_deg = camera.fov_deg;
  settings.camera.autoTarget = camera.auto_target;
  settings.camera.targetX_m = camera.target_x_m;
  settings.camera.targetZ_down_m = camera.target_z_m;
  return settings;
}

RenderSettings renderSettingsFor(const SceneDef& scene) { return renderSettingsFor(scene.video, scene.camera); }

RecorderOutputs recorderOutputsFor(const SceneDef& scene, const std::filesystem::path& outputDirectory) {
  RecorderOutputs outputs;
  if (scene.video.mp4) outputs.mp4 = outputDirectory / (scene.name + ".mp4");
  if (scene.video.png) outputs.pngDirectory = outputDirectory / "frames";
  outputs.mp4Settings.fps = scene.video.fps;
  outputs.mp4Settings.crf = scene.video.crf;
  outputs.mp4Settings.preset = scene.video.preset;
  return outputs;
}

std::vector<double> videoFrameTimes(const VideoDef& video, double simulationDuration_s) {
  std::vector<double> times_s;
  if (!(video.fps > 0.0)) return times_s;
  const double end_s = video.duration_s < 0.0 ? simulationDuration_s
                                              : std::min(video.start_s + video.duration_s, simulationDuration_s);
  // Frame k shows t = start + k / fps and lasts 1 / fps, so the video lasts exactly its
  // window; the tolerance keeps a frame that rounding would drop.
  const auto count = static_cast<long>(std::floor((end_s - video.start_s) * video.fps + 1e-6));
  for (long k = 0; k < count; ++k) times_s.push_back(video.start_s + static_cast<double>(k) / video.fps);
  return times_s;
}

}  // namespace buoysim::study
