#include "runs/nodes_csv_run.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "core/line/dynamics.hpp"
#include "core/line/kinematics.hpp"
#include "core/model/state.hpp"
#include "runs/text_table.hpp"

namespace buoysim {

namespace {

struct NodesColumns {
  std::vector<std::size_t> position;  // x, y, z_down of node 0, node 1, ...
  std::vector<std::size_t> tension;   // element 0, 1, ... or empty
};

NodesColumns nodesColumnsOf(const TextTable& table, int nodes) {
  const std::vector<TextField> names = table.fields(1, FieldSeparator::Comma);
  if (names.empty() || names.front().text != "time")
    table.fail(1, 1, "expected the header of a buoysim nodes.csv, starting with 'time'");
  const auto indexOf = [&](const std::string& name) -> std::size_t {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].text == name) return i;
    return names.size();
  };
  NodesColumns columns;
  int fileNodes = 0;
  while (indexOf(fmt::format("x_{}", fileNodes)) < names.size()) ++fileNodes;
  if (fileNodes == 0) table.fail(1, 1, "expected a column x_0: the node positions of a buoysim nodes.csv");
  if (fileNodes != nodes)
    table.fail(1, 1, fmt::format("the file has {} nodes (x_0 ... x_{}), the scene's line {} (elements + 1)", fileNodes,
                                 fileNodes - 1, nodes));
  for (int node = 0; node < nodes; ++node) {
    for (const char* axis : {"x", "y", "z_down"}) {
      const std::string name = fmt::format("{}_{}", axis, node);
      const std::size_t index = indexOf(name);
      if (index == names.size()) table.fail(1, 1, "expected a column " + name);
      columns.position.push_back(index);
    }
  }
  for (int element = 0; element + 1 < nodes; ++element) {
    const std::size_t index = indexOf(fmt::format("tension_e{}", element));
    if (index == names.size()) {
      columns.tension.clear();
      break;
    }
    columns.tension.push_back(index);
  }
  return columns;
}

}  // namespace

ExternalRun readNodesCsvRun(const std::filesystem::path& nodesFile, const SceneDef& scene) {
  // nodes.csv holds the line's nodes only: a spar's attitude is not in it, and a replay would
  // draw the spar at a pose it never had.
  if (scene.model.buoy.model == BuoyModelType::Spar && scene.model.top.type == TopType::Buoy)
    throw RunFileError(nodesFile.string(), 1, 1,
                       "a spar buoy's run cannot be replayed from nodes.csv, which holds the line's nodes but not "
                       "the spar's attitude; render the scene itself (buoysim render SCENE)");
  const TextTable table(nodesFile);
  if (table.lineCount() < 1) table.fail(1, 1, "expected the header of a buoysim nodes.csv");
  const int nodes = scene.model.line.elements + 1;
  const NodesColumns columns = nodesColumnsOf(table, nodes);
  const std::size_t width = table.fields(1, FieldSeparator::Comma).size();
  ExternalRun run;
  run.scene = scene;
  run.source = nodesFile.string();
  std::vector<double> row(width);
  // Line 2 is the units.
  for (int lineNo = 3; lineNo <= table.lineCount(); ++lineNo) {
    if (table.line(lineNo).empty()) continue;
    const std::vector<TextField> fields = table.fields(lineNo, FieldSeparator::Comma);
    if (fields.size() != width)
      table.fail(lineNo, fields.back().column,
                 fmt::format("expected {} values as the header has columns, found {}", width, fields.size()));
    for (std::size_t i = 0; i < width; ++i) row[i] = table.number(lineNo, fields[i]);
    Frame frame;
    frame.time_s = row[0];
    if (!run.frames.empty() && !(frame.time_s > run.frames.back().time_s))
      table.fail(lineNo, 1, fmt::format("expected a time after the previous row's {} s", run.frames.back().time_s));
    for (int node = 0; node < nodes; ++node) {
      frame.nodeX_m.push_back(row[columns.position[3 * static_cast<std::size_t>(node)]]);
      frame.nodeY_m.push_back(row[columns.position[3 * static_cast<std::size_t>(node) + 1]]);
      frame.nodeZ_m.push_back(row[columns.position[3 * static_cast<std::size_t>(node) + 2]]);
    }
    for (const std::size_t index : columns.tension) frame.elementTension_N.push_back(row[index]);
    run.frames.push_back(std::move(frame));
  }
  if (run.frames.empty()) table.fail(table.lineCount(), 1, "expected at least one row of node positions");
  if (columns.tension.empty()) {
    replayTensions(Model(scene.model), run.frames);
  }
  return run;
}

void replayTensions(const Model& model, std::vector<Frame>& frames) {
  const int n = model.elementCount();
  Dynamics dynamics(model, model.ocean);
  std::vector<double> y(static_cast<std::size_t>(StateLayout::kPerNode * n));
  std::vector<double> strain(static_cast<std::size_t>(n)), maxStrain;
  const auto position = [&](const Frame& frame, int node) {
    return Vec3(frame.nodeX_m[node], frame.nodeY_m[node], frame.nodeZ_m[node]);
  };
  std::vector<Frame> replayed;
  replayed.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& before = frames[k > 0 ? k - 1 : k];
    const Frame& after = frames[k + 1 < frames.size() ? k + 1 : k];
    const double span_s = after.time_s - before.time_s;
    for (int node = 0; node < n; ++node) {  // node n, the anchor, is not in the state
      StateLayout::setPosition(y, node, position(frames[k], node));
      StateLayout::setVelocity(y, node, span_s > 0.0 ? Vec3((position(after, node) - position(before, node)) / span_s)
                                                     : Vec3(Vec3::Zero()));
    }
    computeStrains(model, frames[k].time_s, y, strain);
    if (maxStrain.empty()) maxStrain = strain;
    for (int e = 0; e < n; ++e) maxStrain[e] = std::max(maxStrain[e], strain[e]);
    replayed.push_back(captureFrame(dynamics, frames[k].time_s, y, maxStrain));
  }
  frames = std::move(replayed);
}

}  // namespace buoysim
