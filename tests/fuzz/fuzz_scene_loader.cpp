// libFuzzer target: the scene loader turns any bytes into a valid scene or a SceneError
// that says why, never a crash, a hang, a leak, undefined behaviour or another exception.
// A line "#set key.path=value" (a YAML comment, so seeds stay valid scenes) is also applied
// as a --set override, which fuzzes the override parser on the same input.
//
//   scripts/fuzz.sh [seconds]     builds it with clang into build-fuzz/ and runs it
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/model.hpp"
#include "scene/scene_loader.hpp"

namespace {

std::vector<std::string> overridesIn(std::string_view text) {
  constexpr std::string_view kMarker = "#set ";
  std::vector<std::string> overrides;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = text.substr(at, end - at);
    if (line.starts_with(kMarker)) overrides.emplace_back(line.substr(kMarker.size()));
    at = end + 1;
  }
  return overrides;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const buoysim::LoadedScene loaded = buoysim::parseScene(text, "fuzz.yaml", overridesIn(text));
    // A scene the loader accepts must build its model (which validates again and throws
    // on anything the loader let through) and describe itself.
    const buoysim::Model model(loaded.scene.model);
    (void)buoysim::sceneToJson(loaded.scene).dump();
  } catch (const buoysim::SceneError& error) {
    // A refusal must say what is wrong, every time.
    if (error.diagnostics().empty()) std::abort();
    for (const buoysim::Diagnostic& diagnostic : error.diagnostics())
      if (diagnostic.message.empty()) std::abort();
  }
  return 0;
}
