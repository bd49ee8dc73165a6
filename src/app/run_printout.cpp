#include "app/run_printout.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/simulation.hpp"
#include "analysis/statistics.hpp"
#include "plot/units.hpp"
#include "study/statics_report.hpp"

namespace buoysim::app {

namespace {

// "0.149 kN", "1.23 kN", "11.4 kN", "123 kN": three figures or whole kilonewtons.
std::string kilonewtonsText(double force_N) {
  const double force_kN = kilonewtonsFromNewtons(force_N);
  const double size_kN = std::abs(force_kN);
  const int decimals = size_kN >= 100.0 ? 0 : size_kN >= 10.0 ? 1 : size_kN >= 1.0 ? 2 : 3;
  return fmt::format("{:.{}f} kN", force_kN, decimals);
}

// Whether the bed holds the sinker against the line's pull in the statics (mu N its limit).
std::string sinkerHoldingText(const SinkerHolding& holding) {
  const std::string pull = kilonewtonsText(holding.pull_N), capacity = kilonewtonsText(holding.capacity_N);
  if (holding.holds)
    return fmt::format("holds, pull {} of its {} friction capacity (mu N, N = {})", pull, capacity,
                       kilonewtonsText(holding.bedForce_N));
  if (holding.bedForce_N == 0.0)
    return fmt::format("would drag: the line lifts it off the bed (N = 0), nothing holds its pull of {}", pull);
  return fmt::format("would drag: pull {} exceeds its friction capacity {} by {} (mu N, N = {})", pull, capacity,
                     kilonewtonsText(holding.pull_N - holding.capacity_N), kilonewtonsText(holding.bedForce_N));
}

// How far the sinker slid and strayed over the run, and how often the line lifted it off.
void printSinkerRun(const nlohmann::json& sinker) {
  if (sinker["drag_distance_m"].is_null()) return;  // no frame recorded
  fmt::print("  sinker: dragged {:.3g} m over the run", sinker["drag_distance_m"].get<double>());
  if (!sinker["window_drag_distance_m"].is_null())
    fmt::print(" ({:.3g} m in the analysis window)", sinker["window_drag_distance_m"].get<double>());
  fmt::print(", at most {:.3g} m from its static place (t = {:.2f} s)", sinker["max_displacement_m"].get<double>(),
             sinker["max_displacement_time_s"].get<double>());
  if (!sinker["lifted_fraction"].is_null())
    fmt::print("; off the bed in {:.1f} % of the window's samples", 100.0 * sinker["lifted_fraction"].get<double>());
  fmt::print("\n");
}

// A spar's attitude over the window: its tilt, its deck's freeboard and its light.
void printSparRun(const nlohmann::json& spar) {
  if (spar.value("samples", 0) == 0) return;  // no frame in the window
  const nlohmann::json& tilt = spar["tilt_deg"];
  fmt::print("  spar: tilt mean {:.2f} deg, max {:.2f} deg (t = {:.2f} s, leaning towards {:.0f} deg), MPM {:.2f} deg\n",
             tilt["mean"].get<double>(), tilt["max"].get<double>(), tilt["max_time_s"].get<double>(),
             tilt["max_heel_direction_deg"].get<double>(), tilt["mpm"].get<double>());
  fmt::print("  spar: least freeboard {:.2f} m (t = {:.2f} s), awash {:.1f} s; the light misses the horizon in "
             "{:.1f} % of the window\n",
             spar["min_freeboard_m"].get<double>(), spar["min_freeboard_time_s"].get<double>(),
             spar["awash_time_s"].get<double>(), 100.0 * spar["light_hidden_fraction"].get<double>());
}

// A periodic top motion's snatch load: the mean of |F|'s largest value in each whole period.
void printCycleMaxima(const nlohmann::json& fairlead) {
  if (!fairlead.contains("cycle_maxima_N")) return;  // the motion has no period
  const auto maxima = fairlead["cycle_maxima_N"].get<std::vector<double>>();
  const double period_s = fairlead["cycle_period_s"].get<double>();
  if (maxima.empty()) {
    fmt::print("  fairlead load: no whole motion period ({:g} s) in the analysis window\n", period_s);
    return;
  }
  const auto [lowest, highest] = std::minmax_element(maxima.begin(), maxima.end());
  fmt::print("  fairlead load: mean of the {} cycle maxima (period {:g} s) {:.1f} N, from {:.1f} to {:.1f} N\n",
             maxima.size(), period_s, fairlead["mean_cycle_maximum_N"].get<double>(), *lowest, *highest);
}

// The simulation's own speed (without the drawing and encoding beside it: study/consumer_clock).
void printSimulationSpeed(double wall_s, double realTimeFactor) {
  fmt::print("  simulation: {:.2f} s wall, {:.0f}x real time\n", wall_s, realTimeFactor);
}

// The rope's colour bar and what it holds: "0-2.5 kN, ...".
void printColourScale(const study::VideoColourScale& scale) {
  const auto kN = [](double force_N) { return kilonewtonsFromNewtons(force_N); };
  const std::string range = fmt::format("{:g}-{:g} kN", kN(scale.range.min_N), kN(scale.range.max_N));
  const std::string largest = kilonewtonsText(scale.largestTension_N);
  if (!scale.fromScene) {
    fmt::print("  colour bar: {}, the round number at or above the video's largest tension, {}\n", range, largest);
    return;
  }
  const bool saturates = scale.largestTension_N > scale.range.max_N;
  fmt::print("  colour bar: {}, the scene's (video.tension_min_N, tension_max_N); the video's largest tension {}{}\n",
             range, largest, saturates ? ", above the bar: the rope saturates there" : "");
}

}  // namespace

void printStatics(const SceneDef& scene, const Model& model, const StaticsResult& statics) {
  const Frame& frame = statics.frame;
  const CurrentProfile& current = model.ocean.current();
  fmt::print("statics of '{}': {} elements, current {:.3g} m/s towards {:.1f} deg ({} profile), depth {:.4g} m\n",
             scene.name, model.elementCount(), current.surfaceSpeed_m_s(), current.surfaceDirection_deg(),
             toString(current.type()), model.ocean.depth_m());
  fmt::print("  {} after {} iterations, residual {} (tolerance {:.2e} N)\n",
             statics.converged ? "converged" : "NOT CONVERGED", statics.iterations,
             study::residualText(statics.residual_N), statics.tolerance_N);
  fmt::print("  top tension     {:10.1f} N  {:8.1f} lbf\n", frame.topTension_N(), toPoundsForce(frame.topTension_N()));
  fmt::print("  anchor tension  {:10.1f} N  {:8.1f} lbf\n", frame.anchorTension_N(),
             toPoundsForce(frame.anchorTension_N()));
  if (statics.sinker) fmt::print("  sinker: {}\n", sinkerHoldingText(*statics.sinker));
  const HorizontalOffset offset = horizontalOffset(frame.nodeX_m.front() - model.anchor_m.x(),
                                                   frame.nodeY_m.front() - model.anchor_m.y());
  if (model.prescribedTop()) {
    const auto& f = frame.fairleadForce_N;
    fmt::print("  fairlead at     ({:.2f}, {:.2f}, {:.2f}) m (Z down), load ({:.1f}, {:.1f}, {:.1f}) N\n",
               frame.nodeX_m.front(), frame.nodeY_m.front(), frame.nodeZ_m.front(), f[0], f[1], f[2]);
    return;
  }
  fmt::print("  buoy offset     {:10.2f} m   bearing {:.1f} deg   draft {:.3f} m\n", offset.distance_m,
             offset.bearing_deg, frame.buoyDraft_m);
  if (frame.spar)  // the draft is then the axis's wet length
    fmt::print("  spar: tilt {:.2f} deg leaning towards {:.0f} deg, deck freeboard {:.2f} m, light {:.2f} m above the "
               "water{}\n",
               frame.spar->tilt_deg, frame.spar->heelDirection_deg, frame.spar->freeboard_m, frame.spar->lightHeight_m,
               frame.spar->lightVisible ? "" : " (its beam misses the horizon)");
}

void printRunSummary(const SceneDef& scene, const nlohmann::json& summary, const std::filesystem::path& outputDir) {
  const auto& run = summary["run"];
  fmt::print("run '{}': {} at t = {:.2f} s, {} steps ({} rejected, {})\n", scene.name,
             run["status"].get<std::string>(), run["end_time_s"].get<double>(), run["accepted_steps"].get<long>(),
             run["rejected_steps"].get<long>(), run["integrator"].get<std::string>());
  printSimulationSpeed(run["wall_time_s"].get<double>(), run["real_time_factor"].get<double>());
  // Why a run stopped goes to stderr too, where pipelines and logs look for it.
  const std::string status = run["status"].get<std::string>();
  if (status == toString(RunStatus::Failed))
    fmt::print(stderr, "buoysim: error: the run failed: {}\n", run["failure"].get<std::string>());
  if (status == toString(RunStatus::Interrupted))
    fmt::print(stderr, "buoysim: interrupted at t = {:.2f} s; the outputs so far are complete and the summary says "
               "'interrupted'\n", run["end_time_s"].get<double>());
  const auto& window = summary["analysis_window_s"];
  const auto& top = summary["top_tension"];
  if (top["samples"].get<long>() > 0) {
    fmt::print("  top tension over t = {:g}-{:g} s ({} samples):\n", window[0].get<double>(),
               window[1].get<double>(), top["samples"].get<long>());
    fmt::print("              mean        max        min        std\n");
    fmt::print("    N   {:10.1f} {:10.1f} {:10.1f} {:10.2f}\n", top["mean_N"].get<double>(), top["max_N"].get<double>(),
               top["min_N"].get<double>(), top["std_N"].get<double>());
    fmt::print("    lbf {:10.1f} {:10.1f} {:10.1f} {:10.2f}\n", top["mean_lbf"].get<double>(),
               top["max_lbf"].get<double>(), top["min_lbf"].get<double>(), top["std_lbf"].get<double>());
    if (top.contains("max_at_steps_N"))  // between the samples (summary.json's peaks at the steps)
      fmt::print("    at the integrator's steps: max {:.1f} N (t = {:.2f} s), min {:.1f} N (t = {:.2f} s)\n",
                 top["max_at_steps_N"].get<double>(), top["max_at_steps_time_s"].get<double>(),
                 top["min_at_steps_N"].get<double>(), top["min_at_steps_time_s"].get<double>());
    if (const auto& fairlead = summary["fairlead_force"]; fairlead.is_object()) {
      const auto& size = fairlead["magnitude"];
      fmt::print("  fairlead load |F| N {:6.1f} {:10.1f} {:10.1f} {:10.2f}\n", size["mean_N"].get<double>(),
                 size["max_N"].get<double>(), size["min_N"].get<double>(), size["std_N"].get<double>());
      printCycleMaxima(fairlead);
    }
  } else {
    fmt::print("  no samples in the analysis window (t >= {:.0f} s)\n", window[0].get<double>());
  }
  const bool anyBreakingStrength = std::any_of(scene.model.line.segments.begin(), scene.model.line.segments.end(),
                                               [](const SegmentDef& s) { return s.law == TensionLaw::Synthetic; });
  if (anyBreakingStrength)
    fmt::print("  max utilisation T/B_s = {:.3f}\n", summary["max_utilisation"].get<double>());
  else  // a run checks only synthetic rope against B_s; chain and wire are the assessment's (buoysim assess)
    fmt::print("  max utilisation T/B_s: none (no synthetic segment: a run checks only synthetic rope against its "
               "breaking strength)\n");
  if (summary.contains("sinker")) printSinkerRun(summary["sinker"]);
  if (summary.contains("spar")) printSparRun(summary["spar"]);
  for (const auto& warning : summary["warnings"]) fmt::print("  WARNING: {}\n", warning.get<std::string>());
  fmt::print("wrote {}/timeseries.csv, nodes.csv, summary.json\n", outputDir.string());
}

void printInMemorySimulation(const SimulationResult& run) {
  fmt::print("simulated in memory for the video to t = {:.2f} s, {} steps ({} rejected)\n", run.endTime_s,
             run.integrator.acceptedSteps, run.integrator.rejectedSteps);
  printSimulationSpeed(run.wallTime_s, run.wallTime_s > 0.0 ? run.endTime_s / run.wallTime_s : 0.0);
}

void printVideoSummary(const SceneDef& scene, const RecorderOutputs& outputs, const study::Painter& painter,
                       const RecordingSummary& summary) {
  const std::string layout =
      scene.video.layout == VideoLayout::Report
          ? fmt::format(", report layout: 3-D view {}x{} + panels", painter.view->width(), painter.view->height())
          : std::string();
  fmt::print("rendered {} frames ({}x{}{}, {}x MSAA, {:g} fps = {:.1f} s of video)\n", summary.frames,
             painter.painter->width(), painter.painter->height(), layout, painter.view->samples(), scene.video.fps,
             summary.frames / scene.video.fps);
  fmt::print("  drawing and encoding: {:.1f} s, {:.1f} frames/s\n", summary.renderTime_s, summary.framesPerSecond());
  printColourScale(painter.colourScale);
  if (summary.interrupted) fmt::print("  interrupted: the video stops early but is complete and playable\n");
  if (!outputs.mp4.empty()) fmt::print("wrote {}\n", outputs.mp4.string());
  if (!outputs.pngDirectory.empty()) fmt::print("wrote {}/frame_*.png\n", outputs.pngDirectory.string());
}

}  // namespace buoysim::app
