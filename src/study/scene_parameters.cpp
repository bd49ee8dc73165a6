#include "study/scene_parameters.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <string_view>
#include <type_traits>

#include "scene/key_path.hpp"
#include "scene/scene_schema.hpp"

namespace buoysim::study {

namespace {

// A longer value (a description) is printed whole and pushes its row's later columns.
constexpr std::size_t kValueColumnMax = 24;

// Leaf values as a scene file writes them: the shortest text that reads back the same.
template <class T>
std::string leafText(const T& value) {
  if constexpr (FieldProxy<T>) {
    return sceneWord(value.get());
  } else if constexpr (SceneEnum<T>) {
    return sceneWord(value);
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return value.empty() ? "''" : value;
  } else {
    static_assert(std::is_arithmetic_v<T>, "a leaf is a number, bool, word or string");
    return fmt::format("{}", value);
  }
}

std::string originText(const SourceLocation& where) {
  if (where.line <= 0) return where.source;
  return fmt::format("{}:{}:{}", where.source, where.line, where.column);
}

class ParameterWalk {
 public:
  explicit ParameterWalk(const ValueOrigins& origins) : origins_(origins) {}

  template <class T>
  void visit(const T& member, const std::string& path, std::string_view key) {
    if constexpr (SceneRecord<T>) {
      describe(member, [&](std::string_view childName, const auto& child, Need need = kOptional) {
        const std::string childPath = childKey(path, childName);
        if (need.kind == Need::NotUsed) return;
        if (need.kind == Need::NoDefault && !origins_.contains(childPath)) return;  // a placeholder, not given
        if constexpr (OptionalMember<decltype(child)>) {
          if (child) visit(*child, childPath, childName);  // a key not given has no row
        } else {
          visit(child, childPath, childName);
        }
      });
    } else if constexpr (SceneList<T>) {
      if (member.empty()) add(path, "[]", "");
      for (std::size_t i = 0; i < member.size(); ++i) visit(member[i], childIndex(path, i), key);
    } else {
      add(path, leafText(member), std::string(unitOfKey(key).value_or("?")));
    }
  }

  std::vector<ParameterRow> take() { return std::move(rows_); }

 private:
  void add(const std::string& path, std::string value, std::string unit) {
    ParameterRow row{path, std::move(value), std::move(unit), "default", true};
    if (const auto found = origins_.find(path); found != origins_.end()) {
      row.origin = originText(found->second);
      row.isDefault = false;
    }
    rows_.push_back(std::move(row));
  }

  const ValueOrigins& origins_;
  std::vector<ParameterRow> rows_;
};

}  // namespace

std::vector<ParameterRow> sceneParameters(const LoadedScene& loaded) {
  ParameterWalk walk(loaded.origins);
  walk.visit(loaded.scene, "", "");
  return walk.take();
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
