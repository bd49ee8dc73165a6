// Reads a YAML tree into the scene defs by walking their field tables (scene_schema.hpp).
// Every problem is logged with its position and reading goes on, so that one pass
// reports all of them: unknown keys (with a suggestion), missing required keys, keys that
// do not apply, and values of the wrong type. (A key given twice is refused before, by the
// file's reader, scene/yaml_file.hpp, or the --set parser.)
#pragma once

#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "scene/key_path.hpp"
#include "scene/node_source.hpp"
#include "scene/read_log.hpp"
#include "scene/scalar_parse.hpp"
#include "scene/scene_schema.hpp"

namespace buoysim {

// Whole: the node gives the whole record, required keys are checked.
// Update: a --set changes only the keys it names in a record already read.
enum class Fill { Whole, Update };

class TreeReader {
 public:
  TreeReader(NodeSource source, ReadLog& log) : source_(std::move(source)), log_(log) {}

  const NodeSource& source() const { return source_; }

  // Reads node into target, the def member at path. keyMark is where the node's key was
  // written: an empty value has no position of its own.
  template <class T>
  void read(const YAML::Node& node, const YAML::Mark& keyMark, T&& target, const std::string& path,
            Fill fill = Fill::Whole) {
    using Member = std::remove_cvref_t<T>;
    if constexpr (OptionalMember<Member>) {
      // Written: it is given, from this value (a --set into one already given updates it).
      if (!target) target.emplace();
      read(node, keyMark, *target, path, fill);
    } else {
      readGiven(node, keyMark, std::forward<T>(target), path, fill);
    }
  }

 private:
  template <class T>
  void readGiven(const YAML::Node& node, const YAML::Mark& keyMark, T&& target, const std::string& path, Fill fill) {
    using Member = std::remove_cvref_t<T>;
    const SourceLocation at = source_.at(node.IsNull() ? keyMark : node.Mark());
    log_.place(path, at);
    if constexpr (SceneRecord<Member>)
      readRecord(node, at, target, path, fill);
    else if constexpr (SceneList<Member>)
      readList(node, at, target, path);
    else
      readLeaf(node, at, std::forward<T>(target), path);
  }

  struct Entry {
    std::string key;
    YAML::Node keyNode;
    YAML::Node value;
  };

  // The known keys of a mapping: unknown keys and keys that are not words are logged and
  // left out.
  std::vector<Entry> entriesOf(const YAML::Node& mapping, const std::string& path,
                               const std::vector<std::string_view>& known);
  static const Entry* findEntry(const std::vector<Entry>& entries, std::string_view key);

  template <class Record>
  void readRecord(const YAML::Node& node, const SourceLocation& at, Record& record,
                  const std::string& path, Fill fill) {
    if constexpr (WordRecord<Record>) {
      if (node.IsScalar()) return readWord(node, record, path, fill);
    }
    if (!node.IsMap()) {
      log_.error(at, fmt::format("{}: expected a mapping, found {}", path, describeNode(node)), path);
      return;
    }
    const std::vector<Entry> entries = entriesOf(node, path, keysOf<Record>());
    describe(record, [&](std::string_view key, auto&& member, Need need = kOptional) {
      const std::string memberPath = childKey(path, key);
      const Entry* entry = findEntry(entries, key);
      if (entry == nullptr) {
        if (need.kind == Need::Required && fill == Fill::Whole)
          log_.error(at, fmt::format("missing required key '{}' {}", key, placeOf(path)), memberPath);
        return;
      }
      if (need.kind == Need::NotUsed) {
        log_.error(source_.at(entry->keyNode.Mark()),
                   fmt::format("key '{}' does not apply {}: {}", key, placeOf(path), need.why), memberPath);
        return;
      }
      read(entry->value, entry->keyNode.Mark(), std::forward<decltype(member)>(member), memberPath, fill);
    });
  }

  // The one word of a WordRecord: its key Record::kWordKey, the others left to their defaults.
  template <class Record>
  void readWord(const YAML::Node& node, Record& record, const std::string& path, Fill fill) {
    describe(record, [&](std::string_view key, auto&& member, Need = kOptional) {
      if (key == Record::kWordKey)
        read(node, node.Mark(), std::forward<decltype(member)>(member), childKey(path, key), fill);
    });
  }

  // A list is always given whole: its entries replace the defaults' (empty) list.
  template <class Record>
  void readList(const YAML::Node& node, const SourceLocation& at, std::vector<Record>& list,
                const std::string& path) {
    if (!node.IsSequence()) {
      log_.error(at, fmt::format("{}: expected a sequence, found {}", path, describeNode(node)), path);
      return;
    }
    list.assign(node.size(), Record{});
    for (std::size_t i = 0; i < list.size(); ++i)
      read(node[i], node.Mark(), list[i], childIndex(path, i), Fill::Whole);
  }

  template <class T>
  void readLeaf(const YAML::Node& node, const SourceLocation& at, T&& target, const std::string& path) {
    if constexpr (FieldProxy<std::remove_cvref_t<T>>) {
      typename std::remove_cvref_t<T>::value_type value = target.get();
      if (auto problem = parseLeaf(node, value))
        log_.error(at, fmt::format("{}: {}", path, *problem), path);
      else
        target.set(value);
    } else if (auto problem = parseLeaf(node, target)) {
      log_.error(at, fmt::format("{}: {}", path, *problem), path);
    }
  }

  NodeSource source_;
  ReadLog& log_;
};

}  // namespace buoysim
