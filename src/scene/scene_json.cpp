// sceneToJson: the field tables walked read-only, so the JSON keys are the YAML keys.
#include <type_traits>

#include "scene/scene_loader.hpp"
#include "scene/scene_schema.hpp"

namespace buoysim {

namespace {

template <class T>
nlohmann::json jsonOf(const T& value) {
  if constexpr (SceneRecord<T>) {
    nlohmann::json object = nlohmann::json::object();
    describe(value, [&object](std::string_view key, const auto& member, Need = kOptional) {
      if constexpr (OptionalMember<decltype(member)>) {
        if (member) object[std::string(key)] = jsonOf(*member);  // a key not given is left out
      } else {
        object[std::string(key)] = jsonOf(member);
      }
    });
    return object;
  } else if constexpr (SceneList<T>) {
    nlohmann::json array = nlohmann::json::array();
    for (const auto& entry : value) array.push_back(jsonOf(entry));
    return array;
  } else if constexpr (FieldProxy<T>) {
    return sceneWord(value.get());
  } else if constexpr (SceneEnum<T>) {
    return sceneWord(value);
  } else {
    static_assert(std::is_arithmetic_v<T> || std::is_same_v<T, std::string>, "a leaf is a number, bool or string");
    return value;
  }
}

}  // namespace

nlohmann::json sceneToJson(const SceneDef& scene) { return jsonOf(scene); }

}  // namespace buoysim
