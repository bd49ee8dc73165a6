#include "scene/top_table_file.hpp"

#include "scene/data_table_file.hpp"

namespace buoysim {

namespace {

const DataTableFormat kPositions{{"time", "x", "y", "z_down"}, {"s", "m", "m", "m"}};
const DataTableFormat kPositionsAndVelocities{{"time", "x", "y", "z_down", "vx", "vy", "vz_down"},
                                              {"s", "m", "m", "m", "m/s", "m/s", "m/s"}};

}  // namespace

void readTopTableFile(SceneDef& scene, const std::string& sceneSource, ReadLog& log) {
  TopDef& top = scene.model.top;
  if (top.type != TopType::Prescribed || top.motion != TopMotionType::Table) return;
  if (log.failedAt("top.file") || log.failedAt("top.type") || log.failedAt("top.motion")) return;
  std::optional<DataFile> file = openDataFile(top.file, sceneSource, "top.file", log);
  if (!file) return;
  std::vector<std::vector<double>> columns;
  readDataTable(*file, {kPositions, kPositionsAndVelocities}, "top.file", log, columns);
  if (columns.empty()) return;
  top.table = {};
  const bool withVelocity = columns.size() == kPositionsAndVelocities.names.size();
  for (size_t row = 0; row < columns[0].size(); ++row) {
    top.table.time_s.push_back(columns[0][row]);
    top.table.position_m.emplace_back(columns[1][row], columns[2][row], columns[3][row]);
    if (withVelocity) top.table.velocity_m_s.emplace_back(columns[4][row], columns[5][row], columns[6][row]);
  }
}

}  // namespace buoysim
