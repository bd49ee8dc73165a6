// The key path of a def member ("line.segments[2].length_m"), found by walking the field
// tables (model_schema.hpp), so that validation names keys without spelling them again.
// A member is identified by its address and its type together: a record and its first
// member share an address.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeindex>
#include <typeinfo>

#include "core/model/model_schema.hpp"

namespace buoysim {

// One member of a def, by address and type.
struct FieldRef {
  const void* address = nullptr;
  std::type_index type = typeid(void);
};

template <class T>
FieldRef fieldRef(const T& member) {
  return {&member, typeid(T)};
}

namespace detail {

class KeyPathFinder {
 public:
  explicit KeyPathFinder(FieldRef target) : target_(target) {}

  template <class Record>
  void walk(const Record& record, const std::string& prefix) {
    describe(record, [this, &prefix](std::string_view key, const auto& member, Need = kOptional) {
      this->visit(prefix + std::string(key), member);
    });
  }

  const std::optional<std::string>& found() const { return found_; }

 private:
  template <class T>
  void visit(const std::string& path, const T& member) {
    if (found_) return;
    if constexpr (OptionalMember<T>) {
      if (matches(member)) found_ = path;
      else if (member) visit(path, *member);  // a given value is named by the optional's key
    } else if constexpr (FieldProxy<T>) {
      // The segment's 'type' stands for its law (and the chain flag beside it).
      if (matches(member.segment.law) || matches(member.segment.chain)) found_ = path;
    } else {
      if (matches(member)) {
        found_ = path;
        return;
      }
      if constexpr (SceneRecord<const T>) {
        walk(member, path + ".");
      } else if constexpr (SceneList<T>) {
        for (std::size_t i = 0; i < member.size() && !found_; ++i) {
          if (matches(member[i])) found_ = path + "[" + std::to_string(i) + "]";
          else walk(member[i], path + "[" + std::to_string(i) + "].");
        }
      }
    }
  }

  template <class T>
  bool matches(const T& member) const {
    return static_cast<const void*>(&member) == target_.address && std::type_index(typeid(T)) == target_.type;
  }

  FieldRef target_;
  std::optional<std::string> found_;
};

}  // namespace detail

// The key path of `target` inside `root` (a record with a field table), each key prefixed
// with `prefix` ("simulation." for a SimulationDef); nothing when target is no member of root.
template <class Record>
std::optional<std::string> keyPathIn(const Record& root, FieldRef target, const std::string& prefix = "") {
  detail::KeyPathFinder finder(target);
  finder.walk(root, prefix);
  return finder.found();
}

// keyPathIn's path; throws std::logic_error when target is none of root's members (a check
// that names a copy or a derived value instead of the def's own member).
template <class Record>
std::string requireKeyPathIn(const Record& root, FieldRef target, const std::string& prefix = "") {
  if (std::optional<std::string> path = keyPathIn(root, target, prefix)) return *path;
  throw std::logic_error("a check names a value that is no member of the def it checks");
}

}  // namespace buoysim
