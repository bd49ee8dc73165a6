// A broken shader set-up must say what is wrong and where: the directory, or the file and
// line of a GLSL error (also inside an included file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "render/frame_renderer.hpp"
#include "render/render_error.hpp"
#include "render/shader_locator.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

std::string renderErrorOf(const RendererOptions& options) {
  const Model model(test::paperModelDef());
  const Frame frame = test::syntheticFrame(model, 0.0);
  try {
    FrameRenderer renderer(model, test::testPicture(64, 64, 0), "test", frame, options);
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

// A copy of the real shaders with `line` replaced in `file` (1-based).
std::filesystem::path brokenCopy(const std::string& name, const std::string& file, int line) {
  const auto directory = std::filesystem::temp_directory_path() / ("buoysim_broken_shaders_" + name);
  std::filesystem::remove_all(directory);
  std::filesystem::copy(findShaderDirectory(), directory);
  std::ifstream in(directory / file);
  std::stringstream out;
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) out << (n == line ? "  this is not GLSL;" : text) << '\n';
  in.close();
  std::ofstream(directory / file) << out.str();
  return directory;
}

TEST(ShaderErrors, MissingDirectoryIsNamed) {
  RendererOptions options;
  options.shaderDirectory = "/nonexistent/shaders";
  const std::string message = renderErrorOf(options);
  EXPECT_NE(message.find("/nonexistent/shaders"), std::string::npos) << message;
  EXPECT_NE(message.find("common.glsl"), std::string::npos) << message;
}

TEST(ShaderErrors, EnvironmentVariablePointingNowhereIsAnError) {
  ::setenv("BUOYSIM_SHADER_DIR", "/nonexistent/from-env", 1);
  std::string message;
  try {
    findShaderDirectory();
  } catch (const RenderError& e) {
    message = e.what();
  }
  ::unsetenv("BUOYSIM_SHADER_DIR");
  EXPECT_NE(message.find("BUOYSIM_SHADER_DIR"), std::string::npos) << message;
  EXPECT_NE(message.find("/nonexistent/from-env"), std::string::npos) << message;
}

TEST(ShaderErrors, CompileErrorNamesFileAndLine) {
  RendererOptions options;
  options.shaderDirectory = brokenCopy("fragment", "object.frag", 12);
  const std::string message = renderErrorOf(options);
  EXPECT_NE(message.find("object.frag:12:"), std::string::npos) << message;
  std::filesystem::remove_all(options.shaderDirectory);
}

TEST(ShaderErrors, ErrorInAnIncludedFileNamesThatFile) {
  RendererOptions options;
  options.shaderDirectory = brokenCopy("include", "common.glsl", 30);
  const std::string message = renderErrorOf(options);
  EXPECT_NE(message.find("common.glsl:30:"), std::string::npos) << message;
  std::filesystem::remove_all(options.shaderDirectory);
}

TEST(ShaderErrors, MissingFontIsNamed) {
  RendererOptions options;
  options.fontDirectory = "/nonexistent/fonts";
  const std::string message = renderErrorOf(options);
  EXPECT_NE(message.find("/nonexistent/fonts/DejaVuSans.ttf"), std::string::npos) << message;
}

}  // namespace
}  // namespace buoysim
