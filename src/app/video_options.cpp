#include "app/video_options.hpp"

#include <fmt/core.h>

namespace buoysim::app {

std::vector<std::string> VideoOptions::overrides() const {
  std::vector<std::string> result;
  if (whole) result.insert(result.end(), {"video.start_s=0", "video.duration_s=-1"});
  if (start_s >= 0.0) result.push_back(fmt::format("video.start_s={}", start_s));
  if (duration_s != 0.0) result.push_back(fmt::format("video.duration_s={}", duration_s));
  if (fps > 0.0) result.push_back(fmt::format("video.fps={}", fps));
  if (width > 0) result.push_back(fmt::format("video.width={}", width));
  if (height > 0) result.push_back(fmt::format("video.height={}", height));
  if (msaa >= 0) result.push_back(fmt::format("video.msaa={}", msaa));
  if (png) result.push_back("video.png=true");
  if (noMp4) result.push_back("video.mp4=false");
  if (!camera.empty()) result.push_back("camera.preset=" + camera);
  if (!layout.empty()) result.push_back("video.layout=" + layout);
  return result;
}

void addVideoOptions(CLI::App& command, VideoOptions& options) {
  command.add_option("--video-start", options.start_s, "First frame's simulated time, s (video.start_s)");
  command.add_option("--video-duration", options.duration_s, "Video length, simulated s; -1 = to the end");
  command.add_flag("--whole", options.whole, "Render the whole simulation (from t = 0 to the end)");
  command.add_option("--fps", options.fps, "Frames per simulated second (video.fps)");
  command.add_option("--width", options.width, "Picture width, pixels (made even)");
  command.add_option("--height", options.height, "Picture height, pixels (made even)");
  command.add_option("--msaa", options.msaa, "Anti-aliasing samples: 0 = off, up to 4");
  command.add_flag("--png", options.png, "Also write the PNG sequence frames/frame_000001.png ...");
  command.add_flag("--no-mp4", options.noMp4, "Do not write the MP4");
  command.add_option("--camera", options.camera, "Camera preset: perspective, side, top (plan view, north up) or follow");
  command.add_option("--layout", options.layout,
                     "Frame layout: plain (the 3-D view) or report (live profile and tension panels beside it)");
  command.add_option("--shader-dir", options.shaderDir, "GLSL directory (default: $BUOYSIM_SHADER_DIR or the built-in)");
}

}  // namespace buoysim::app
