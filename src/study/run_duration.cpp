#include "study/run_duration.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>

#include "scene/scene_loader.hpp"

namespace buoysim::study {

namespace {

// --set (and the video options, which are --set shortcuts) place a value at "--set ...".
bool givenOnCommandLine(const ValueOrigins& origins, const std::string& keyPath) {
  const auto found = origins.find(keyPath);
  return found != origins.end() && found->second.source.rfind("--set ", 0) == 0;
}

std::string whereWritten(const ValueOrigins& origins, const std::string& keyPath) {
  const auto found = origins.find(keyPath);
  if (found == origins.end()) return "the default";
  const SourceLocation& where = found->second;
  return where.line > 0 ? fmt::format("{}:{}:{}", where.source, where.line, where.column) : where.source;
}

std::string durationTooShort(double duration_s, const std::string& keyPath, double from_s,
                             const ValueOrigins& origins) {
  return fmt::format("--duration {:g} s ends the run before {} = {:g} s ({})", duration_s, keyPath, from_s,
                     whereWritten(origins, keyPath));
}

// The statistics leave out the start-up transient of the wave ramp when the run outlasts it.
void moveAnalysisStart(SceneDef& scene, const ValueOrigins& origins, double duration_s,
                       std::vector<WindowAdjustment>& adjustments) {
  const std::string keyPath = "simulation.analysis_start_s";
  double& start_s = scene.simulation.analysis_start_s;
  if (givenOnCommandLine(origins, keyPath) || !(std::isfinite(start_s) && start_s >= duration_s)) return;
  const WaveDef& waves = scene.model.waves;
  const double rampEnd_s = waves.type == WaveType::None ? 0.0 : waves.ramp_s;
  const bool afterRamp = rampEnd_s > 0.0 && rampEnd_s < duration_s;
  const double to_s = afterRamp ? rampEnd_s : 0.0;
  std::string reason = durationTooShort(duration_s, keyPath, start_s, origins);
  if (afterRamp)
    reason += fmt::format(": the statistics start at the end of the wave ramp, {:g} s, instead", to_s);
  else if (rampEnd_s > 0.0)
    reason += fmt::format(": the statistics start at 0 s instead (the wave ramp of {:g} s lasts the whole run)",
                          rampEnd_s);
  else
    reason += ": the statistics start at 0 s instead";
  adjustments.push_back({keyPath, "analysis_start_adjusted", start_s, to_s, std::move(reason)});
  start_s = to_s;
}

void moveVideoStart(SceneDef& scene, const ValueOrigins& origins, double duration_s,
                    std::vector<WindowAdjustment>& adjustments) {
  const std::string keyPath = "video.start_s";
  const VideoDef& video = scene.video;
  double& start_s = scene.video.start_s;
  if (givenOnCommandLine(origins, keyPath) || !(std::isfinite(start_s) && start_s >= duration_s)) return;
  const bool fits = std::isfinite(video.duration_s) && video.duration_s > 0.0 && video.duration_s < duration_s;
  const double to_s = fits ? duration_s - video.duration_s : 0.0;
  std::string reason = durationTooShort(duration_s, keyPath, start_s, origins);
  if (fits)
    reason += fmt::format(": the video shows the run's last {:g} s, from {:g} s, instead", video.duration_s, to_s);
  else if (video.duration_s > 0.0)
    reason += fmt::format(": the video starts at 0 s instead (its {:g} s do not fit the run)", video.duration_s);
  else
    reason += ": the video starts at 0 s instead";
  adjustments.push_back({keyPath, "video_start_adjusted", start_s, to_s, std::move(reason)});
  start_s = to_s;
}

}  // namespace

RunScene loadSceneForDuration(const std::string& scenePath, const std::vector<std::string>& overrides,
                              double duration_s, bool rendersVideo) {
  RunScene run;
  if (!(duration_s > 0.0)) {
    run.scene = loadScene(scenePath, overrides);
    return run;
  }
  // After every --set, so that --duration has the last word on the duration, as before.
  std::vector<std::string> withDuration = overrides;
  withDuration.push_back(fmt::format("simulation.duration_s={}", duration_s));
  run.scene = loadScene(scenePath, withDuration, [&](SceneDef& scene, const ValueOrigins& origins) {
    moveAnalysisStart(scene, origins, duration_s, run.adjustments);
    if (rendersVideo) moveVideoStart(scene, origins, duration_s, run.adjustments);
  });
  return run;
}

void addAdjustmentsTo(nlohmann::json& summary, std::span<const WindowAdjustment> adjustments) {
  for (const WindowAdjustment& adjustment : adjustments)
    summary[adjustment.summaryKey] = {
        {"from_s", adjustment.from_s}, {"to_s", adjustment.to_s}, {"reason", adjustment.reason}};
}

}  // namespace buoysim::study
