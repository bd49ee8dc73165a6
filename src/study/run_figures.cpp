#include "study/run_figures.hpp"

#include <fmt/format.h>

#include <optional>

#include "analysis/watch_circle.hpp"
#include "study/sea_run_figures.hpp"
#include "core/sea/current_profile.hpp"
#include "plot/direction_text.hpp"
#include "plot/plan_figure.hpp"
#include "plot/range_figure.hpp"
#include "plot/tension_profile_figure.hpp"
#include "plot/timeseries_figure.hpp"
#include "plot/tilt_figures.hpp"
#include "plot/tilt_rose_figure.hpp"
#include "plot/watch_circle_figure.hpp"
#include "study/usage_error.hpp"

namespace buoysim::study {

namespace {

std::string windowText(const AnalysisWindow& window) {
  return fmt::format("t = {:g}-{:g} s", window.start_s, window.end_s);
}

void append(std::vector<std::filesystem::path>& images, const FigureFiles& files) {
  images.insert(images.end(), files.images.begin(), files.images.end());
}

std::string sweptText(const AnalysisWindow& window) {
  return window.envelopeStart_s > window.start_s ? "the last wave period" : "the analysis window";
}

// Where the waves and the surface current go, for the watch circle's arrows: none without
// waves, none for a still surface.
struct Directions {
  std::optional<double> waves_deg;
  std::optional<double> surfaceCurrent_deg;
};

Directions directionsOf(const ModelDef& model, const CurrentProfile& current) {
  Directions directions;
  if (hasWaves(model.waves)) directions.waves_deg = normalisedDegrees(model.waves.direction_deg);
  if (current.surfaceSpeed_m_s() > 0.0) directions.surfaceCurrent_deg = current.surfaceDirection_deg();
  return directions;
}

// "H = 1 m, T = 10 s" for a regular wave; the sea's own words for an irregular one.
std::string waveConditions(const WaveDef& waves) {
  const std::string spread = waves.spreading > 0.0 ? fmt::format(", s = {:g}", waves.spreading) : std::string();
  switch (waves.type) {
    case WaveType::Jonswap:
      return fmt::format("JONSWAP H_s = {:g} m, T_p = {:g} s, γ = {:g}{}", waves.height_m, waves.period_s,
                         waves.peak_enhancement, spread);
    case WaveType::Spectrum: return fmt::format("spectrum {}{}", std::filesystem::path(waves.file).filename().string(), spread);
    case WaveType::Record: return fmt::format("record {}", std::filesystem::path(waves.file).filename().string());
    case WaveType::Airy:
    case WaveType::None: break;
  }
  return fmt::format("H = {:g} m, T = {:g} s", waves.height_m, waves.period_s);
}

std::string towards(const std::optional<double>& direction_deg) {
  return direction_deg ? " towards " + degreesText(*direction_deg) : std::string();
}

// The plane, the mean buoy position in it and how far the line strays from it.
void writePlaneTable(const RunAnalysis& analysis, const PlaneProfile& profile,
                     const std::filesystem::path& path) {
  const char* sources[] = {"buoy", "current", "plus_x"};
  CsvTable table({{"heading_deg", "deg"},
                  {"heading_from", "-"},
                  {"anchor_x_north_m", "m"},
                  {"anchor_y_east_m", "m"},
                  {"buoy_mean_x_north_m", "m"},
                  {"buoy_mean_y_east_m", "m"},
                  {"max_abs_off_plane_m", "m"},
                  {"off_plane_threshold_m", "m"},
                  {"leaves_plane", "-"}});
  const std::vector<double> x = analysis.meanNodeX_m();
  const std::vector<double> y = analysis.meanNodeY_m();
  table.addRow({CsvTable::formatNumber(profile.plane.heading_deg()),
                sources[static_cast<int>(profile.plane.source)], CsvTable::formatNumber(profile.plane.anchorX_m),
                CsvTable::formatNumber(profile.plane.anchorY_m), CsvTable::formatNumber(x.front()),
                CsvTable::formatNumber(y.front()), CsvTable::formatNumber(profile.maxAbsOffPlane_m),
                CsvTable::formatNumber(profile.offPlaneThreshold_m), profile.leavesPlane ? "1" : "0"});
  table.writeAtomically(path);
}

}  // namespace

std::string runConditions(const SceneDef& scene) {
  const ModelDef& model = scene.model;
  const CurrentProfile current(model.current, model.water.depth_m);
  const Directions directions = directionsOf(model, current);
  // A 2-D scene (everything towards 0°) keeps its short titles.
  const bool showDirections = directions.waves_deg.value_or(0.0) != 0.0 ||
                              directions.surfaceCurrent_deg.value_or(0.0) != 0.0 || !current.hasOneDirection();
  const std::string waves =
      directions.waves_deg ? fmt::format("{}{}", waveConditions(model.waves),
                                         showDirections ? towards(directions.waves_deg) : std::string())
                           : std::string("no waves");
  std::string profile;  // what U means for a profile that is not uniform
  if (current.type() != CurrentProfileType::Uniform)
    profile = fmt::format(" ({}{})", toString(current.type()), current.hasOneDirection() ? "" : ", turning with depth");
  return fmt::format("{}, U = {:.2f} m/s{}{}, {} elements", waves, current.surfaceSpeed_m_s(),
                     showDirections ? towards(directions.surfaceCurrent_deg) : std::string(), profile,
                     model.line.elements);
}

ProfileSeries meanProfileSeries(std::string label, const Model& model, const PlaneProfile& profile,
                                bool withEnvelope) {
  ProfileSeries series;
  series.label = std::move(label);
  series.x_m = profile.along_m;
  series.z_down_m = profile.z_down_m;
  if (withEnvelope && !profile.envelope.empty()) series.envelope = profile.envelope;
  series.clumpNodes = model.clumpNodes();
  return series;
}

RunAnalysis runAnalysisFor(const SceneDef& scene, const Model& model) {
  return RunAnalysis(analysisWindowFor(scene.simulation, scene.model.waves), mooringSiteOf(model));
}

void requireFigureSamples(const SceneDef& scene, const RunAnalysis& analysis) {
  if (analysis.windowSampleCount() == 0)
    throw UsageError(fmt::format("no samples in the analysis window (t >= {} s): no figures",
                                 scene.simulation.analysis_start_s));
}

std::vector<std::filesystem::path> writeRunFigures(const SceneDef& scene, const Model& model,
                                                   const RunAnalysis& analysis,
                                                   const std::filesystem::path& directory) {
  const std::string conditions = runConditions(scene);
  const AnalysisWindow& window = analysis.window();
  const double waterDepth_m = scene.model.water.depth_m;
  const PlaneProfile plane = analysis.planeProfile();
  const ProfileHorizontal horizontal = profileHorizontalOf(plane.plane);
  std::vector<std::filesystem::path> images;

  ProfileFamilyFigure profile;
  profile.title = fmt::format("Mean rope profile, {} ({})", conditions, windowText(window));
  profile.waterDepth_m = waterDepth_m;
  profile.horizontal = horizontal;
  profile.series.push_back(meanProfileSeries("Mean profile", model, plane, true));
  profile.envelopeLabel = "Swept over " + sweptText(window);
  const std::vector<std::string> notes =
      plane.leavesPlane ? std::vector{fmt::format("Line up to {:.1f} m off this plane (plan)", plane.maxAbsOffPlane_m)}
                        : std::vector<std::string>{};
  profile.notes = notes;
  append(images, writeProfileFamilyFigure({directory, "profile", {}}, profile));

  TensionProfileFigure coloured;
  coloured.title = fmt::format("Rope coloured by mean tension, {} ({})", conditions, windowText(window));
  coloured.waterDepth_m = waterDepth_m;
  coloured.horizontal = horizontal;
  coloured.x_m = plane.along_m;
  coloured.z_down_m = plane.z_down_m;
  coloured.elementTension_N = analysis.elementMeanTension_N();
  coloured.clumpNodes = model.clumpNodes();
  coloured.notes = notes;
  append(images, writeTensionProfileFigure({directory, "tension_profile", {}}, coloured));

  TensionTimeSeriesFigure series;
  const bool fairlead = model.prescribedTop();
  series.topName = fairlead ? "fairlead" : "buoy";
  series.title = fmt::format("Tension at the {} and the anchor, {}", series.topName, conditions);
  series.time_s = analysis.time_s();
  series.topTension_N = analysis.topTension_N();
  series.anchorTension_N = analysis.anchorTension_N();
  series.analysisStart_s = window.start_s;
  series.analysisEnd_s = window.end_s;
  append(images, writeTensionTimeSeriesFigure({directory, "tension_timeseries", {}}, series));

  TensionRangeFigure range;
  range.title = fmt::format("Tension range along the rope, {} ({})", conditions, windowText(window));
  for (int e = 0; e < model.elementCount(); ++e) {
    const auto element = static_cast<std::size_t>(e);
    range.arcLength_m.push_back(model.arcStart_m[element] + 0.5 * model.restLength_m[element]);
  }
  range.minTension_N = analysis.elementMinTension_N();
  range.meanTension_N = analysis.elementMeanTension_N();
  range.maxTension_N = analysis.elementMaxTension_N();
  for (std::size_t node : model.clumpNodes()) range.clumpArcLength_m.push_back(model.nodeArc_m[node]);
  append(images, writeTensionRangeFigure({directory, "tension_range", {}}, range));

  const Directions directions = directionsOf(scene.model, model.ocean.current());
  WatchCircleFigure watch;
  watch.sceneName = scene.name;
  watch.topLabel = fairlead ? "Fairlead" : "Buoy";
  watch.time_s = analysis.trackTime_s();
  watch.x_m = analysis.trackX_m();
  watch.y_m = analysis.trackY_m();
  watch.anchorX_m = model.anchor_m.x();
  watch.anchorY_m = model.anchor_m.y();
  watch.circle = computeWatchCircle(watch.time_s, watch.x_m, watch.y_m, watch.anchorX_m, watch.anchorY_m);
  if (model.hasSinker) {
    watch.sinkerX_m = analysis.bottomTrackX_m();
    watch.sinkerY_m = analysis.bottomTrackY_m();
  }
  watch.waveDirection_deg = directions.waves_deg;
  watch.currentDirection_deg = directions.surfaceCurrent_deg;
  append(images, writeWatchCircleFigure({directory, kWatchCircleFigureName, {}}, watch));
  if (const SparTrack* spar = analysis.spar()) {
    // The tilt over the run and its rose over the window (issue 21).
    const SparMotion motion = spar->motion(scene.simulation.output_dt_s, scene.analysis.storm_duration_s);
    const std::optional<double> divergence =  // a spar without a `light` has its height 0
        model.spar.lightHeight_m != 0.0 ? std::optional<double>(scene.model.buoy.light.vertical_divergence_deg)
                                        : std::nullopt;
    TiltTimeSeriesFigure tilt;
    tilt.sceneName = scene.name;
    tilt.time_s = spar->time_s();
    tilt.tilt_deg = spar->tilt_deg();
    tilt.freeboard_m = spar->freeboard_m();
    tilt.analysisStart_s = window.start_s;
    tilt.analysisEnd_s = window.end_s;
    if (motion.windowSamples > 0) tilt.mostProbableMaximumTilt_deg = motion.mostProbableMaximumTilt_deg;
    tilt.lightDivergence_deg = divergence;
    append(images, writeTiltTimeSeriesFigure({directory, kTiltTimeSeriesFigureName, {}}, tilt));
    TiltRoseFigure rose;
    rose.sceneName = scene.name;
    for (std::size_t k = 0; k < spar->time_s().size(); ++k) {
      if (!spar->window().contains(spar->time_s()[k])) continue;
      rose.time_s.push_back(spar->time_s()[k]);
      rose.heelDirection_deg.push_back(spar->heelDirection_deg()[k]);
      rose.tilt_deg.push_back(spar->tilt_deg()[k]);
    }
    rose.waveDirection_deg = directions.waves_deg;
    rose.currentDirection_deg = directions.surfaceCurrent_deg;
    if (scene.model.wind.speed_m_s > 0.0) rose.windDirection_deg = normalisedDegrees(scene.model.wind.direction_deg);
    rose.lightDivergence_deg = divergence;
    if (!rose.time_s.empty()) append(images, writeTiltRoseFigure({directory, kTiltRoseFigureName, {}}, rose));
  }
  const std::vector<std::filesystem::path> sea = writeSeaFigures(scene, model, analysis, directory, conditions);
  images.insert(images.end(), sea.begin(), sea.end());

  if (plane.leavesPlane) {
    PlanFigure plan;
    plan.topLabel = watch.topLabel;
    plan.title = fmt::format("Mean line seen from above, {} ({})", conditions, windowText(window));
    plan.subtitle = fmt::format("Off the profiles' plane: up to {:.2f} m (mean line), {:.2f} m (over {})   ·   "
                                "a plan is drawn beyond {:.2f} m",
                                plane.maxAbsOffPlaneMean_m, plane.maxAbsOffPlane_m, sweptText(window),
                                plane.offPlaneThreshold_m);
    plan.x_m = analysis.meanNodeX_m();
    plan.y_m = analysis.meanNodeY_m();
    plan.z_down_m = plane.z_down_m;
    plan.offPlane_m = plane.offPlane_m;
    plan.anchorX_m = model.anchor_m.x();
    plan.anchorY_m = model.anchor_m.y();
    plan.clumpNodes = model.clumpNodes();
    const PlanOutline swept = sweptPlanOutline(plane);
    plan.sweptX_m = swept.x_m;
    plan.sweptY_m = swept.y_m;
    plan.sweptLabel = profile.envelopeLabel;
    plan.planeHeading_deg = plane.plane.heading_deg();
    append(images, writePlanFigure({directory, kPlanFigureName, {}}, plan));
  }
  writePlaneTable(analysis, plane, directory / "profile_plane.csv");
  return images;
}

}  // namespace buoysim::study
