#include "scene/scene_error.hpp"

#include <fmt/format.h>

#include <string_view>

#include "scene/utf8.hpp"

namespace buoysim {

namespace {

// A message quotes what the file holds, which may be binary junk or a megabyte of it:
// control characters and broken UTF-8 are shown as \xNN, and a message is cut at a length
// a terminal can show.
std::string printable(std::string_view message) {
  constexpr std::size_t kMaxBytes = 1000;
  std::string text;
  std::size_t at = 0;
  while (at < message.size() && text.size() < kMaxBytes) {
    const unsigned char c = static_cast<unsigned char>(message[at]);
    const std::size_t length = utf8SequenceLength(message, at);
    if (length == 0 || c < 0x20 || c == 0x7F) {
      text += fmt::format("\\x{:02x}", c);
      ++at;
    } else {
      text.append(message.substr(at, length));
      at += length;
    }
  }
  if (at < message.size()) text += fmt::format("... ({} more bytes)", message.size() - at);
  return text;
}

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
  if (where.line <= 0) return fmt::format("{}: error: {}", where.source, printable(message));
  return fmt::format("{}:{}:{}: error: {}", where.source, where.line, where.column, printable(message));
}

SceneError::SceneError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinLines(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace buoysim
