#include "render/shader_locator.hpp"

#include <fmt/core.h>
#include <fmt/std.h>

#include <cstdlib>
#include <system_error>

#include "render/render_error.hpp"

#ifndef BUOYSIM_SOURCE_SHADER_DIR
#error "BUOYSIM_SOURCE_SHADER_DIR must name the source tree's shaders/ directory"
#endif

namespace buoysim {

namespace {

// Every program includes this file, so its presence marks a complete shader directory.
constexpr const char* kMarkerFile = "common.glsl";

bool holdsShaders(const std::filesystem::path& directory) {
  std::error_code error;
  return std::filesystem::is_regular_file(directory / kMarkerFile, error);
}

std::filesystem::path checked(const std::filesystem::path& directory, const char* origin) {
  if (!holdsShaders(directory)) {
    throw RenderError(fmt::format("shader directory {} (from {}) does not contain {}", directory, origin, kMarkerFile));
  }
  return directory;
}

}  // namespace

std::filesystem::path findShaderDirectory(const std::filesystem::path& explicitDirectory) {
  if (!explicitDirectory.empty()) return checked(explicitDirectory, "the command line");
  if (const char* fromEnvironment = std::getenv("BUOYSIM_SHADER_DIR"); fromEnvironment != nullptr && *fromEnvironment) {
    return checked(fromEnvironment, "BUOYSIM_SHADER_DIR");
  }
  std::error_code error;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto installed = executable.parent_path().parent_path() / "share" / "buoysim" / "shaders";
    if (holdsShaders(installed)) return installed;
  }
  return checked(BUOYSIM_SOURCE_SHADER_DIR, "the build's source tree; set BUOYSIM_SHADER_DIR");
}

}  // namespace buoysim
