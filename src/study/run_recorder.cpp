#include "study/run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <tuple>

#include "analysis/cycle_maxima.hpp"
#include "analysis/extreme_statistics.hpp"
#include "analysis/top_motion_period.hpp"
#include "analysis/watch_circle.hpp"
#include "study/peaks_between_samples.hpp"
#include "study/statics_gate.hpp"
#include "io/atomic_file.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim::study {

namespace {

// The top node's columns name what it is: the buoy (with its draft) or a prescribed top, the
// fairlead (it has no draft; the line's load on it follows, Z down).
std::vector<CsvColumn> timeseriesColumns(const Model& model, bool elementTensions) {
  const bool fairlead = model.prescribedTop();
  const std::string top = fairlead ? "fairlead" : "buoy";
  std::vector<CsvColumn> columns{{"time", "s"}, {top + "_x", "m"}, {top + "_y", "m"}, {top + "_z_down", "m"}};
  if (!fairlead) columns.push_back({"buoy_draft", "m"});
  columns.insert(columns.end(), {{"surface_elevation", "m"}, {"top_tension", "N"}, {"anchor_tension", "N"}});
  if (fairlead) columns.insert(columns.end(), {{"fairlead_fx", "N"}, {"fairlead_fy", "N"}, {"fairlead_fz_down", "N"}});
  if (model.hasSinker)
    columns.insert(columns.end(), {{"sinker_x", "m"}, {"sinker_y", "m"}, {"sinker_z_down", "m"},
                                   {"sinker_drag_distance", "m"}, {"sinker_bed_force", "N"}});
  // A spar (Frame::Spar): its Euler angles as core/body/spar_pose.hpp defines them (roll about X,
  // pitch about Y, yaw about Z down, applied yaw first), the light's elevation in the nautical
  // sense (the lantern's height above the water) and 1 while its beam reaches the horizon.
  if (model.hasSpar)
    columns.insert(columns.end(), {{"spar_tilt", "deg"}, {"spar_heel_direction", "deg"}, {"spar_roll", "deg"},
                                   {"spar_pitch", "deg"}, {"spar_yaw", "deg"}, {"spar_freeboard", "m"},
                                   {"spar_wetted_fraction", "-"}, {"light_elevation", "m"}, {"light_visible", "-"}});
  if (elementTensions)
    for (int e = 0; e < model.elementCount(); ++e) columns.push_back({fmt::format("tension_e{}", e), "N"});
  return columns;
}

std::vector<CsvColumn> nodeColumns(const Model& model) {
  std::vector<CsvColumn> columns{{"time", "s"}};
  for (int i = 0; i <= model.elementCount(); ++i) {
    columns.push_back({fmt::format("x_{}", i), "m"});
    columns.push_back({fmt::format("y_{}", i), "m"});
    columns.push_back({fmt::format("z_down_{}", i), "m"});
  }
  return columns;
}

// A prescribed top's fairlead load {fx, fy, fz_down, magnitude} (N); null for a buoy.
nlohmann::json fairleadForceJson(const Model& model, const Frame& frame) {
  if (!model.prescribedTop()) return nullptr;
  const auto& f = frame.fairleadForce_N;
  return {{"fx", f[0]}, {"fy", f[1]}, {"fz_down", f[2]}, {"magnitude", std::hypot(f[0], f[1], f[2])}};
}

}  // namespace

nlohmann::json watchCircleJson(const Model& model, const TensionWindowStatistics& window) {
  const FrameTrack& track = window.samples;
  if (track.empty()) return {{"samples", 0}};
  const WatchCircle circle =
      computeWatchCircle(track.time_s(), track.buoyX_m(), track.buoyY_m(), model.anchor_m.x(), model.anchor_m.y());
  return {{"samples", circle.samples},
          {"max_distance_m", circle.maxDistance_m},
          {"max_distance_time_s", circle.maxDistanceTime_s},
          {"mean_x_m", circle.meanX_m},
          {"mean_y_m", circle.meanY_m},
          {"mean_offset_m", circle.meanOffset_m},
          {"mean_bearing_deg", circle.meanBearing_deg},
          {"radius95_m", circle.radius95_m}};
}

nlohmann::json fairleadStatisticsJson(const Model& model, const TensionWindowStatistics& window, double windowEnd_s) {
  if (!model.prescribedTop()) return nullptr;
  nlohmann::json json = {{"magnitude", statisticsJson(window.fairleadMagnitude_N)},
                         {"fx", statisticsJson(window.fairleadComponent_N[0])},
                         {"fy", statisticsJson(window.fairleadComponent_N[1])},
                         {"fz_down", statisticsJson(window.fairleadComponent_N[2])}};
  const std::optional<double> period_s = periodicTopMotionPeriod_s(model.def.top);
  if (!period_s) return json;
  const TimeWindow cycleWindow{window.samples.window().start_s, std::min(window.samples.window().end_s, windowEnd_s)};
  const CycleMaxima cycles =
      cycleMaxima(window.samples.time_s(), window.fairleadMagnitudeSeries_N, *period_s, cycleWindow);
  json["cycle_period_s"] = *period_s;
  json["cycle_maxima_N"] = cycles.maximum;
  json["cycle_maxima_time_s"] = cycles.maximumTime_s;
  json["mean_cycle_maximum_N"] = cycles.count() == 0 ? nlohmann::json() : nlohmann::json(cycles.meanMaximum());
  return json;
}

nlohmann::json statisticsJson(const RunningStatistics& statistics) {
  if (statistics.count() == 0) return {{"samples", 0}};  // no sample in the window: no numbers
  return {{"samples", statistics.count()},
          {"mean_N", statistics.mean()},
          {"max_N", statistics.max()},
          {"min_N", statistics.min()},
          {"std_N", statistics.standardDeviation()},
          {"mean_lbf", toPoundsForce(statistics.mean())},
          {"max_lbf", toPoundsForce(statistics.max())},
          {"min_lbf", toPoundsForce(statistics.min())},
          {"std_lbf", toPoundsForce(statistics.standardDeviation())}};
}

TensionExtremes tensionExtremes(const TensionWindowStatistics& window, double sampleInterval_s,
                                double stormDuration_s) {
  TensionExtremes extremes;
  extremes.stormDuration_s = stormDuration_s;
  const Upcrossings crossings = meanUpcrossings(window.samples.topTension_N(), sampleInterval_s);
  extremes.upcrossings = crossings.count;
  extremes.zeroUpcrossingPeriod_s = crossings.meanPeriod_s;
  extremes.mostProbableMaximum_N =
      window.top_N.count() == 0 ? 0.0
                                : rayleighMostProbableMaximum(window.top_N.mean(), window.top_N.standardDeviation(),
                                                              crossings.meanPeriod_s, stormDuration_s);
  return extremes;
}

void addExtremesTo(nlohmann::json& statistics, const TensionExtremes& extremes) {
  if (statistics.value("samples", 0) == 0) return;
  statistics["upcrossings"] = extremes.upcrossings;
  statistics["zero_upcrossing_period_s"] = extremes.zeroUpcrossingPeriod_s;
  statistics["storm_duration_s"] = extremes.stormDuration_s;
  statistics["mpm_N"] = extremes.mostProbableMaximum_N;
  statistics["mpm_lbf"] = toPoundsForce(extremes.mostProbableMaximum_N);
}

TensionExtremes RunRecorder::extremes() const {
  return tensionExtremes(window_, scene_.simulation.output_dt_s, scene_.analysis.storm_duration_s);
}

nlohmann::json staticsJson(const Model& model, const StaticsResult& statics) {
  const Frame& frame = statics.frame;
  const HorizontalOffset offset =
      horizontalOffset(frame.nodeX_m.front() - model.anchor_m.x(), frame.nodeY_m.front() - model.anchor_m.y());
  nlohmann::json json = {{"converged", statics.converged},
                         {"iterations", statics.iterations},
                         {"residual_N", statics.residual_N},
                         {"tolerance_N", statics.tolerance_N},
                         {"top_tension_N", frame.topTension_N()},
                         {"top_tension_lbf", toPoundsForce(frame.topTension_N())},
                         {"anchor_tension_N", frame.anchorTension_N()},
                         {"anchor_tension_lbf", toPoundsForce(frame.anchorTension_N())},
                         {"buoy_offset_m", offset.distance_m},
                         {"buoy_bearing_deg", offset.bearing_deg},
                         {"buoy_x_m", frame.nodeX_m.front()},
                         {"buoy_y_m", frame.nodeY_m.front()},
                         {"buoy_draft_m", frame.buoyDraft_m},
                         {"elements", model.elementCount()},
                         {"fairlead_force_N", fairleadForceJson(model, frame)},
                         {"problem", staticsProblemJson(staticsProblem(model, statics))}};
  if (statics.sinker) json["sinker"] = sinkerHoldingJson(*statics.sinker);
  if (frame.spar)
    json["spar"] = {{"tilt_deg", frame.spar->tilt_deg},
                    {"heel_direction_deg", frame.spar->heelDirection_deg},
                    {"roll_rad", frame.spar->angles_rad[0]},
                    {"pitch_rad", frame.spar->angles_rad[1]},
                    {"freeboard_m", frame.spar->freeboard_m},
                    {"wetted_fraction", frame.spar->wettedFraction},
                    {"light_elevation_m", frame.spar->lightHeight_m},
                    {"light_visible", frame.spar->lightVisible}};
  return json;
}

nlohmann::json sinkerHoldingJson(const SinkerHolding& holding) {
  return {{"pull_N", holding.pull_N},
          {"capacity_N", holding.capacity_N},
          {"bed_force_N", holding.bedForce_N},
          {"holds", holding.holds}};
}

nlohmann::json sparJson(const SparMotion& motion) {
  if (motion.windowSamples == 0) return {{"samples", 0}};
  return {{"samples", motion.windowSamples},
          {"tilt_deg",
           {{"mean", motion.tilt_deg.mean()},
            {"max", motion.tilt_deg.max()},
            {"max_time_s", motion.maxTiltTime_s},
            {"max_heel_direction_deg", motion.maxTiltHeelDirection_deg},
            {"std", motion.tilt_deg.standardDeviation()},
            {"upcrossings", motion.tiltUpcrossings},
            {"zero_upcrossing_period_s", motion.tiltZeroUpcrossingPeriod_s},
            {"mpm", motion.mostProbableMaximumTilt_deg}}},
          {"min_freeboard_m", motion.minFreeboard_m},
          {"min_freeboard_time_s", motion.minFreeboardTime_s},
          {"awash_time_s", motion.awashTime_s},
          {"light_hidden_fraction", motion.lightHiddenFraction},
          {"max_wetted_fraction", motion.maxWettedFraction}};
}

nlohmann::json sinkerJson(const SinkerMotion& motion) {
  const nlohmann::json none;  // a value of the run, or of the window, without a frame in it
  const bool run = motion.frames > 0, window = motion.windowSamples > 0;
  const auto& p = motion.finalPosition_m;
  return {{"drag_distance_m", run ? nlohmann::json(motion.dragDistance_m) : none},
          {"max_displacement_m", run ? nlohmann::json(motion.maxDisplacement_m) : none},
          {"max_displacement_time_s", run ? nlohmann::json(motion.maxDisplacementTime_s) : none},
          {"final_position_m", run ? nlohmann::json{p[0], p[1], p[2]} : none},
          {"samples", motion.windowSamples},
          {"window_drag_distance_m", window ? nlohmann::json(motion.windowDragDistance_m) : none},
          {"lifted_fraction", window ? nlohmann::json(motion.liftedFraction) : none}};
}

RunRecorder::RunRecorder(const SceneDef& scene, const std::string& scenePath, const Model& model,
                         const std::filesystem::path& outputDir)
    : scene_(scene), scenePath_(scenePath), model_(model), outputDir_(outputDir), grid_(outputGrid(scene.simulation)) {
  window_.samples = FrameTrack(TimeWindow{scene.simulation.analysis_start_s, scene.simulation.duration_s});
  if (model.hasSinker) sinker_.emplace(window_.samples.window());
  if (model.hasSpar) spar_.emplace(window_.samples.window());
  if (outputDir_.empty()) return;
  ensureDirectory(outputDir_);
  timeseries_ = std::make_unique<CsvWriter>(outputDir_ / "timeseries.csv",
                                            timeseriesColumns(model, scene.simulation.element_tensions));
  nodes_ = std::make_unique<CsvWriter>(outputDir_ / "nodes.csv", nodeColumns(model));
}

RunRecorder::~RunRecorder() = default;

void RunRecorder::record(const Frame& frame) {
  if (!grid_.take(frame.time_s)) return;

  if (timeseries_) writeRows(frame);
  if (sinker_) sinker_->add(frame);
  if (spar_) spar_->add(frame);
  if (window_.samples.add(frame)) {
    window_.top_N.add(frame.topTension_N());
    window_.anchor_N.add(frame.anchorTension_N());
    window_.buoyDraft_m.add(frame.buoyDraft_m);
    if (model_.prescribedTop()) {  // a buoy has no fairlead force (summary.json: null)
      const auto& f = frame.fairleadForce_N;
      for (int c = 0; c < 3; ++c) window_.fairleadComponent_N[c].add(f[c]);
      const double magnitude_N = std::hypot(f[0], f[1], f[2]);
      window_.fairleadMagnitude_N.add(magnitude_N);
      window_.fairleadMagnitudeSeries_N.push_back(magnitude_N);
    }
  }
  for (int e = 0; e < model_.elementCount(); ++e) {
    if (model_.law[e] != TensionLaw::Synthetic) continue;
    const double utilisation = frame.elementTension_N[e] / model_.breakingStrength_N[e];
    if (utilisation > maxUtilisation_) {
      maxUtilisation_ = utilisation;
      maxUtilisationTime_s_ = frame.time_s;
      maxUtilisationElement_ = e;
    }
  }
}

void RunRecorder::writeRows(const Frame& frame) {
  // In the order of timeseriesColumns.
  const bool fairlead = model_.prescribedTop();
  row_ = {frame.time_s, frame.nodeX_m.front(), frame.nodeY_m.front(), frame.nodeZ_m.front()};
  if (!fairlead) row_.push_back(frame.buoyDraft_m);
  row_.insert(row_.end(), {frame.surfaceElevation_m, frame.topTension_N(), frame.anchorTension_N()});
  if (fairlead) row_.insert(row_.end(), frame.fairleadForce_N.begin(), frame.fairleadForce_N.end());
  if (model_.hasSinker)
    row_.insert(row_.end(), {frame.nodeX_m.back(), frame.nodeY_m.back(), frame.nodeZ_m.back(),
                             frame.sinkerDragDistance_m, frame.sinkerBedForce_N});
  if (frame.spar) {
    const Frame::Spar& spar = *frame.spar;
    constexpr double kDeg = 180.0 / std::numbers::pi;
    row_.insert(row_.end(), {spar.tilt_deg, spar.heelDirection_deg, spar.angles_rad[0] * kDeg, spar.angles_rad[1] * kDeg,
                             spar.angles_rad[2] * kDeg, spar.freeboard_m, spar.wettedFraction, spar.lightHeight_m,
                             spar.lightVisible ? 1.0 : 0.0});
  }
  if (scene_.simulation.element_tensions) row_.insert(row_.end(), frame.elementTension_N.begin(), frame.elementTension_N.end());
  timeseries_->writeRow(row_);

  row_.assign(1, frame.time_s);
  for (int i = 0; i < frame.nodeCount(); ++i) {
    row_.push_back(frame.nodeX_m[i]);
    row_.push_back(frame.nodeY_m[i]);
    row_.push_back(frame.nodeZ_m[i]);
  }
  nodes_->writeRow(row_);
}

nlohmann::json RunRecorder::finish(const StaticsResult& statics, const SimulationResult& run,
                                   std::span<const WindowAdjustment> adjustments, const nlohmann::json& entries) {
  if (timeseries_) {
    timeseries_->commit();
    nodes_->commit();
  }
  const double simulated_s = run.endTime_s;
  nlohmann::json warnings = nlohmann::json::array();
  if (maxUtilisation_ > 1.0)
    warnings.push_back(fmt::format("element {} passed its breaking strength: T/B_s = {:.3f} at t = {:.2f} s",
                                   maxUtilisationElement_, maxUtilisation_, maxUtilisationTime_s_));
  if (!statics.converged)
    warnings.push_back(fmt::format("statics did not converge: residual {:.3g} N", statics.residual_N));
  const double outputInterval_s = scene_.simulation.output_dt_s;
  for (const auto& [load, samples, steps] :
       {std::tuple{"top tension", &window_.top_N, &run.topTensionAtSteps},
        std::tuple{"anchor tension", &window_.anchor_N, &run.anchorTensionAtSteps}})
    if (auto warning = missedPeakWarning(load, *samples, *steps, outputInterval_s)) warnings.push_back(*warning);
  const TimeWindow& window = window_.samples.window();
  nlohmann::json topTension = statisticsJson(window_.top_N);
  addExtremesTo(topTension, extremes());
  addPeaksAtStepsTo(topTension, run.topTensionAtSteps);
  nlohmann::json anchorTension = statisticsJson(window_.anchor_N);
  addPeaksAtStepsTo(anchorTension, run.anchorTensionAtSteps);
  nlohmann::json summary = {
      {"scene", scene_.name},
      {"scene_file", scenePath_},
      {"convention", "X, Y horizontal (X north, Y east: +Y is 90 deg clockwise from +X seen from above), Z positive "
                     "down from the mean surface; directions from +X towards +Y, where the water goes to"},
      {"parameters", sceneToJson(scene_)},
      {"statics", staticsJson(model_, statics)},
      {"run",
       {{"status", toString(run.status)},
        {"failure", run.failure},
        {"end_time_s", simulated_s},
        {"integrator", toString(scene_.simulation.integrator.method)},
        {"accepted_steps", run.integrator.acceptedSteps},
        {"rejected_steps", run.integrator.rejectedSteps},
        {"rhs_evaluations", run.integrator.rhsEvaluations},
        {"wall_time_s", run.wallTime_s},
        {"real_time_factor", run.wallTime_s > 0.0 ? simulated_s / run.wallTime_s : 0.0}}},
      {"analysis_window_s", {window.start_s, std::min(window.end_s, simulated_s)}},
      {"top_tension", topTension},
      {"anchor_tension", anchorTension},
      {"fairlead_force", fairleadStatisticsJson(model_, window_, simulated_s)},
      {"watch_circle", watchCircleJson(model_, window_)},
      {"max_utilisation", maxUtilisation_},
      {"warnings", warnings}};
  if (sinker_) {
    const Frame& rest = statics.frame;  // the sinker's static place: the last node
    summary["sinker"] = sinkerJson(sinker_->motion(rest.nodeX_m.back(), rest.nodeY_m.back()));
  }
  if (spar_) summary["spar"] = sparJson(spar_->motion(scene_.simulation.output_dt_s, scene_.analysis.storm_duration_s));
  addAdjustmentsTo(summary, adjustments);
  summary.update(entries);
  if (!outputDir_.empty()) writeFileAtomically(outputDir_ / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace buoysim::study
