#include "scene/scene_validation.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "analysis/tn_curve.hpp"
#include "core/model/validation_issues.hpp"
#include "scene/scene_schema.hpp"
#include "scene/suggest.hpp"

namespace buoysim {

namespace {

// x264's speed presets, fastest first.
constexpr std::array<std::string_view, 10> kX264Presets{"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                        "medium",    "slow",      "slower",   "veryslow", "placebo"};

// Sizes OSMesa renders (its viewport limit is 16384) and that are more than a thumbnail.
constexpr int kMinPixels = 16;
constexpr int kMaxPixels = 16384;
// The report layout's panels, its 3-D view and its height: below this the text no longer fits.
constexpr int kMinReportPart_px = 160;

// Beyond these a run's outputs would fill a disk (nodes.csv holds ~1 kB per sample) or the
// frame list alone would exhaust memory: such a number is a typing error, not a plan.
constexpr double kMaxOutputSamples = 1.0e7;
constexpr double kMaxVideoFrames = 1.0e7;

// Each issue names a member of the scene, whose key path the field tables give; the scene's
// own checks format their numbers with fmt, the model's (IssueList's) with to_chars.
class SceneIssues {
 public:
  explicit SceneIssues(const SceneDef& scene)
      : list_([&scene](FieldRef member) { return requireKeyPathIn(scene, member); }) {}

  void add(FieldRef field, std::string message, const std::vector<FieldRef>& dependsOn = {}) {
    list_.add(field, std::move(message), dependsOn);
  }
  void append(std::vector<DefIssue> more) { list_.append(std::move(more)); }

  // value within [low, high], both finite.
  template <class Number>
  void within(const Number& member, double low, double high) {
    const double value = member;
    if (std::isfinite(value) && value >= low && value <= high) return;
    add(fieldRef(member), fmt::format("expected a value from {} to {}, found {}", low, high, value));
  }
  void finite(const double& member) {
    if (!std::isfinite(member)) add(fieldRef(member), fmt::format("expected a finite number, found {}", member));
  }

  std::vector<DefIssue> take() { return list_.take(); }

 private:
  IssueList list_;
};

// The name becomes the directory output/<name>/: one path component, portable characters.
void validateName(const std::string& name, SceneIssues& issues) {
  const bool portable = std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
  if (name.empty() || !portable || name.front() == '.')
    issues.add(fieldRef(name), fmt::format("expected a name of letters, digits, '_', '-' and '.' not starting with '.' "
                                   "(it names the output directory), found '{}'",
                                   name));
}

void validateVideo(const VideoDef& video, SceneIssues& issues) {
  if (!(std::isfinite(video.start_s) && video.start_s >= 0.0))
    issues.add(fieldRef(video.start_s), fmt::format("expected a time >= 0, found {}", video.start_s));
  if (!std::isfinite(video.duration_s) || video.duration_s == 0.0)
    issues.add(fieldRef(video.duration_s),
               fmt::format("expected a duration > 0, or < 0 for the rest of the run, found {}", video.duration_s));
  if (!(std::isfinite(video.fps) && video.fps > 0.0 && video.fps <= 240.0))
    issues.add(fieldRef(video.fps), fmt::format("expected 0 < fps <= 240, found {}", video.fps));
  issues.within(video.width, kMinPixels, kMaxPixels);
  issues.within(video.height, kMinPixels, kMaxPixels);
  // llvmpipe resolves multisampling up to 4 samples (PLATFORM.md).
  if (video.msaa != 0 && video.msaa != 1 && video.msaa != 2 && video.msaa != 4)
    issues.add(fieldRef(video.msaa), fmt::format("expected 0, 1 (off), 2 or 4 samples, found {}", video.msaa));
  issues.within(video.crf, 0, 51);
  if (std::find(kX264Presets.begin(), kX264Presets.end(), video.preset) == kX264Presets.end()) {
    std::string message = fmt::format("expected one of {}, found '{}'", joinWords(kX264Presets), video.preset);
    if (auto suggestion = closestMatch(video.preset, kX264Presets))
      message += fmt::format(" (did you mean '{}'?)", *suggestion);
    issues.add(fieldRef(video.preset), std::move(message));
  }
  // Both 0: automatic. One set alone would be silently ignored, so that is an error.
  if (!(std::isfinite(video.tension_min_N) && video.tension_min_N >= 0.0))
    issues.add(fieldRef(video.tension_min_N), fmt::format("expected a tension >= 0, found {}", video.tension_min_N));
  else if (!(std::isfinite(video.tension_max_N) &&
             (video.tension_max_N > video.tension_min_N || (video.tension_max_N == 0.0 && video.tension_min_N == 0.0))))
    issues.add(fieldRef(video.tension_max_N),
               fmt::format("expected tension_max_N > tension_min_N = {} (both 0 = automatic), found {}",
                           video.tension_min_N, video.tension_max_N),
               {fieldRef(video.tension_min_N)});
  issues.within(video.panel_fraction, 0.2, 0.7);
  if (video.layout == VideoLayout::Report && std::isfinite(video.panel_fraction)) {
    const double panels_px = video.width * video.panel_fraction;
    const double view_px = video.width - panels_px;
    if (panels_px < kMinReportPart_px || view_px < kMinReportPart_px || video.height < kMinReportPart_px)
      issues.add(fieldRef(video.width),
                 fmt::format("the report layout needs at least {} px for the panels, for the 3-D view and in height; "
                             "found {:.0f} px of panels and {:.0f} px of view ({} x {}, panel_fraction {})",
                             kMinReportPart_px, panels_px, view_px, video.width, video.height, video.panel_fraction),
                 {fieldRef(video.panel_fraction), fieldRef(video.height), fieldRef(video.layout)});
  }
}

void validateCamera(const CameraDef& camera, SceneIssues& issues) {
  issues.finite(camera.azimuth_deg);
  issues.within(camera.elevation_deg, -90.0, 90.0);
  if (!(std::isfinite(camera.distance_m) && camera.distance_m >= 0.0))
    issues.add(fieldRef(camera.distance_m),
               fmt::format("expected a distance >= 0 (0 = automatic), found {}", camera.distance_m));
  if (!(std::isfinite(camera.fov_deg) && camera.fov_deg > 0.0 && camera.fov_deg < 180.0))
    issues.add(fieldRef(camera.fov_deg), fmt::format("expected 0 < fov_deg < 180, found {}", camera.fov_deg));
  issues.finite(camera.target_x_m);
  issues.finite(camera.target_z_m);
}

// A segment's named T-N curve must be one of the standard curves (analysis/tn_curve.hpp).
void validateTnCurveNames(const LineDef& line, SceneIssues& issues) {
  for (const SegmentDef& segment : line.segments) {
    if (!segment.tn_curve || segment.tn_curve->standard.empty()) continue;
    const std::string& name = segment.tn_curve->standard;
    if (findStandardTnCurve(name)) continue;
    std::string message =
        fmt::format("unknown T-N curve '{}': expected M and K, or one of {}", name, joinWords(standardTnCurveKeys()));
    if (auto suggestion = closestMatch(name, standardTnCurveKeys()))
      message += fmt::format(" (did you mean '{}'?)", *suggestion);
    issues.add(fieldRef(segment.tn_curve->standard), std::move(message));
  }
}

// Only once the simulation's own checks pass: the counts divide by its times.
void validateRunSize(const SceneDef& scene, SceneIssues& issues) {
  const SimulationDef& simulation = scene.simulation;
  if (!(std::isfinite(simulation.duration_s) && simulation.duration_s > 0.0 && std::isfinite(simulation.output_dt_s) &&
        simulation.output_dt_s > 0.0))
    return;
  const double samples = simulation.duration_s / simulation.output_dt_s + 1.0;
  if (!(samples <= kMaxOutputSamples))
    issues.add(fieldRef(simulation.output_dt_s),
               fmt::format("duration_s / output_dt_s = {:.4g} output samples; expected at most {:.0e}", samples,
                           kMaxOutputSamples),
               {fieldRef(simulation.duration_s)});
  const VideoDef& video = scene.video;
  if (!(std::isfinite(video.start_s) && std::isfinite(video.duration_s) && std::isfinite(video.fps) && video.fps > 0.0))
    return;
  const double window_s = video.duration_s < 0.0 ? simulation.duration_s - video.start_s
                                                 : std::min(video.duration_s, simulation.duration_s - video.start_s);
  const double frames = std::max(window_s, 0.0) * video.fps;
  if (!(frames <= kMaxVideoFrames))
    issues.add(fieldRef(video.duration_s),
               fmt::format("the video window holds {:.4g} frames at {} fps; expected at most {:.0e}", frames, video.fps,
                           kMaxVideoFrames),
               {fieldRef(video.start_s), fieldRef(video.fps), fieldRef(simulation.duration_s)});
}

}  // namespace

std::vector<DefIssue> validateSceneDef(const SceneDef& scene) {
  SceneIssues issues(scene);
  validateName(scene.name, issues);
  issues.append(validateModelDef(scene.model));
  issues.append(validateSimulationDef(scene.simulation));
  if (!(std::isfinite(scene.analysis.storm_duration_s) && scene.analysis.storm_duration_s > 0.0))
    issues.add(fieldRef(scene.analysis.storm_duration_s),
               fmt::format("expected a storm duration > 0, found {}", scene.analysis.storm_duration_s));
  validateTnCurveNames(scene.model.line, issues);
  validateVideo(scene.video, issues);
  validateCamera(scene.camera, issues);
  validateRunSize(scene, issues);
  return issues.take();
}

}  // namespace buoysim
