# Renderer and video tests: pixels of a known scene, determinism, MP4 read back with FFmpeg.
pkg_check_modules(RENDER_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
pkg_check_modules(RENDER_TEST_STB REQUIRED IMPORTED_TARGET stb)

buoysim_add_test(test_render
  test_camera.cpp
  test_colormap.cpp
  test_foam_law.cpp
  test_frame_renderer.cpp
  test_lagrangian_surface.cpp
  test_sea_relief.cpp
  test_shader_errors.cpp
  test_skyline_smoothing.cpp
  test_spar_render.cpp
  test_system_bounds.cpp
  test_water_mesh.cpp
  test_water_rings.cpp
  test_whitecap_foam.cpp
)
target_link_libraries(test_render PRIVATE buoysim_render PkgConfig::RENDER_TEST_STB)

buoysim_add_test(test_video
  mp4_probe.cpp
  test_mp4_encoder.cpp
  test_png_sequence.cpp
  test_video_recorder.cpp
)
target_link_libraries(test_video PRIVATE buoysim_render buoysim_video PkgConfig::RENDER_TEST_FFMPEG
                      PkgConfig::RENDER_TEST_STB)

# A scene's video: and camera: blocks turned into the renderer's and the recorder's settings
# (study/render_settings_from_scene): the renderer itself takes no scene.
buoysim_add_test(test_render_settings test_render_settings.cpp)
target_link_libraries(test_render_settings PRIVATE buoysim_study)
