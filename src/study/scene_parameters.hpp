// Every parameter of a loaded scene after defaults, one row per leaf key path, walked from
// the field tables (scene/scene_schema.hpp) so that a new key appears without code here:
// the value as a scene file would write it, its unit, and where it came from. The same walk
// lists an assessment file's (study/assessment/).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "scene/key_path.hpp"
#include "scene/scene_loader.hpp"
#include "scene/scene_schema.hpp"

namespace buoysim::study {

struct ParameterRow {
  std::string keyPath;  // "line.segments[0].length_m"
  std::string value;    // "80", "synthetic", "true", "[]" for an empty list
  std::string unit;     // "m", "-" dimensionless, "" for words, switches and text; "?" if unknown
  std::string origin;   // "scenes/paper.yaml:42:17", "--set waves.height_m=2", or "default"
  bool isDefault = false;
};

// In table order; keys that do not apply to a record (EA of a synthetic rope) are left out.
std::vector<ParameterRow> sceneParameters(const LoadedScene& loaded);

// The unit of a leaf key (its last path step), "?" for a key the table does not know.
using UnitOfKey = std::function<std::string(std::string_view key)>;

namespace detail {

std::string originText(const SourceLocation& where);

// Leaf values as a file writes them: the shortest text that reads back the same. A leaf of
// another type is written by the parameterText(value) its namespace gives (found by ADL).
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
  } else if constexpr (std::is_arithmetic_v<T>) {
    return fmt::format("{}", value);
  } else {
    return parameterText(value);
  }
}

class ParameterWalk {
 public:
  ParameterWalk(const ValueOrigins& origins, UnitOfKey unitOf) : origins_(origins), unitOf_(std::move(unitOf)) {}

  template <class T>
  void visit(const T& member, const std::string& path, std::string_view key) {
    if constexpr (SceneRecord<T>) {
      describe(member, [&](std::string_view childName, const auto& child, Need need = kOptional) {
        const std::string childPath = childKey(path, childName);
        if (need.kind == Need::NotUsed) return;
        if (need.kind == Need::NoDefault && !origins_.contains(childPath)) return;  // not given: unread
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
      add(path, leafText(member), unitOf_(key));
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
  UnitOfKey unitOf_;
  std::vector<ParameterRow> rows_;
};

}  // namespace detail

// The rows of any record with a field table (a scene, an assessment file), as sceneParameters's.
template <class Record>
std::vector<ParameterRow> recordParameters(const Record& record, const ValueOrigins& origins, UnitOfKey unitOf) {
  detail::ParameterWalk walk(origins, std::move(unitOf));
  walk.visit(record, "", "");
  return walk.take();
}

// The rows as aligned columns, a line each under a header: parameter, value, unit, from.
std::string parameterTable(const std::vector<ParameterRow>& rows);

}  // namespace buoysim::study
