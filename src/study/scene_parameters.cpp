#include "study/scene_parameters.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <string_view>

#include "scene/scene_schema.hpp"

namespace buoysim::study {

namespace {

// A longer value (a description) is printed whole and pushes its row's later columns.
constexpr std::size_t kValueColumnMax = 24;

}  // namespace

namespace detail {

std::string originText(const SourceLocation& where) {
  if (where.line <= 0) return where.source;
  return fmt::format("{}:{}:{}", where.source, where.line, where.column);
}

}  // namespace detail

std::vector<ParameterRow> sceneParameters(const LoadedScene& loaded) {
  return recordParameters(loaded.scene, loaded.origins,
                          [](std::string_view key) { return std::string(unitOfKey(key).value_or("?")); });
}

std::string parameterTable(const std::vector<ParameterRow>& rows) {
  std::size_t pathWidth = std::string_view("parameter").size();
  std::size_t valueWidth = std::string_view("value").size();
  std::size_t unitWidth = std::string_view("unit").size();
  for (const ParameterRow& row : rows) {
    pathWidth = std::max(pathWidth, row.keyPath.size());
    valueWidth = std::max(valueWidth, std::min(row.value.size(), kValueColumnMax));
    unitWidth = std::max(unitWidth, row.unit.size());
  }
  const auto line = [&](std::string_view path, std::string_view value, std::string_view unit,
                        std::string_view origin) {
    return fmt::format("  {:<{}}  {:<{}}  {:<{}}  {}\n", path, pathWidth, value, valueWidth, unit, unitWidth, origin);
  };
  std::string table = line("parameter", "value", "unit", "from");
  for (const ParameterRow& row : rows) table += line(row.keyPath, row.value, row.unit, row.origin);
  return table;
}

}  // namespace buoysim::study
