#include "report/software_version.hpp"

namespace buoysim {

std::string_view buoysimVersion() { return "buoysim " BUOYSIM_PROJECT_VERSION; }

}  // namespace buoysim
