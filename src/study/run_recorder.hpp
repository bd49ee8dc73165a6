// Records a dynamic run into output/<scene>/: timeseries.csv, nodes.csv and, at the end,
// summary.json, plus the top- and anchor-tension statistics over the analysis window. With a
// sinker, its position, drag distance and bed force in timeseries.csv, and its motion and
// holding in summary.json ("sinker").
// Frames not on the time-series grid (e.g. extra video frames) are ignored. With an empty
// output folder it writes no file and keeps the statistics only (the runs of `fit`).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/run_duration.hpp"
#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "analysis/frame_track.hpp"
#include "analysis/sinker_track.hpp"
#include "analysis/spar_track.hpp"
#include "analysis/statistics.hpp"
#include "analysis/time_cursor.hpp"
#include "io/csv_writer.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::study {

struct TensionWindowStatistics {
  // The samples of the window, analysis_start_s to the end of the run: their top tensions for
  // the up-crossings and the MPM, the buoy's horizontal track for the watch circle.
  FrameTrack samples;
  RunningStatistics top_N;
  RunningStatistics anchor_N;
  RunningStatistics buoyDraft_m;  // s of eq. 26, for constraints on the hull kept dry (`fit`)
  // A prescribed top: the line's load on the fairlead, its size and components (X, Y, Z down),
  // and its size at each of the window's samples (the cycle maxima of a periodic motion).
  RunningStatistics fairleadMagnitude_N;
  std::array<RunningStatistics, 3> fairleadComponent_N;
  std::vector<double> fairleadMagnitudeSeries_N;  // one per sample of `samples`
};

// The top tension's irregular-sea statistics over the window (MODEL.md "Irregular seas"):
// its mean zero-up-crossing period T_z and the Rayleigh most probable maximum of a storm.
struct TensionExtremes {
  int upcrossings = 0;
  double zeroUpcrossingPeriod_s = 0.0;  // 0 below two up-crossings
  double stormDuration_s = 0.0;
  double mostProbableMaximum_N = 0.0;   // mean + sigma sqrt(2 ln(T_s / T_z)); the mean without T_z
};
TensionExtremes tensionExtremes(const TensionWindowStatistics& window, double sampleInterval_s,
                                double stormDuration_s);
// A spar's summary.json "spar": its tilt's statistics in the window (mean, max with time and heel
// direction, std, MPM), the least freeboard, the time awash and the light's hidden share.
nlohmann::json sparJson(const SparMotion& motion);
// Adds zero_upcrossing_period_s, upcrossings, storm_duration_s, mpm_N, mpm_lbf to a statisticsJson.
void addExtremesTo(nlohmann::json& statistics, const TensionExtremes& extremes);

class RunRecorder {
 public:
  RunRecorder(const SceneDef& scene, const std::string& scenePath, const Model& model,
              const std::filesystem::path& outputDir);
  ~RunRecorder();

  // The FrameSink body: writes the frame if it lies on the output grid.
  void record(const Frame& frame);
  // Commits the CSVs and writes summary.json (with the windows --duration moved, and the
  // top-level entries given, e.g. a video's colour scale); returns the summary (also without
  // an output folder, which writes nothing).
  nlohmann::json finish(const StaticsResult& statics, const SimulationResult& run,
                        std::span<const WindowAdjustment> adjustments = {},
                        const nlohmann::json& entries = nlohmann::json::object());

  const TensionWindowStatistics& statistics() const { return window_; }
  TensionExtremes extremes() const;
  double maxUtilisation() const { return maxUtilisation_; }
  const std::filesystem::path& outputDir() const { return outputDir_; }

 private:
  void writeRows(const Frame& frame);  // one row of timeseries.csv and of nodes.csv

  const SceneDef& scene_;
  std::string scenePath_;
  const Model& model_;
  std::filesystem::path outputDir_;
  TimeCursor grid_;  // the time-series grid's times not yet recorded
  std::unique_ptr<CsvWriter> timeseries_;
  std::unique_ptr<CsvWriter> nodes_;
  std::vector<double> row_;
  TensionWindowStatistics window_;
  std::optional<SinkerTrack> sinker_;  // with a sinker: every frame of the grid
  std::optional<SparTrack> spar_;      // with a spar: every frame of the grid
  double maxUtilisation_ = 0.0;    // largest T / B_s of any synthetic element at any sample
  double maxUtilisationTime_s_ = 0.0;
  int maxUtilisationElement_ = -1;
};

// JSON of the static equilibrium (shared by `statics` and the run summary); with a sinker,
// "sinker": sinkerHoldingJson.
nlohmann::json staticsJson(const Model& model, const StaticsResult& statics);
// Whether the bed holds a sinker in the statics: pull_N, capacity_N (mu N), bed_force_N (N), holds.
nlohmann::json sinkerHoldingJson(const SinkerHolding& holding);
// A sinker's run: drag_distance_m (in all, at the last frame), window_drag_distance_m,
// max_displacement_m (horizontal, from its static place, over the run) and its time,
// final_position_m [X, Y, Z down], samples and lifted_fraction of the window (null without a
// window sample). Its holding in the statics is the statics section's (staticsJson).
nlohmann::json sinkerJson(const SinkerMotion& motion);
// The buoy's watch circle over the window: largest distance from the anchor, mean offset
// (distance, bearing) and the radius about the mean position holding 95 % of the samples.
nlohmann::json watchCircleJson(const Model& model, const TensionWindowStatistics& window);
// A prescribed top's fairlead load over the window: magnitude, fx, fy, fz_down (null for a buoy).
// A periodic top motion (analysis/top_motion_period.hpp) adds the largest |F| in each whole
// period of the motion inside the window, which ends at windowEnd_s (where the run ended):
// cycle_period_s, cycle_maxima_N, cycle_maxima_time_s and mean_cycle_maximum_N (null without
// a whole cycle).
nlohmann::json fairleadStatisticsJson(const Model& model, const TensionWindowStatistics& window, double windowEnd_s);
// mean/max/min/std in N and lbf.
nlohmann::json statisticsJson(const RunningStatistics& statistics);


}  // namespace buoysim::study
