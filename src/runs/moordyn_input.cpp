#include "runs/moordyn_input.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "runs/text_table.hpp"

namespace buoysim {

namespace {

// "----- LINE TYPES -----" -> "LINE TYPES"; nullopt if the line is not a section rule.
std::optional<std::string> sectionTitle(std::string_view line) {
  const std::size_t first = line.find_first_not_of(' ');
  if (first == std::string_view::npos || line.substr(first, 3) != "---") return std::nullopt;
  const std::size_t start = line.find_first_not_of("- ", first);
  if (start == std::string_view::npos) return std::string();
  const std::size_t end = line.find_last_not_of("- ");
  std::string title(line.substr(start, end - start + 1));
  std::transform(title.begin(), title.end(), title.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return title;
}

bool blank(std::string_view line) { return line.find_first_not_of(" \t") == std::string_view::npos; }

struct Section {
  std::string title;
  int ruleLine = 0;  // 1-based
  int endLine = 0;   // one past its last line
};

std::vector<Section> sectionsOf(const TextTable& table) {
  std::vector<Section> sections;
  for (int line = 1; line <= table.lineCount(); ++line) {
    if (const auto title = sectionTitle(table.line(line))) {
      if (!sections.empty()) sections.back().endLine = line;
      sections.push_back({*title, line, table.lineCount() + 1});
    }
  }
  return sections;
}

// The data rows of a table section: after its rule, a line of names and one of units.
std::vector<int> tableRows(const TextTable& table, const Section& section) {
  std::vector<int> rows;
  const int first = section.ruleLine + 3;
  if (first > section.endLine)
    table.fail(section.ruleLine, 1, "the " + section.title + " section needs a line of column names and one of units");
  for (int line = first; line < section.endLine; ++line)
    if (!blank(table.line(line))) rows.push_back(line);
  return rows;
}

std::vector<TextField> fieldsAtLeast(const TextTable& table, int line, std::size_t count, const std::string& what) {
  std::vector<TextField> fields = table.fields(line, FieldSeparator::Blanks);
  if (fields.size() < count)
    table.fail(line, 1, "expected " + std::to_string(count) + " columns (" + what + "), found " +
                            std::to_string(fields.size()));
  return fields;
}

int integer(const TextTable& table, int line, const TextField& field, const std::string& what) {
  const double value = table.number(line, field, what);
  if (value != std::floor(value) || std::abs(value) > 1e9)
    table.fail(line, field.column, "expected " + what + ", found '" + std::string(field.text) + "'");
  return static_cast<int>(value);
}

double positive(const TextTable& table, int line, const TextField& field, const std::string& what) {
  const double value = table.number(line, field, what);
  if (!(value > 0.0)) table.fail(line, field.column, "expected " + what + " > 0, found " + std::string(field.text));
  return value;
}

void readLineTypes(const TextTable& table, const Section& section, MoorDynInput& input) {
  for (const int line : tableRows(table, section)) {
    const auto f = fieldsAtLeast(table, line, 10, "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx");
    MoorDynLineType type;
    type.name = std::string(f[0].text);
    type.diameter_m = positive(table, line, f[1], "a diameter in m");
    type.massPerLength_kg_m = positive(table, line, f[2], "a mass per length in kg/m");
    type.axialStiffness_N = positive(table, line, f[3], "an axial stiffness EA in N");
    type.damping = table.number(line, f[4], "BA in N s, or -zeta");
    type.dragNormal = table.number(line, f[6], "a drag coefficient Cd");
    type.addedMassNormal = table.number(line, f[7], "an added-mass coefficient Ca");
    type.dragAxial = table.number(line, f[8], "an axial drag coefficient CdAx");
    type.addedMassAxial = table.number(line, f[9], "an axial added-mass coefficient CaAx");
    input.lineTypes.push_back(type);
  }
}

void readPoints(const TextTable& table, const Section& section, MoorDynInput& input) {
  for (const int line : tableRows(table, section)) {
    const auto f = fieldsAtLeast(table, line, 5, "ID Attachment X Y Z");
    MoorDynPoint point;
    point.id = integer(table, line, f[0], "a point ID");
    point.attachment = std::string(f[1].text);
    point.position_m = {table.number(line, f[2], "X in m"), table.number(line, f[3], "Y in m"),
                        table.number(line, f[4], "Z in m")};
    input.points.push_back(point);
  }
}

void readLines(const TextTable& table, const Section& section, MoorDynInput& input) {
  for (const int line : tableRows(table, section)) {
    const auto f = fieldsAtLeast(table, line, 6, "ID LineType AttachA AttachB UnstrLen NumSegs");
    MoorDynLine moorDynLine;
    moorDynLine.id = integer(table, line, f[0], "a line ID");
    moorDynLine.type = std::string(f[1].text);
    moorDynLine.attachA = integer(table, line, f[2], "a point ID for AttachA");
    moorDynLine.attachB = integer(table, line, f[3], "a point ID for AttachB");
    moorDynLine.length_m = positive(table, line, f[4], "an unstretched length in m");
    moorDynLine.segments = integer(table, line, f[5], "a number of segments");
    if (moorDynLine.segments < 1) table.fail(line, f[5].column, "expected at least 1 segment");
    const auto known = [&](const std::string& name) {
      return std::any_of(input.lineTypes.begin(), input.lineTypes.end(), [&](const auto& t) { return t.name == name; });
    };
    if (!known(moorDynLine.type)) table.fail(line, f[1].column, "line type '" + moorDynLine.type + "' is not in LINE TYPES");
    for (const auto& [id, field] : {std::pair{moorDynLine.attachA, f[2]}, std::pair{moorDynLine.attachB, f[3]}})
      if (std::none_of(input.points.begin(), input.points.end(), [id](const auto& p) { return p.id == id; }))
        table.fail(line, field.column, "point " + std::to_string(id) + " is not in POINTS");
    input.lines.push_back(moorDynLine);
  }
}

// OPTIONS rows are "value name [description]".
void readOptions(const TextTable& table, const Section& section, MoorDynInput& input) {
  bool depthGiven = false;
  for (int line = section.ruleLine + 1; line < section.endLine; ++line) {
    if (blank(table.line(line))) continue;
    const auto f = fieldsAtLeast(table, line, 2, "value name");
    const std::string_view name = f[1].text;
    if (name == "WtrDpth" || name == "depth") {
      input.depth_m = positive(table, line, f[0], "a water depth in m");
      depthGiven = true;
    } else if (name == "rho" || name == "WtrDnsty") {
      input.density_kg_m3 = positive(table, line, f[0], "a water density in kg/m^3");
    } else if (name == "g" || name == "gravity") {
      input.gravity_m_s2 = positive(table, line, f[0], "gravity in m/s^2");
    } else if (name == "kBot" || name == "kbot") {
      input.seabedStiffness_Pa_m = positive(table, line, f[0], "a seabed stiffness in Pa/m");
    } else if (name == "cBot" || name == "cbot") {
      input.seabedDamping_Pa_s_m = table.number(line, f[0], "a seabed damping in Pa s/m");
      if (input.seabedDamping_Pa_s_m < 0.0) table.fail(line, f[0].column, "expected a seabed damping >= 0 in Pa s/m");
    } else if (name == "Currents") {
      input.steadyCurrents = table.number(line, f[0], "a current mode") != 0.0;
    }
  }
  if (!depthGiven) table.fail(section.ruleLine, 1, "OPTIONS gives no water depth (WtrDpth)");
}

}  // namespace

const MoorDynLineType& MoorDynInput::lineType(const std::string& name) const {
  for (const auto& type : lineTypes)
    if (type.name == name) return type;
  throw std::out_of_range("MoorDyn line type " + name);
}

const MoorDynPoint& MoorDynInput::point(int id) const {
  for (const auto& p : points)
    if (p.id == id) return p;
  throw std::out_of_range("MoorDyn point " + std::to_string(id));
}

const MoorDynLine* MoorDynInput::line(int id) const {
  for (const auto& l : lines)
    if (l.id == id) return &l;
  return nullptr;
}

MoorDynInput readMoorDynInput(const std::filesystem::path& path) {
  const TextTable table(path);
  if (table.lineCount() == 0 || table.line(1).find("MoorDyn") == std::string_view::npos)
    table.fail(1, 1, "expected a MoorDyn input file (its first line names MoorDyn)");
  MoorDynInput input;
  input.file = path;
  const std::vector<Section> sections = sectionsOf(table);
  const auto find = [&](std::string_view title) -> const Section& {
    for (const Section& s : sections)
      if (s.title.find(title) != std::string::npos) return s;
    table.fail(table.lineCount(), 1, "no " + std::string(title) + " section in the MoorDyn input file");
  };
  readLineTypes(table, find("LINE TYPES"), input);
  readPoints(table, find("POINTS"), input);
  readLines(table, find("LINES"), input);
  readOptions(table, find("OPTIONS"), input);
  return input;
}

std::vector<MoorDynCurrentRow> readMoorDynCurrentProfile(const std::filesystem::path& path) {
  const TextTable table(path);
  std::vector<MoorDynCurrentRow> rows;
  for (int line = 4; line <= table.lineCount(); ++line) {
    if (blank(table.line(line))) continue;
    const auto f = fieldsAtLeast(table, line, 2, "z ux [uy [uz]]");
    MoorDynCurrentRow row;
    row.depth_m = -table.number(line, f[0], "z in m");
    row.ux_m_s = table.number(line, f[1], "ux in m/s");
    row.uy_m_s = f.size() > 2 ? table.number(line, f[2], "uy in m/s") : 0.0;
    rows.push_back(row);
  }
  if (rows.empty()) table.fail(table.lineCount(), 1, "expected rows of z ux [uy [uz]] after three header lines");
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.depth_m < b.depth_m; });
  return rows;
}

}  // namespace buoysim
