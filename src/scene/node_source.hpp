// Where YAML nodes come from: a file (each node at its own line and column) or a --set
// argument (every node at the argument as a whole).
#pragma once

#include <string>
#include <utility>

#include <yaml-cpp/mark.h>

#include "scene/scene_error.hpp"

namespace buoysim {

class NodeSource {
 public:
  static NodeSource file(std::string path) { return NodeSource(std::move(path), true); }
  static NodeSource argument(std::string text) { return NodeSource(std::move(text), false); }

  const std::string& name() const { return name_; }
  bool hasPositions() const { return hasPositions_; }
  // yaml-cpp marks are 0-based; a null mark (-1) has no position.
  SourceLocation at(const YAML::Mark& mark) const {
    if (!hasPositions_ || mark.is_null()) return SourceLocation{name_};
    return SourceLocation{name_, mark.line + 1, mark.column + 1};
  }

 private:
  NodeSource(std::string name, bool hasPositions) : name_(std::move(name)), hasPositions_(hasPositions) {}
  std::string name_;
  bool hasPositions_ = false;
};

}  // namespace buoysim
