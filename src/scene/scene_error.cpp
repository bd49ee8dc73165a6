#include "scene/scene_error.hpp"

#include <fmt/format.h>

namespace buoysim {

namespace {

std::string joinLines(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics) {
    if (!text.empty()) text += '\n';
    text += diagnostic.format();
  }
  return text;
}

}  // namespace

std::string Diagnostic::format() const {
  if (where.line <= 0) return fmt::format("{}: error: {}", where.source, message);
  return fmt::format("{}:{}:{}: error: {}", where.source, where.line, where.column, message);
}

SceneError::SceneError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinLines(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace buoysim
