// The foam shown on the water for a whitecap cover (foam.glsl's foamShown, near the eye,
// through the foam's texture), evaluated by the GPU over a stretch of sea: water without
// cover shows no foam at all, and the foam's share of the water grows with the cover up to
// nearly all of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <unistd.h>
#include <vector>

#include "render/gl_context.hpp"
#include "render/gpu_mesh.hpp"
#include "render/pattern_texture.hpp"
#include "render/procedural_textures.hpp"
#include "render/render_target.hpp"
#include "render/shader_locator.hpp"
#include "render/shader_program.hpp"

namespace buoysim {
namespace {

constexpr int kSide = 256;
constexpr float kStretch_m = 60.0f;  // the side of the sea probed: 2.5 tiles of the foam's texture
constexpr int kPatternUnit = 2;

// A shader directory with the real foam.glsl and common.glsl and a fragment shader that
// writes foamShown at each point of the stretch (the footprint of a pixel near the eye). One
// per test and process: ctest runs this file's tests at once, and a shader copied over while
// another test compiles it reads as empty.
std::filesystem::path probeShaders() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path directory = std::filesystem::temp_directory_path() /
                                          ("buoysim_foam_probe_" + test + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(directory);
  for (const char* file : {"common.glsl", "foam.glsl", "upscale.vert"}) {
    std::filesystem::copy_file(findShaderDirectory() / file, directory / file,
                               std::filesystem::copy_options::overwrite_existing);
  }
  std::ofstream(directory / "foam_probe.frag") << "#version 330 core\n"
                                                  "#include \"common.glsl\"\n"
                                                  "#include \"foam.glsl\"\n"
                                                  "in vec2 uv;\n"
                                                  "uniform float cover;\n"
                                                  "uniform float stretch_m;\n"
                                                  "out vec4 fragColour;\n"
                                                  "void main() { fragColour = vec4(foamShown(uv * stretch_m, cover, 0.02), 0.0, 0.0, 1.0); }\n";
  return directory;
}

// The foam shown over the stretch, per pixel (0 to 1), for each cover.
std::vector<std::vector<float>> foamOver(const std::vector<float>& covers) {
  GlContext context;
  const RenderTarget target(kSide, kSide, 1, 1.0);
  const std::filesystem::path shaders = probeShaders();
  const ShaderProgram probe(shaders, "upscale.vert", "foam_probe.frag", {"WHITECAPS"});
  std::filesystem::remove_all(shaders);  // compiled: the copies are not read again
  glActiveTexture(GL_TEXTURE0 + kPatternUnit);
  const GLuint pattern = patternTexture(foamTexture(512), 512);
  GpuMesh quad(2 * sizeof(float), {{2, 0}});
  const float corners[] = {-1.0f, -1.0f, 1.0f, -1.0f, 1.0f, 1.0f, -1.0f, 1.0f};
  const std::uint32_t indices[] = {0, 1, 2, 0, 2, 3};
  quad.upload(corners, 4, indices);
  std::vector<std::vector<float>> shown;
  std::vector<std::uint8_t> rgba(4 * kSide * kSide);
  for (const float cover : covers) {
    target.bindForBackground();
    probe.use();
    probe.set("foamPattern", kPatternUnit);
    probe.set("foamTile_m", kFoamTile_m);
    probe.set("foamAlong", Eigen::Vector2f(1.0f, 0.0f));
    probe.set("cover", cover);
    probe.set("stretch_m", kStretch_m);
    quad.draw();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kSide, kSide, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    std::vector<float> red(kSide * kSide);
    for (std::size_t k = 0; k < red.size(); ++k) red[k] = rgba[4 * k] / 255.0f;
    shown.push_back(std::move(red));
  }
  glDeleteTextures(1, &pattern);
  return shown;
}

float mean(const std::vector<float>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0f) / static_cast<float>(values.size());
}

TEST(FoamLaw, WaterWithoutCoverShowsNoFoam) {
  const std::vector<float> shown = foamOver({0.0f}).front();
  EXPECT_EQ(*std::max_element(shown.begin(), shown.end()), 0.0f);
}

TEST(FoamLaw, TheFoamsShareGrowsWithTheCoverToNearlyAllTheWater) {
  const std::vector<float> covers{0.2f, 0.4f, 0.6f, 0.8f, 1.0f};
  const std::vector<std::vector<float>> shown = foamOver(covers);
  for (std::size_t i = 1; i < covers.size(); ++i) {
    EXPECT_GT(mean(shown[i]), mean(shown[i - 1])) << "cover " << covers[i];
  }
  // Thick foam is white: at full cover the foam's light nearly replaces the water's.
  EXPECT_GT(mean(shown.back()), 0.7f);
  EXPECT_LT(mean(shown.front()), 0.05f);
}

}  // namespace
}  // namespace buoysim
