#include "scene/read_log.hpp"

#include <algorithm>
#include <tuple>

#include "scene/key_path.hpp"

namespace buoysim {

void ReadLog::error(SourceLocation where, std::string message, std::string_view keyPath) {
  diagnostics_.push_back({std::move(where), std::move(message)});
  if (!keyPath.empty()) failedPaths_.emplace_back(keyPath);
}

void ReadLog::place(std::string_view keyPath, SourceLocation where) {
  origins_.insert_or_assign(std::string(keyPath), std::move(where));
}

void ReadLog::forget(std::string_view keyPath) {
  std::erase_if(origins_, [keyPath](const auto& entry) {
    return entry.first.size() >= keyPath.size() && pathsOverlap(entry.first, keyPath);
  });
}

SourceLocation ReadLog::locate(std::string_view keyPath, const std::string& fallbackSource) const {
  std::string path(keyPath);
  for (;;) {
    if (const auto found = origins_.find(path); found != origins_.end()) return found->second;
    if (path.empty()) return SourceLocation{fallbackSource};
    path = parentPath(path);
    if (path.empty() || origins_.contains(path)) continue;
    // A record written only through its keys (--set anchor.type=sinker): where the first was.
    for (const std::string_view separator : {".", "["}) {
      const std::string prefix = path + std::string(separator);
      if (const auto child = origins_.lower_bound(prefix); child != origins_.end() && child->first.starts_with(prefix))
        return child->second;
    }
  }
}

void ReadLog::append(const ReadLog& other) {
  diagnostics_.insert(diagnostics_.end(), other.diagnostics_.begin(), other.diagnostics_.end());
  failedPaths_.insert(failedPaths_.end(), other.failedPaths_.begin(), other.failedPaths_.end());
}

bool ReadLog::failedAt(std::string_view keyPath) const {
  return std::any_of(failedPaths_.begin(), failedPaths_.end(), [keyPath](const std::string& failed) {
    return failed.size() <= keyPath.size() && pathsOverlap(failed, keyPath);
  });
}

std::vector<Diagnostic> ReadLog::sortedDiagnostics() const {
  std::vector<Diagnostic> sorted = diagnostics_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    const auto key = [](const Diagnostic& d) {
      return std::make_tuple(d.where.line <= 0, d.where.line, d.where.column);
    };
    return key(a) < key(b);
  });
  return sorted;
}

}  // namespace buoysim
