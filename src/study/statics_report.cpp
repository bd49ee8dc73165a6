#include "study/statics_report.hpp"

#include <cmath>
#include <fmt/core.h>

#include "analysis/statistics.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "study/run_recorder.hpp"

namespace buoysim::study {

void writeStaticsProfile(const Model& model, const StaticsResult& statics, const std::filesystem::path& path) {
  CsvWriter csv(path, {{"node", "-"}, {"arc", "m"}, {"x", "m"}, {"y", "m"}, {"z_down", "m"}, {"tension", "N"}, {"strain", "-"}});
  const Frame& frame = statics.frame;
  const int n = model.elementCount();
  for (int i = 0; i <= n; ++i) {
    const int element = i < n ? i : n - 1;
    const double row[] = {static_cast<double>(i), model.nodeArc_m[i], frame.nodeX_m[i], frame.nodeY_m[i], frame.nodeZ_m[i],
                          frame.elementTension_N[element], frame.elementStrain[element]};
    csv.writeRow(row);
  }
  csv.commit();
}

void writeStaticsOutputs(const SceneDef& scene, const std::string& scenePath, const Model& model,
                         const StaticsResult& statics, const std::filesystem::path& outputDir) {
  writeStaticsProfile(model, statics, outputDir / "statics_profile.csv");
  nlohmann::json json = {{"scene", scene.name}, {"scene_file", scenePath},
                         {"convention", "X horizontal (+ with the current), Z positive down from the mean surface"},
                         {"statics", staticsJson(model, statics)}};
  writeFileAtomically(outputDir / "statics.json", json.dump(2) + "\n");
}

std::string residualText(double residual_N) {
  // A diverged solve leaves NaN or infinity, which a report should say in words.
  return std::isfinite(residual_N) ? fmt::format("{:.2e} N", residual_N) : std::string("not finite");
}

}  // namespace buoysim::study
