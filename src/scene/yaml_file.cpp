#include "scene/yaml_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>

#include "scene/key_path.hpp"
#include "scene/scalar_parse.hpp"
#include "scene/suggest.hpp"
#include "scene/utf8.hpp"

namespace buoysim {

namespace {

// YAML is text; a byte that is not (a control character, broken UTF-8) means a binary or
// corrupted file, which is better said plainly than as the YAML parser's confusion.
void checkIsText(const std::string& text, const std::string& sourceName, const YamlFileKind& kind) {
  int line = 1, column = 1;
  for (std::size_t at = 0; at < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[at]);
    const std::size_t length = utf8SequenceLength(text, at);
    const bool control = (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F;
    if (length == 0 || control)
      failWith({sourceName, line, column},
               fmt::format("byte 0x{:02x} is not text: a {} is UTF-8 text without control characters", c, kind.noun));
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    at += length;
  }
}

// The line of text a mark is on, without its line break; empty for a null mark.
std::string_view lineAt(const std::string& text, const YAML::Mark& mark) {
  if (mark.is_null()) return {};
  std::size_t begin = 0;
  for (int line = 0; line < mark.line && begin != std::string::npos; ++line) {
    begin = text.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos) return {};
  const std::size_t end = std::min(text.find('\n', begin), text.size());
  return std::string_view(text).substr(begin, end - begin);
}

// What yaml-cpp's message leaves unsaid about the line it stopped on. It says only
// "illegal map value" or the like when a tab indents a line; and "line.segments[0].length_m"
// inside {...} reads as a key followed by the start of a list.
std::string syntaxHint(const std::string& text, const YAML::Exception& error, const YamlFileKind& kind) {
  const std::string_view line = lineAt(text, error.mark);
  const std::string_view indent = line.substr(0, std::min(line.find_first_not_of(" \t"), line.size()));
  if (indent.find('\t') != std::string_view::npos) return " (a tab indents this line: YAML indents with spaces only)";
  bool indexedKeyPath = false;  // a '[' right after a key's letter, as in "segments[0]"
  for (std::size_t at = line.find('[', 1); at != std::string_view::npos && !indexedKeyPath; at = line.find('[', at + 1))
    indexedKeyPath = std::isalnum(static_cast<unsigned char>(line[at - 1])) || line[at - 1] == '_';
  if (kind.keyPathKeys && indexedKeyPath && error.msg.find("flow") != std::string::npos)
    return " (a key path with [i] inside {...} must be quoted, e.g. {\"line.segments[0].length_m\": 80}, or "
           "written in block style)";
  return "";
}

// The 1-based line and column of the first character that is not blank, a comment or a
// document marker: what a file that parsed to nothing nonetheless holds.
std::optional<std::pair<int, int>> firstContent(const std::string& text) {
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const std::size_t at = line.find_first_not_of(" \t\r");
    if (at == std::string::npos || line[at] == '#' || line.starts_with("---") || line.starts_with("...")) continue;
    return std::pair{number, static_cast<int>(at) + 1};
  }
  return std::nullopt;
}

}  // namespace

void failWith(const SourceLocation& where, std::string message) {
  throw SceneError({Diagnostic{where, std::move(message)}});
}

Diagnostic duplicateKeyDiagnostic(const DuplicateKey& duplicate, const NodeSource& source) {
  const std::string firstPlace =
      source.hasPositions()
          ? fmt::format(" (first given at {}:{})", duplicate.firstMark.line + 1, duplicate.firstMark.column + 1)
          : "";
  return {source.at(duplicate.mark), fmt::format("duplicate key '{}' {}{}{}", duplicate.key, placeOf(duplicate.mappingPath),
                                                 firstPlace, decimalCommaHint(duplicate.key))};
}

std::string readYamlFileText(const std::string& path, const YamlFileKind& kind) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) failWith({path}, fmt::format("this is a directory, not a {}", kind.noun));
  std::ifstream file(path, std::ios::binary);
  if (!file) failWith({path}, fmt::format("cannot open the {}: {}", kind.noun, std::strerror(errno)));
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) failWith({path}, fmt::format("cannot read the {}: {}", kind.noun, std::strerror(errno)));
  return text.str();
}

YAML::Node parseYamlFile(const std::string& text, const std::string& sourceName, const YamlFileKind& kind) {
  const NodeSource source = NodeSource::file(sourceName);
  checkIsText(text, sourceName, kind);
  YamlDocuments documents;
  try {
    documents = readYamlDocuments(text);
  } catch (const YAML::DeepRecursion& error) {
    failWith(source.at(error.mark), fmt::format("invalid YAML: nested deeper than {} levels", error.depth() - 1));
  } catch (const YAML::Exception& error) {
    failWith(source.at(error.mark), fmt::format("invalid YAML: {}{}", error.msg, syntaxHint(text, error, kind)));
  }
  if (documents.count == 0 || documents.first.IsNull()) {
    if (const auto content = firstContent(text))
      failWith({sourceName, content->first, content->second},
               "invalid YAML: no value can be read here (a stray ',', ']' or '}'?)");
    failWith({sourceName}, fmt::format("the file is empty; {} needs at least {}", kind.one, kind.leastKeys));
  }
  if (documents.count > 1)
    failWith({sourceName}, fmt::format("the file holds {} YAML documents; {} is one", documents.count, kind.one));
  if (!documents.first.IsMap())
    failWith(source.at(documents.first.Mark()),
             fmt::format("expected a mapping of keys ({}), found {}", kind.someKeys, describeNode(documents.first)));
  if (!documents.duplicateKeys.empty()) {
    std::vector<Diagnostic> diagnostics;
    for (const DuplicateKey& duplicate : documents.duplicateKeys)
      diagnostics.push_back(duplicateKeyDiagnostic(duplicate, source));
    throw SceneError(std::move(diagnostics));
  }
  return documents.first;
}

YAML::Node readYamlFile(const std::string& path, const YamlFileKind& kind) {
  return parseYamlFile(readYamlFileText(path, kind), path, kind);
}

}  // namespace buoysim
