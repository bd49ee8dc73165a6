// The software's name and version as the report's provenance gives it: "buoysim 0.1.0", from
// the CMake project's VERSION, so that it cannot drift from the build.
#pragma once

#include <string_view>

namespace buoysim {

std::string_view buoysimVersion();

}  // namespace buoysim
