#include "app/run_figures.hpp"

#include <fmt/format.h>

#include "plot/range_figure.hpp"
#include "plot/tension_profile_figure.hpp"
#include "plot/timeseries_figure.hpp"

namespace buoysim::app {

namespace {

std::string windowText(const AnalysisWindow& window) {
  return fmt::format("t = {:g}-{:g} s", window.start_s, window.end_s);
}

void append(std::vector<std::filesystem::path>& images, const FigureFiles& files) {
  images.insert(images.end(), files.images.begin(), files.images.end());
}

}  // namespace

std::string runConditions(const SceneDef& scene) {
  const ModelDef& model = scene.model;
  const std::string waves = model.waves.type == WaveType::None || model.waves.height_m <= 0.0
                                ? std::string("no waves")
                                : fmt::format("H = {:g} m, T = {:g} s", model.waves.height_m, model.waves.period_s);
  return fmt::format("{}, U = {:.2f} m/s, {} elements", waves, model.current.speed_m_s, model.line.elements);
}

ProfileSeries meanProfileSeries(std::string label, const Model& model, const RunAnalysis& analysis,
                                bool withEnvelope) {
  ProfileSeries series;
  series.label = std::move(label);
  series.x_m = analysis.meanNodeX_m();
  series.z_down_m = analysis.meanNodeZ_m();
  if (withEnvelope && !analysis.envelope().empty()) series.envelope = analysis.envelope();
  series.clumpNodes = model.clumpNodes();
  return series;
}

std::vector<std::filesystem::path> writeRunFigures(const SceneDef& scene, const Model& model,
                                                   const RunAnalysis& analysis,
                                                   const std::filesystem::path& directory) {
  const std::string conditions = runConditions(scene);
  const AnalysisWindow& window = analysis.window();
  const double waterDepth_m = scene.model.water.depth_m;
  std::vector<std::filesystem::path> images;

  ProfileFamilyFigure profile;
  profile.title = fmt::format("Mean rope profile, {} ({})", conditions, windowText(window));
  profile.waterDepth_m = waterDepth_m;
  profile.series.push_back(meanProfileSeries("Mean profile", model, analysis, true));
  profile.envelopeLabel = window.envelopeStart_s > window.start_s ? "Swept over the last wave period"
                                                                  : "Swept over the analysis window";
  append(images, writeProfileFamilyFigure({directory, "profile", {}}, profile));

  TensionProfileFigure coloured;
  coloured.title = fmt::format("Rope coloured by mean tension, {} ({})", conditions, windowText(window));
  coloured.waterDepth_m = waterDepth_m;
  coloured.x_m = analysis.meanNodeX_m();
  coloured.z_down_m = analysis.meanNodeZ_m();
  coloured.elementTension_N = analysis.elementMeanTension_N();
  coloured.clumpNodes = model.clumpNodes();
  append(images, writeTensionProfileFigure({directory, "tension_profile", {}}, coloured));

  TensionTimeSeriesFigure series;
  series.title = fmt::format("Tension at the buoy and the anchor, {}", conditions);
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
  return images;
}

}  // namespace buoysim::app
