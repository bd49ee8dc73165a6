// What a scene's video: and camera: blocks tell the renderer and the recorder
// (study/render_settings_from_scene): the picture, the colour scale and the camera, the
// outputs, and the frame times.
#include <gtest/gtest.h>

#include <filesystem>

#include "study/render_settings_from_scene.hpp"

namespace buoysim {
namespace {

TEST(RenderSettingsFor, TakesThePictureTheColourScaleAndTheCamera) {
  SceneDef scene;
  scene.video.width = 321;
  scene.video.height = 241;
  scene.video.msaa = 0;
  scene.camera.preset = CameraPreset::Top;
  scene.camera.azimuth_deg = -30.0;
  scene.camera.elevation_deg = 12.0;
  scene.camera.distance_m = 150.0;
  scene.camera.fov_deg = 40.0;
  scene.camera.auto_target = false;
  scene.camera.target_x_m = 20.0;
  scene.camera.target_z_m = 10.0;
  RenderSettings settings = study::renderSettingsFor(scene);
  EXPECT_EQ(settings.width_px, 321) << "made even by the renderer, not here";
  EXPECT_EQ(settings.height_px, 241);
  EXPECT_EQ(settings.msaa, 0);
  EXPECT_FALSE(settings.tensionScale) << "automatic by default";
  EXPECT_EQ(settings.camera.preset, ViewPreset::Top);
  EXPECT_EQ(settings.camera.azimuth_deg, -30.0);
  EXPECT_EQ(settings.camera.elevation_deg, 12.0);
  EXPECT_EQ(settings.camera.distance_m, 150.0);
  EXPECT_EQ(settings.camera.fov_deg, 40.0);
  EXPECT_FALSE(settings.camera.autoTarget);
  EXPECT_EQ(settings.camera.targetX_m, 20.0);
  EXPECT_EQ(settings.camera.targetZ_down_m, 10.0);

  scene.video.tension_min_N = 100.0;
  scene.video.tension_max_N = 900.0;
  settings = study::renderSettingsFor(scene);
  ASSERT_TRUE(settings.tensionScale);
  EXPECT_EQ(settings.tensionScale->min_N, 100.0);
  EXPECT_EQ(settings.tensionScale->max_N, 900.0);
  scene.video.tension_max_N = 100.0;
  EXPECT_FALSE(study::renderSettingsFor(scene).tensionScale) << "max <= min: automatic";
}

TEST(RenderSettingsFor, TheDefaultsOfTheRendererAreTheScenes) {
  const RenderSettings fromScene = study::renderSettingsFor(SceneDef{});
  const RenderSettings plain;
  EXPECT_EQ(fromScene.width_px, plain.width_px);
  EXPECT_EQ(fromScene.height_px, plain.height_px);
  EXPECT_EQ(fromScene.msaa, plain.msaa);
  EXPECT_EQ(fromScene.camera.preset, plain.camera.preset);
  EXPECT_EQ(fromScene.camera.azimuth_deg, plain.camera.azimuth_deg);
  EXPECT_EQ(fromScene.camera.elevation_deg, plain.camera.elevation_deg);
  EXPECT_EQ(fromScene.camera.distance_m, plain.camera.distance_m);
  EXPECT_EQ(fromScene.camera.fov_deg, plain.camera.fov_deg);
  EXPECT_EQ(fromScene.camera.autoTarget, plain.camera.autoTarget);
}

TEST(RecorderOutputsFor, TheScenesMp4AndFrames) {
  SceneDef scene;
  scene.name = "both";
  scene.video.png = true;
  scene.video.fps = 25.0;
  scene.video.crf = 18;
  scene.video.preset = "ultrafast";
  const std::filesystem::path directory = "/tmp/out";
  RecorderOutputs outputs = study::recorderOutputsFor(scene, directory);
  EXPECT_EQ(outputs.mp4, directory / "both.mp4");
  EXPECT_EQ(outputs.pngDirectory, directory / "frames");
  EXPECT_EQ(outputs.mp4Settings.fps, 25.0);
  EXPECT_EQ(outputs.mp4Settings.crf, 18);
  EXPECT_EQ(outputs.mp4Settings.preset, "ultrafast");
  scene.video.mp4 = false;
  scene.video.png = false;
  outputs = study::recorderOutputsFor(scene, directory);
  EXPECT_TRUE(outputs.mp4.empty());
  EXPECT_TRUE(outputs.pngDirectory.empty());
}

TEST(VideoFrameTimes, ExactTimesInsideTheWindow) {
  VideoDef video;
  video.start_s = 120.0;
  video.duration_s = 60.0;
  video.fps = 30.0;
  const auto times = study::videoFrameTimes(video, 600.0);
  ASSERT_EQ(times.size(), 1800u);
  EXPECT_DOUBLE_EQ(times.front(), 120.0);
  EXPECT_NEAR(times.back(), 120.0 + 1799.0 / 30.0, 1e-12);
  EXPECT_EQ(study::videoFrameTimes(video, 150.0).size(), 900u) << "clipped to the simulation";
  video.duration_s = -1.0;
  EXPECT_EQ(study::videoFrameTimes(video, 130.0).size(), 300u) << "negative duration: to the end";
}

}  // namespace
}  // namespace buoysim
