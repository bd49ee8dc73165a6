#include "runs/moordyn_run.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <regex>
#include <string>

#include "runs/run_file_error.hpp"
#include "runs/text_table.hpp"

namespace buoysim {

namespace {

bool fixedPoint(const MoorDynPoint& point) { return point.attachment == "Fixed" || point.attachment == "fixed" ||
                                                    point.attachment == "Anchor" || point.attachment == "anchor"; }

// The line's ID from the file name <base>_Line<ID>.out.
int lineIdOf(const std::filesystem::path& lineOutputFile) {
  static const std::regex pattern(R"(.*_Line([0-9]+)\.out)");
  std::smatch match;
  const std::string name = lineOutputFile.filename().string();
  if (!std::regex_match(name, match, pattern))
    throw RunFileError(lineOutputFile.string(), 0, 0,
                       "expected a MoorDyn line output file named <base>_Line<ID>.out (e.g. line_sample_Line1.out)");
  return std::stoi(match[1].str());
}

// Where each wanted column is in the header line, or nullopt.
struct Columns {
  std::vector<int> position;  // 3 (N + 1): x, y, z of node 0, then node 1, ...
  std::vector<int> tension;   // N, or empty
  std::vector<int> strain;    // N, or empty
  std::size_t count = 0;
};

Columns columnsOf(const TextTable& table, int segments) {
  const std::vector<TextField> names = table.fields(1, FieldSeparator::Blanks);
  if (names.empty() || names.front().text != "Time")
    table.fail(1, names.empty() ? 1 : names.front().column,
               "expected the column names of a MoorDyn line output, starting with 'Time'");
  const auto indexOf = [&](const std::string& name) -> std::optional<int> {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].text == name) return static_cast<int>(i);
    return std::nullopt;
  };
  Columns columns;
  columns.count = names.size();
  for (int node = 0; node <= segments; ++node) {
    for (const char axis : {'x', 'y', 'z'}) {
      const std::string name = "Node" + std::to_string(node) + "p" + axis;
      const auto index = indexOf(name);
      if (!index)
        table.fail(1, 1, "expected a column " + name + " (the line was written without node positions, flag p, or has " +
                             "another number of segments than the input's " + std::to_string(segments) + ")");
      columns.position.push_back(*index);
    }
  }
  for (const auto& [suffix, target] : {std::pair{"Te", &columns.tension}, std::pair{"St", &columns.strain}}) {
    for (int segment = 1; segment <= segments; ++segment) {
      const auto index = indexOf("Seg" + std::to_string(segment) + suffix);
      if (!index) {
        target->clear();
        break;
      }
      target->push_back(*index);
    }
  }
  return columns;
}

}  // namespace

SceneDef sceneOfMoorDynLine(const MoorDynInput& input, const MoorDynLine& line, double duration_s) {
  const MoorDynLineType& type = input.lineType(line.type);
  SceneDef scene;
  scene.name = input.file.stem().string();
  scene.description = "MoorDyn run of " + input.file.string() + ", line " + std::to_string(line.id);
  scene.model.water = {input.depth_m, input.density_kg_m3, input.gravity_m_s2};
  scene.model.waves.type = WaveType::None;
  scene.model.current.speed_m_s = 0.0;
  scene.model.seabed.stiffness_Pa_m = input.seabedStiffness_Pa_m;  // both on the contact area d l
  scene.model.seabed.damping_Pa_s_m = input.seabedDamping_Pa_s_m;
  const std::filesystem::path profile = input.file.parent_path() / "current_profile.txt";
  if (input.steadyCurrents && std::filesystem::exists(profile)) {
    scene.model.current.profile = CurrentProfileType::Table;
    std::vector<CurrentRowDef> rows;
    for (const MoorDynCurrentRow& row : readMoorDynCurrentProfile(profile)) {
      const double depth_m = std::clamp(row.depth_m, 0.0, input.depth_m);
      const double direction_deg = std::atan2(row.uy_m_s, row.ux_m_s) * 180.0 / std::numbers::pi;
      if (!rows.empty() && depth_m <= rows.back().depth_m) continue;
      rows.push_back({depth_m, std::hypot(row.ux_m_s, row.uy_m_s), direction_deg < 0.0 ? direction_deg + 360.0 : direction_deg});
    }
    // The table spans the water column: its end rows held to the surface and the seabed.
    if (rows.front().depth_m > 0.0) rows.insert(rows.begin(), {0.0, rows.front().speed_m_s, rows.front().direction_deg});
    if (rows.back().depth_m < input.depth_m) rows.push_back({input.depth_m, rows.back().speed_m_s, rows.back().direction_deg});
    if (rows.size() < 2) rows.push_back({input.depth_m, rows.back().speed_m_s, rows.back().direction_deg});
    scene.model.current.table = rows;
  }
  SegmentDef segment;
  segment.name = type.name;
  segment.law = TensionLaw::Linear;
  segment.length_m = line.length_m;
  segment.diameter_m = type.diameter_m;
  segment.mass_per_length_kg_m = type.massPerLength_kg_m;
  const double displaced_kg_m = input.density_kg_m3 * 0.25 * std::numbers::pi * type.diameter_m * type.diameter_m;
  segment.specific_gravity = type.massPerLength_kg_m / displaced_kg_m;
  segment.axial_stiffness_N = type.axialStiffness_N;
  segment.drag_normal = type.dragNormal;
  segment.added_mass = type.addedMassNormal;
  segment.damping_Ns = type.damping > 0.0 ? type.damping : 0.0;
  segment.damping_acts = DampingActs::Always;  // MoorDyn damps every segment, slack or taut
  scene.model.line.elements = line.segments;
  scene.model.line.segments = {segment};
  scene.model.line.clumps.clear();
  scene.simulation.duration_s = duration_s;
  scene.simulation.analysis_start_s = 0.0;
  scene.video.start_s = 0.0;
  scene.video.duration_s = -1.0;
  scene.video.title = "MoorDyn: " + input.file.filename().string() + ", line " + std::to_string(line.id);
  return scene;
}

ExternalRun readMoorDynRun(const std::filesystem::path& inputFile, const std::filesystem::path& lineOutputFile) {
  const MoorDynInput input = readMoorDynInput(inputFile);
  const int id = lineIdOf(lineOutputFile);
  const MoorDynLine* line = input.line(id);
  if (line == nullptr)
    throw RunFileError(lineOutputFile.string(), 0, 0,
                       "line " + std::to_string(id) + " is not in the LINES of " + inputFile.string());
  const MoorDynPoint& a = input.point(line->attachA);
  const MoorDynPoint& b = input.point(line->attachB);
  if (!fixedPoint(a) && !fixedPoint(b))
    throw RunFileError(inputFile.string(), 0, 0,
                       "line " + std::to_string(id) + " has no end at a Fixed point: buoysim draws a line from its anchor");
  const bool anchorAtA = fixedPoint(a);  // then MoorDyn's node 0 is our node n
  const Vec3 anchor = anchorAtA ? a.position_m : b.position_m;
  const double axialStiffness_N = input.lineType(line->type).axialStiffness_N;
  const double segmentLength_m = line->length_m / line->segments;

  const TextTable table(lineOutputFile);
  if (table.lineCount() < 2) table.fail(table.lineCount(), 1, "expected a line of column names and data rows");
  const int n = line->segments;
  const Columns columns = columnsOf(table, n);
  // Line 2 is the units when WriteUnits is 1 (MoorDyn's default).
  const std::vector<TextField> second = table.fields(2, FieldSeparator::Blanks);
  const int firstRow = !second.empty() && second.front().text == "(s)" ? 3 : 2;

  ExternalRun run;
  run.top = fixedPoint(a) && fixedPoint(b) ? TopKind::Buoy : TopKind::Fairlead;
  run.source = lineOutputFile.string() + " (MoorDyn) with " + inputFile.string();
  std::vector<double> row;
  for (int lineNo = firstRow; lineNo <= table.lineCount(); ++lineNo) {
    const std::vector<TextField> fields = table.fields(lineNo, FieldSeparator::Blanks);
    if (fields.empty()) continue;
    if (fields.size() != columns.count)
      table.fail(lineNo, fields.back().column,
                 "expected " + std::to_string(columns.count) + " columns as the header names, found " +
                     std::to_string(fields.size()) + " (a row cut short?)");
    row.resize(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) row[i] = table.number(lineNo, fields[i]);
    Frame frame;
    frame.time_s = row[0];
    if (!run.frames.empty() && !(frame.time_s > run.frames.back().time_s))
      table.fail(lineNo, fields[0].column, "expected a time after the previous row's " + std::to_string(run.frames.back().time_s) + " s");
    for (int node = 0; node <= n; ++node) {
      const int theirs = anchorAtA ? n - node : node;
      frame.nodeX_m.push_back(row[static_cast<std::size_t>(columns.position[3 * theirs])] - anchor.x());
      frame.nodeY_m.push_back(row[static_cast<std::size_t>(columns.position[3 * theirs + 1])] - anchor.y());
      frame.nodeZ_m.push_back(-row[static_cast<std::size_t>(columns.position[3 * theirs + 2])]);  // z up -> Z down
    }
    for (int element = 0; element < n; ++element) {
      // Our element e joins nodes e and e + 1: MoorDyn's segment n - e (anchor at A) or e + 1.
      const int segment = anchorAtA ? n - element : element + 1;
      const Vec3 from(frame.nodeX_m[element], frame.nodeY_m[element], frame.nodeZ_m[element]);
      const Vec3 to(frame.nodeX_m[element + 1], frame.nodeY_m[element + 1], frame.nodeZ_m[element + 1]);
      const double strain = columns.strain.empty() ? (to - from).norm() / segmentLength_m - 1.0
                                                   : row[static_cast<std::size_t>(columns.strain[segment - 1])];
      frame.elementStrain.push_back(strain);
      frame.elementTension_N.push_back(columns.tension.empty()
                                           ? axialStiffness_N * std::max(strain, 0.0)
                                           : row[static_cast<std::size_t>(columns.tension[segment - 1])]);
    }
    run.frames.push_back(std::move(frame));
  }
  if (run.frames.empty()) table.fail(table.lineCount(), 1, "expected at least one data row");
  run.scene = sceneOfMoorDynLine(input, *line, run.frames.back().time_s);
  return run;
}

}  // namespace buoysim
