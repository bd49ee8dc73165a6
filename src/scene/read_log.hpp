// What reading a scene leaves besides the defs: the problems found, where each key path
// was written (so that a validation issue about "line.segments[1].diameter_m" can point at
// that line of the file), and which key paths failed to read (so that validation does not
// report them a second time, from the default that stayed in their place).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_error.hpp"

namespace buoysim {

class ReadLog {
 public:
  ReadLog() = default;
  // A log that starts knowing where a scene read earlier wrote its keys (its origins()):
  // for overrides written over it elsewhere (a sweep's runs, a fit's cases, an assessment's
  // conditions), so that refuseKeysThatNoLongerApply can place the scene's keys.
  explicit ReadLog(std::map<std::string, SourceLocation, std::less<>> origins) : origins_(std::move(origins)) {}

  // A problem with the value at keyPath (empty when it concerns no value, e.g. a syntax error).
  void error(SourceLocation where, std::string message, std::string_view keyPath = {});

  void place(std::string_view keyPath, SourceLocation where);
  // Drops keyPath and everything below it: a --set replaced them.
  void forget(std::string_view keyPath);
  // Where keyPath, or its nearest written parent, was written; the source as a whole if none.
  SourceLocation locate(std::string_view keyPath, const std::string& fallbackSource) const;
  // Whether keyPath, or a section containing it, failed to read.
  bool failedAt(std::string_view keyPath) const;

  // Every key path read, with where it was written (the file or a --set argument).
  const std::map<std::string, SourceLocation, std::less<>>& origins() const { return origins_; }

  bool empty() const { return diagnostics_.empty(); }
  // Takes over other's problems (and the key paths that failed), as if logged here.
  void append(const ReadLog& other);
  // File positions in order of line and column, then everything without a position.
  std::vector<Diagnostic> sortedDiagnostics() const;

 private:
  std::vector<Diagnostic> diagnostics_;
  std::map<std::string, SourceLocation, std::less<>> origins_;
  std::vector<std::string> failedPaths_;
};

}  // namespace buoysim
