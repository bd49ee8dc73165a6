// Problems found in a scene, each tied to where it was written: a file position
// (1-based line and column) or a --set argument. Collected, then thrown together.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace buoysim {

struct SourceLocation {
  std::string source;  // the file name as given, or "--set path=value"
  int line = 0;        // 1-based; 0 = the source as a whole (no position)
  int column = 0;      // 1-based
};

struct Diagnostic {
  SourceLocation where;
  std::string message;

  // "scenes/paper.yaml:14:5: error: <message>", or "<source>: error: <message>".
  std::string format() const;
};

// Thrown by loadScene. what() holds one formatted line per problem.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace buoysim
