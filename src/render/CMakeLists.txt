# The headless renderer: OSMesa (llvmpipe) OpenGL, GLSL from shaders/, stb_truetype text.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(buoysim_render STATIC
  camera.cpp
  colormap.cpp
  font_atlas.cpp
  frame_renderer.cpp
  gl_context.cpp
  gpu_mesh.cpp
  hud_overlay.cpp
  hull_at_sea.cpp
  skyline_band.cpp
  skyline_smoothing.cpp
  lagrangian_surface.cpp
  lantern_halo.cpp
  overlay_batch.cpp
  pattern_texture.cpp
  primitive_meshes.cpp
  render_target.cpp
  sea_drawing.cpp
  procedural_textures.cpp
  shader_locator.cpp
  shader_program.cpp
  spar_mesh.cpp
  streamed_texture.cpp
  surface_field.cpp
  surface_patch.cpp
  system_bounds.cpp
  system_mesh.cpp
  tube_mesh.cpp
  video_recorder.cpp
  water_mesh.cpp
  water_rings.cpp
  watch_circle_marks.cpp
  whitecap_foam.cpp
  wind_ripples.cpp
)
target_include_directories(buoysim_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The waves' sums run in clones for AVX-512, AVX2 and baseline x86-64 that round alike
# (core/sea/simd/instruction_clones.hpp): no fused multiply-adds.
set_source_files_properties(lagrangian_surface.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# The source tree's shaders are the fallback when neither --shader-dir, BUOYSIM_SHADER_DIR
# nor an installed copy is found.
target_compile_definitions(buoysim_render PRIVATE BUOYSIM_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
# Only libOSMesa provides GL here: linking libGL as well makes GL calls silently do nothing.
target_link_libraries(buoysim_render PUBLIC buoysim_core buoysim_analysis_base buoysim_video Eigen3::Eigen fmt::fmt
                      PRIVATE buoysim_colour PkgConfig::OSMESA PkgConfig::STB buoysim_options)

# Installed next to the executable's prefix, where findShaderDirectory looks
# (<prefix>/bin/buoysim -> <prefix>/share/buoysim/shaders).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION share/buoysim/shaders)
