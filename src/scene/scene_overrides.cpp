#include "scene/scene_overrides.hpp"

#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "scene/key_path.hpp"
#include "scene/suggest.hpp"
#include "scene/tree_reader.hpp"
#include "scene/yaml_file.hpp"

namespace buoysim {

namespace {

// Follows the path's steps through the field tables to the member it names, then
// reads the value into it with the file's reader.
class OverrideWalk {
 public:
  // Problems with the path are reported at keyMark (where the path was written, if the
  // reader's source has positions); problems with the value at the value.
  OverrideWalk(TreeReader& reader, ReadLog& log, YAML::Node value, YAML::Mark keyMark)
      : reader_(reader), log_(log), value_(std::move(value)), keyMark_(keyMark) {}

  template <class T>
  void apply(T&& target, std::span<const PathStep> rest, const std::string& path) {
    using Member = std::remove_cvref_t<T>;
    if constexpr (OptionalMember<Member>) {
      if (!rest.empty()) {  // a key inside a record not given yet: the --set gives it
        if (!target) target.emplace();
        apply(*target, rest, path);
        return;
      }
    }
    if (rest.empty()) {
      if constexpr (SceneList<Member>) log_.forget(path);  // the file's entries are gone
      reader_.read(value_, keyMark_, std::forward<T>(target), path, Fill::Update);
      return;
    }
    const PathStep& step = rest.front();
    if constexpr (SceneRecord<Member>) {
      if (step.index) return fail(fmt::format("{} is a mapping, not a list: [{}] does not apply", path, *step.index));
      bool found = false;
      describe(target, [&](std::string_view key, auto&& member, Need need = kOptional) {
        if (key != step.key) return;
        found = true;
        const std::string memberPath = childKey(path, key);
        if (need.kind == Need::NotUsed)
          return fail(fmt::format("key '{}' does not apply {}: {}", key, placeOf(path), need.why));
        apply(std::forward<decltype(member)>(member), rest.subspan(1), memberPath);
      });
      if (!found) unknownKey(step.key, keysOf<Member>(), path);
    } else if constexpr (SceneList<Member>) {
      if (!step.index)
        return fail(fmt::format("{} is a list: choose an entry with [i], e.g. {}[0]", path, path));
      if (*step.index >= target.size())
        return fail(fmt::format("index {} is out of range: {} has {} {}", *step.index, path, target.size(),
                                target.size() == 1 ? "entry" : "entries"));
      apply(target[*step.index], rest.subspan(1), childIndex(path, *step.index));
    } else {
      fail(fmt::format("{} is a single value: it has no {}", path,
                       step.index ? fmt::format("entry [{}]", *step.index) : fmt::format("key '{}'", step.key)));
    }
  }

 private:
  void fail(std::string message) { log_.error(reader_.source().at(keyMark_), std::move(message)); }

  void unknownKey(const std::string& key, const std::vector<std::string_view>& known, const std::string& path) {
    if (auto suggestion = closestMatch(key, known))
      fail(fmt::format("unknown key '{}' {} (did you mean '{}'?)", key, placeOf(path), *suggestion));
    else
      fail(fmt::format("unknown key '{}' {} (expected one of: {})", key, placeOf(path), joinWords(known)));
  }

  TreeReader& reader_;
  ReadLog& log_;
  YAML::Node value_;
  YAML::Mark keyMark_;
};

// The first key along `steps` (from `target`, at `path`) that does not apply to the record
// holding it, with that record's path; none if every key applies or the path no longer names
// a member (a list that a --set shortened).
struct KeyNotApplying {
  std::string key, recordPath;
  std::string_view why;
};

template <class T>
std::optional<KeyNotApplying> keyNotApplying(T&& target, std::span<const PathStep> steps, const std::string& path) {
  using Member = std::remove_cvref_t<T>;
  if (steps.empty()) return std::nullopt;
  const PathStep& step = steps.front();
  std::optional<KeyNotApplying> found;
  if constexpr (SceneRecord<Member>) {
    if (step.index) return std::nullopt;
    describe(target, [&](std::string_view key, auto&& member, Need need = kOptional) {
      if (key != step.key) return;
      if (need.kind == Need::NotUsed) {
        found = KeyNotApplying{std::string(key), path, need.why};
      } else {
        found = keyNotApplying(std::forward<decltype(member)>(member), steps.subspan(1), childKey(path, key));
      }
    });
  } else if constexpr (SceneList<Member>) {
    if (step.index && *step.index < target.size())
      found = keyNotApplying(target[*step.index], steps.subspan(1), childIndex(path, *step.index));
  }
  return found;
}

}  // namespace

void refuseKeysThatNoLongerApply(const SceneDef& scene, ReadLog& log, std::string_view overrides) {
  SceneDef walked = scene;  // describe() takes its records as they are written to
  std::vector<std::pair<SourceLocation, std::string>> refused;
  for (const auto& [path, where] : log.origins()) {
    std::string problem;
    const auto steps = parsePath(path, problem);
    if (!steps) continue;
    const auto notApplying = keyNotApplying(walked, *steps, "");
    // Reported once, at the key itself (not again for every key written below it).
    if (!notApplying || childKey(notApplying->recordPath, notApplying->key) != path) continue;
    refused.emplace_back(where, fmt::format("key '{}' does not apply {} once {} are applied: {}", notApplying->key,
                                            placeOf(notApplying->recordPath), overrides, notApplying->why));
  }
  for (auto& [where, message] : refused) log.error(where, std::move(message));
}

void applyOverride(std::string_view argument, SceneDef& scene, ReadLog& log) {
  TreeReader reader(NodeSource::argument(fmt::format("--set {}", argument)), log);
  const SourceLocation at = reader.source().at(YAML::Mark::null_mark());
  const std::size_t equals = argument.find('=');
  if (equals == std::string_view::npos)
    return log.error(at, "expected key.path=value, e.g. --set waves.height_m=2");
  const std::string_view keyPath = argument.substr(0, equals);
  std::string problem;
  const auto steps = parsePath(keyPath, problem);
  if (!steps) return log.error(at, fmt::format("malformed key path: {}", problem));
  YamlDocuments value;
  try {
    value = readYamlDocuments(std::string(argument.substr(equals + 1)), keyPath);
  } catch (const YAML::Exception& error) {
    return log.error(at, fmt::format("the value is not valid YAML: {}", error.msg));
  }
  for (const DuplicateKey& duplicate : value.duplicateKeys) {
    const Diagnostic diagnostic = duplicateKeyDiagnostic(duplicate, reader.source());
    log.error(diagnostic.where, diagnostic.message, keyPath);  // not applied: validation leaves it alone
  }
  if (!value.duplicateKeys.empty()) return;
  OverrideWalk(reader, log, value.first, YAML::Mark::null_mark()).apply(scene, *steps, "");
}

void applyOverrideNode(std::string_view keyPath, const YAML::Mark& keyMark, const YAML::Node& value,
                       const std::string& sourcePath, SceneDef& scene, ReadLog& log) {
  TreeReader reader(NodeSource::file(sourcePath), log);
  const SourceLocation at = reader.source().at(keyMark);
  std::string problem;
  const auto steps = parsePath(keyPath, problem);
  if (!steps) return log.error(at, fmt::format("malformed key path '{}': {}", keyPath, problem));
  OverrideWalk(reader, log, value, keyMark).apply(scene, *steps, "");
}

}  // namespace buoysim
