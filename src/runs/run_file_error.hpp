// A file of another run (buoysim's nodes.csv, a MoorDyn input or output) that cannot be
// read: one Diagnostic naming the file, line and column and what was expected there.
#pragma once

#include <stdexcept>
#include <string>

#include "scene/scene_error.hpp"

namespace buoysim {

class RunFileError : public std::runtime_error {
 public:
  explicit RunFileError(Diagnostic diagnostic) : std::runtime_error(diagnostic.format()), diagnostic_(std::move(diagnostic)) {}
  RunFileError(const std::string& file, int line, int column, const std::string& message)
      : RunFileError(Diagnostic{{file, line, column}, message}) {}
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

}  // namespace buoysim
