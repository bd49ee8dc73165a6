// Where the GLSL files are at run time. In order: an explicit directory (command line),
// the BUOYSIM_SHADER_DIR environment variable, <executable>/../share/buoysim/shaders
// (installed), and the source tree's shaders/ (baked in at compile time). An explicit or
// environment directory that lacks the shaders is an error, never silently skipped.
#pragma once

#include <filesystem>

namespace buoysim {

std::filesystem::path findShaderDirectory(const std::filesystem::path& explicitDirectory = {});

}  // namespace buoysim
