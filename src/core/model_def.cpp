// Validation of the defs: everything a Model needs to be built and a run to make sense,
// checked once, before any physics runs. Each issue names the YAML key path it concerns
// so the scene loader can point at the offending line of the file.
#include "model_def.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "ocean.hpp"
#include "top_motion.hpp"
#include "wave_components.hpp"

namespace buoysim {

namespace {

// A line needs at least one element per piece; beyond this the run would take days
// and the output gigabytes, so such a number is taken as a typing error.
constexpr int kMaxElements = 2000;
constexpr double kMaxScope = 100.0;  // line length / water depth

// Shortest text that reads back as the same double ("80", "0.036", "1e+05").
std::string number(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

// A derived quantity to four significant digits: enough to act on, short to read.
std::string approx(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value,
                                    std::chars_format::general, 4);
  return std::string(text.data(), result.ptr);
}

class IssueList {
 public:
  void add(std::string keyPath, std::string message, std::vector<std::string> dependsOn = {}) {
    issues_.push_back({std::move(keyPath), std::move(message), std::move(dependsOn)});
  }

  bool finite(const std::string& keyPath, double value) {
    if (std::isfinite(value)) return true;
    add(keyPath, "expected a finite number, found " + number(value));
    return false;
  }

  // Lengths, masses, densities, periods and the like: a zero would divide or vanish.
  bool positive(const std::string& keyPath, double value) {
    if (!finite(keyPath, value)) return false;
    if (value > 0.0) return true;
    add(keyPath, "expected a value > 0, found " + number(value));
    return false;
  }

  // Coefficients that may be switched off with 0 (drag, added mass, damping).
  bool nonNegative(const std::string& keyPath, double value) {
    if (!finite(keyPath, value)) return false;
    if (value >= 0.0) return true;
    add(keyPath, "expected a value >= 0, found " + number(value));
    return false;
  }

  size_t size() const { return issues_.size(); }
  std::vector<DefIssue> take() { return std::move(issues_); }

 private:
  std::vector<DefIssue> issues_;
};

// Returns whether depth and gravity are usable by the wave checks.
bool validateWater(const WaterDef& water, IssueList& issues) {
  const bool depthValid = issues.positive("water.depth_m", water.depth_m);
  issues.positive("water.density_kg_m3", water.density_kg_m3);
  const bool gravityValid = issues.positive("water.gravity_m_s2", water.gravity_m_s2);
  return depthValid && gravityValid;
}

// Airy theory describes a wave only below its breaking height. Miche's limit
// H/L < tanh(kh)/7 is the deep-water 1/7 reduced by the depth; a wave above it would
// break, and the linear kinematics would be meaningless.
void validateWaveBreaking(const ModelDef& def, IssueList& issues) {
  const WaveDef& waves = def.waves;
  const WaterDef& water = def.water;
  const double omega_rad_s = 2.0 * std::numbers::pi / waves.period_s;
  const double k_rad_m = solveDispersion(omega_rad_s, water.depth_m, water.gravity_m_s2);
  // Periods so long or short that omega^2 / g under- or overflows have no wavelength.
  if (!(std::isfinite(k_rad_m) && k_rad_m > 0.0)) {
    issues.add("waves.period_s",
               "a period of " + number(waves.period_s) + " s in " + number(water.depth_m) +
                   " m of water gives no finite wavelength (the dispersion relation has no usable solution)",
               {"water.depth_m", "water.gravity_m_s2"});
    return;
  }
  const double wavelength_m = 2.0 * std::numbers::pi / k_rad_m;
  const double limit = std::tanh(k_rad_m * water.depth_m) / 7.0;
  const double steepness = waves.height_m / wavelength_m;
  if (steepness < limit) return;
  issues.add("waves.height_m",
             "a " + number(waves.height_m) + " m wave of period " + number(waves.period_s) +
                 " s in " + number(water.depth_m) + " m of water would break: H/L = " +
                 approx(steepness) + " with wavelength L = " + approx(wavelength_m) +
                 " m, expected H/L < tanh(kh)/7 = " + approx(limit) + " (H < " +
                 approx(limit * wavelength_m) + " m)",
             {"waves.period_s", "water.depth_m", "water.gravity_m_s2"});
}

// Limits beyond which a number is a typing error, not a sea.
constexpr int kMaxComponents = 10000;
constexpr double kMaxSpreading = 1000.0;
constexpr double kMaxPeakEnhancement = 20.0;
constexpr size_t kMinRecordSamples = 8;

bool isIrregular(WaveType type) {
  return type == WaveType::Jonswap || type == WaveType::Spectrum || type == WaveType::Record;
}

// A user spectrum: frequencies >= 0 strictly increasing, densities >= 0, some energy.
void validateSpectrumTable(const SpectrumTableDef& table, IssueList& issues) {
  const std::vector<double>& f = table.frequency_Hz;
  const std::vector<double>& s = table.density_m2_Hz;
  if (f.size() < 2 || f.size() != s.size()) {
    issues.add("waves.file", "a spectrum table needs at least 2 rows of (frequency_Hz, density_m2_Hz), found " +
                                 std::to_string(std::min(f.size(), s.size())));
    return;
  }
  for (size_t r = 0; r < f.size(); ++r) {
    const bool ordered = std::isfinite(f[r]) && f[r] >= 0.0 && (r == 0 || f[r] > f[r - 1]);
    if (!ordered || !(std::isfinite(s[r]) && s[r] >= 0.0)) {
      issues.add("waves.file", "row " + std::to_string(r + 1) + " of the spectrum: expected frequencies >= 0 "
                               "strictly increasing and densities >= 0, found (" + number(f[r]) + ", " + number(s[r]) + ")");
      return;
    }
  }
  if (*std::max_element(s.begin(), s.end()) <= 0.0)
    issues.add("waves.file", "the spectrum table holds no energy (every density is 0)");
}

// A record: enough samples at one constant step, finite, not flat.
void validateRecord(const ElevationRecordDef& record, IssueList& issues) {
  const std::vector<double>& t = record.time_s;
  const std::vector<double>& eta = record.elevation_m;
  if (t.size() < kMinRecordSamples || t.size() != eta.size()) {
    issues.add("waves.file", "an elevation record needs at least " + std::to_string(kMinRecordSamples) +
                                 " samples of (time_s, elevation_m), found " + std::to_string(std::min(t.size(), eta.size())));
    return;
  }
  const double step_s = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(std::isfinite(step_s) && step_s > 0.0)) {
    issues.add("waves.file", "the record's times must increase, found " + number(t.front()) + " to " + number(t.back()));
    return;
  }
  for (size_t r = 0; r < t.size(); ++r) {
    const double expected_s = t.front() + static_cast<double>(r) * step_s;
    if (!(std::abs(t[r] - expected_s) <= 1e-6 * step_s + 1e-9 * std::abs(expected_s)) || !std::isfinite(eta[r])) {
      issues.add("waves.file", "sample " + std::to_string(r + 1) + " of the record: expected time " + approx(expected_s) +
                                   " s (a constant step of " + approx(step_s) + " s) and a finite elevation, found (" +
                                   number(t[r]) + ", " + number(eta[r]) + ")");
      return;
    }
  }
  if (std::all_of(eta.begin(), eta.end(), [&](double value) { return value == eta.front(); }))
    issues.add("waves.file", "the record is flat: a constant elevation has no waves");
}

void validateIrregularSea(const ModelDef& def, bool waterValid, IssueList& issues) {
  const WaveDef& waves = def.waves;
  if (waves.type == WaveType::Jonswap) {
    const bool heightValid = issues.positive("waves.height_m", waves.height_m);
    const bool periodValid = issues.positive("waves.period_s", waves.period_s);
    if (heightValid && periodValid && waterValid) validateWaveBreaking(def, issues);
    if (issues.finite("waves.peak_enhancement", waves.peak_enhancement) &&
        !(waves.peak_enhancement >= 1.0 && waves.peak_enhancement <= kMaxPeakEnhancement))
      issues.add("waves.peak_enhancement", "expected gamma from 1 (Pierson-Moskowitz) to " +
                                               number(kMaxPeakEnhancement) + ", found " + number(waves.peak_enhancement));
  }
  if (waves.type == WaveType::Spectrum) validateSpectrumTable(waves.spectrum, issues);
  if (waves.type == WaveType::Record) validateRecord(waves.record, issues);
  if (issues.finite("waves.spreading", waves.spreading) && !(waves.spreading >= 0.0 && waves.spreading <= kMaxSpreading))
    issues.add("waves.spreading", "expected s from 0 (long-crested) to " + number(kMaxSpreading) + ", found " +
                                      number(waves.spreading));
  if (!(waves.components >= 1 && waves.components <= kMaxComponents))
    issues.add("waves.components", "expected 1 to " + std::to_string(kMaxComponents) + " components, found " +
                                       std::to_string(waves.components));
  if (waves.seed < 0) issues.add("waves.seed", "expected a seed >= 0, found " + std::to_string(waves.seed));
  const bool lowValid = issues.nonNegative("waves.frequency_min_Hz", waves.frequency_min_Hz);
  const bool highValid = issues.nonNegative("waves.frequency_max_Hz", waves.frequency_max_Hz);
  if (lowValid && highValid && waves.frequency_max_Hz > 0.0 && !(waves.frequency_max_Hz > waves.frequency_min_Hz))
    issues.add("waves.frequency_max_Hz", "expected frequency_max_Hz > frequency_min_Hz = " +
                                             number(waves.frequency_min_Hz) + " (0 = automatic), found " +
                                             number(waves.frequency_max_Hz), {"waves.frequency_min_Hz"});
}

// Once the sea's own values are valid: its components must carry energy (a band outside
// the spectrum, or a record filtered to nothing, would leave still water that says it is a sea).
void validateSeaEnergy(const ModelDef& def, IssueList& issues, size_t issuesBefore, size_t issuesNow) {
  if (issuesNow != issuesBefore) return;
  const std::vector<WaveComponent> components = seaComponents(def.waves, def.water);
  if (componentsM0_m2(components) > 0.0) return;
  issues.add(def.waves.frequency_min_Hz > 0.0 || def.waves.frequency_max_Hz > 0.0 ? "waves.frequency_min_Hz" : "waves.type",
             "the sea's components hold no energy: the frequency band [" + number(def.waves.frequency_min_Hz) + ", " +
                 number(def.waves.frequency_max_Hz) + "] Hz (0 = automatic) misses the spectrum",
             {"waves.frequency_max_Hz", "waves.file"});
}

void validateWaves(const ModelDef& def, bool waterValid, IssueList& issues) {
  const WaveDef& waves = def.waves;
  issues.nonNegative("waves.ramp_s", waves.ramp_s);
  if (waves.type == WaveType::None) {
    // Kept for a quick switch back to waves; only required to be numbers.
    issues.finite("waves.height_m", waves.height_m);
    issues.finite("waves.period_s", waves.period_s);
    return;
  }
  if (isIrregular(waves.type)) {
    const size_t before = issues.size();
    validateIrregularSea(def, waterValid, issues);
    if (waterValid) validateSeaEnergy(def, issues, before, issues.size());
    return;
  }
  const bool heightValid = issues.positive("waves.height_m", waves.height_m);
  const bool periodValid = issues.positive("waves.period_s", waves.period_s);
  if (heightValid && periodValid && waterValid) validateWaveBreaking(def, issues);
}

// A tabulated profile: rows at increasing depths inside the water, speeds >= 0.
void validateCurrentTable(const ModelDef& def, bool waterValid, IssueList& issues) {
  const std::vector<CurrentRowDef>& rows = def.current.table;
  if (rows.empty()) {
    issues.add("current.table", "a 'table' current profile needs at least one row (depth_m, speed_m_s, direction_deg)");
    return;
  }
  for (size_t r = 0; r < rows.size(); ++r) {
    const std::string path = "current.table[" + std::to_string(r) + "]";
    issues.nonNegative(path + ".speed_m_s", rows[r].speed_m_s);
    issues.finite(path + ".direction_deg", rows[r].direction_deg);
    if (!issues.finite(path + ".depth_m", rows[r].depth_m)) continue;
    if (waterValid && !(rows[r].depth_m >= 0.0 && rows[r].depth_m <= def.water.depth_m))
      issues.add(path + ".depth_m",
                 "expected a depth between 0 (the mean surface) and water.depth_m = " + number(def.water.depth_m) +
                     " m, found " + number(rows[r].depth_m),
                 {"water.depth_m"});
    if (r > 0 && std::isfinite(rows[r - 1].depth_m) && !(rows[r].depth_m > rows[r - 1].depth_m))
      issues.add(path + ".depth_m",
                 "expected depths increasing down the table: " + number(rows[r].depth_m) + " m follows " +
                     number(rows[r - 1].depth_m) + " m",
                 {"current.table[" + std::to_string(r - 1) + "].depth_m"});
  }
}

void validateCurrent(const ModelDef& def, bool waterValid, IssueList& issues) {
  const CurrentDef& current = def.current;
  switch (current.profile) {
    case CurrentProfileType::Uniform:
      issues.finite("current.speed_m_s", current.speed_m_s);
      issues.finite("current.direction_deg", current.direction_deg);
      break;
    case CurrentProfileType::Power:
      issues.nonNegative("current.speed_m_s", current.speed_m_s);
      issues.finite("current.direction_deg", current.direction_deg);
      issues.positive("current.power_exponent", current.power_exponent);
      break;
    case CurrentProfileType::Table:
      validateCurrentTable(def, waterValid, issues);
      break;
  }
}

void validateBuoy(const BuoyDef& buoy, double density_kg_m3, IssueList& issues) {
  const bool massValid = issues.positive("buoy.mass_kg", buoy.mass_kg);
  const bool diameterValid = issues.positive("buoy.diameter_m", buoy.diameter_m);
  const bool heightValid = issues.positive("buoy.height_m", buoy.height_m);
  issues.nonNegative("buoy.drag_x", buoy.drag_x);
  issues.nonNegative("buoy.drag_z", buoy.drag_z);
  issues.nonNegative("buoy.added_mass_kg", buoy.added_mass_kg);
  issues.nonNegative("buoy.mast_height_m", buoy.mast_height_m);
  if (!(massValid && diameterValid && heightValid && density_kg_m3 > 0.0)) return;
  // The draft is clamped to the cylinder's height (eq. 26): a buoy heavier than the
  // water it displaces fully submerged has no equilibrium at the surface.
  const double displaced_kg =
      density_kg_m3 * std::numbers::pi * buoy.diameter_m * buoy.diameter_m / 4.0 * buoy.height_m;
  if (buoy.mass_kg < displaced_kg) return;
  issues.add("buoy.mass_kg", "a buoy of " + number(buoy.mass_kg) +
                                 " kg sinks: fully submerged it displaces only " +
                                 approx(displaced_kg) + " kg of water (diameter " +
                                 number(buoy.diameter_m) + " m, height " +
                                 number(buoy.height_m) + " m)",
             {"buoy.diameter_m", "buoy.height_m", "water.density_kg_m3"});
}

// Returns whether every length is usable, so that line-wide checks can rely on the sum.
bool validateSegment(const SegmentDef& segment, const std::string& path, IssueList& issues) {
  const bool lengthValid = issues.positive(path + ".length_m", segment.length_m);
  issues.positive(path + ".diameter_m", segment.diameter_m);
  issues.positive(path + ".mass_per_length_kg_m", segment.mass_per_length_kg_m);
  issues.positive(path + ".specific_gravity", segment.specific_gravity);
  issues.nonNegative(path + ".drag_normal", segment.drag_normal);
  issues.nonNegative(path + ".added_mass", segment.added_mass);
  issues.nonNegative(path + ".drag_axial", segment.drag_axial);
  issues.nonNegative(path + ".added_mass_normal", segment.added_mass_normal);
  issues.nonNegative(path + ".added_mass_axial", segment.added_mass_axial);
  issues.nonNegative(path + ".damping_Ns", segment.damping_Ns);
  if (segment.law == TensionLaw::Synthetic) {
    if (!(std::isfinite(segment.breaking_strength_N) && segment.breaking_strength_N > 0.0))
      issues.add(path + ".breaking_strength_N",
                 "a synthetic segment needs a breaking strength > 0, found " +
                     number(segment.breaking_strength_N));
  } else if (!(std::isfinite(segment.axial_stiffness_N) && segment.axial_stiffness_N > 0.0)) {
    issues.add(path + ".axial_stiffness_N",
               "a chain or wire segment needs an axial stiffness EA > 0, found " +
                   number(segment.axial_stiffness_N));
  }
  return lengthValid;
}

// Returns whether the clump's position is usable as a node position.
// lengthPaths: the segments' length keys, which the line's length comes from.
bool validateClump(const ClumpDef& clump, const std::string& path, double lineLength_m,
                   bool lineLengthKnown, const std::vector<std::string>& lengthPaths,
                   IssueList& issues) {
  issues.positive(path + ".mass_kg", clump.mass_kg);
  issues.positive(path + ".specific_gravity", clump.specific_gravity);
  issues.nonNegative(path + ".drag", clump.drag);
  issues.nonNegative(path + ".area_m2", clump.area_m2);
  if (!issues.finite(path + ".at_m", clump.at_m)) return false;
  if (clump.at_m < 0.0) {
    issues.add(path + ".at_m", "expected an arc length from the buoy >= 0, found " +
                                   number(clump.at_m));
    return false;
  }
  if (lineLengthKnown && clump.at_m >= lineLength_m) {
    issues.add(path + ".at_m", "the clump at " + number(clump.at_m) +
                                   " m is beyond the end of the line, which is " +
                                   number(lineLength_m) +
                                   " m long; expected 0 <= at_m < " + number(lineLength_m),
               lengthPaths);
    return false;
  }
  return true;
}

// Nodes must fall on every segment joint and clump (MODEL.md), so each piece between
// them needs at least one element.
int piecesOfLine(const LineDef& line) { return static_cast<int>(lineBreakpoints_m(line).size()) - 1; }

void validateLine(const ModelDef& def, IssueList& issues) {
  const LineDef& line = def.line;
  const bool elementsValid = line.elements >= 1 && line.elements <= kMaxElements;
  if (!elementsValid)
    issues.add("line.elements", "expected between 1 and " + std::to_string(kMaxElements) +
                                    " elements, found " + std::to_string(line.elements));
  if (line.segments.empty()) {
    issues.add("line.segments", "expected at least one segment, found none");
    return;
  }
  bool lengthsValid = true;
  double lineLength_m = 0.0;
  std::vector<std::string> lengthPaths;
  for (size_t s = 0; s < line.segments.size(); ++s) {
    const std::string path = "line.segments[" + std::to_string(s) + "]";
    lengthsValid = validateSegment(line.segments[s], path, issues) && lengthsValid;
    lineLength_m += line.segments[s].length_m;
    lengthPaths.push_back(path + ".length_m");
  }
  bool clumpsValid = true;
  std::vector<std::string> breakPaths = lengthPaths;  // what places the joints and clumps
  for (size_t c = 0; c < line.clumps.size(); ++c) {
    const std::string path = "line.clumps[" + std::to_string(c) + "]";
    clumpsValid = validateClump(line.clumps[c], path, lineLength_m, lengthsValid, lengthPaths,
                                issues) &&
                  clumpsValid;
    breakPaths.push_back(path + ".at_m");
  }
  if (!lengthsValid) return;

  // The buoy's bottom (node 1) can rise no higher than H_b below the surface while the
  // buoy still floats; a shorter line holds it under water. (A prescribed top stretches it.)
  const double reach_m = def.water.depth_m - def.buoy.height_m;
  if (def.top.type == TopType::Buoy && lineLength_m < reach_m) {
    std::vector<std::string> reachPaths = lengthPaths;
    reachPaths.insert(reachPaths.end(), {"water.depth_m", "buoy.height_m"});
    issues.add("line.segments",
               "the line is " + number(lineLength_m) + " m long (unstretched), shorter than " +
                   "water.depth_m - buoy.height_m = " + number(def.water.depth_m) + " - " +
                   number(def.buoy.height_m) + " = " + number(reach_m) +
                   " m: the buoy could not reach the surface",
               std::move(reachPaths));
  }
  // A mooring's scope (line length over depth) is rarely above 10; far beyond it the number
  // is a typing error, and element lengths would overflow the arithmetic.
  if (!(lineLength_m <= kMaxScope * def.water.depth_m)) {
    std::vector<std::string> scopePaths = lengthPaths;
    scopePaths.push_back("water.depth_m");
    issues.add("line.segments",
               "the line is " + number(lineLength_m) + " m long (unstretched) in " + number(def.water.depth_m) +
                   " m of water; expected at most " + number(kMaxScope) + " x water.depth_m = " +
                   number(kMaxScope * def.water.depth_m) + " m",
               std::move(scopePaths));
  }
  if (!(clumpsValid && elementsValid)) return;
  const int pieces = piecesOfLine(line);
  if (line.elements < pieces)
    issues.add("line.elements", "segment joints and clumps divide the line into " +
                                    std::to_string(pieces) + " pieces, each needing an " +
                                    "element; expected at least " + std::to_string(pieces) +
                                    " elements, found " + std::to_string(line.elements),
               std::move(breakPaths));
}

// The top block: what a TopMotion needs (and, for airy_particle, a regular wave).
void validateTop(const ModelDef& def, IssueList& issues) {
  const TopDef& top = def.top;
  if (top.type != TopType::Prescribed) return;
  if (!(std::isfinite(top.ramp_s) && top.ramp_s >= 0.0))
    issues.add("top.ramp_s", fmt::format("expected a ramp time >= 0 (0 = none), found {}", top.ramp_s));
  if (top.motion != TopMotionType::Table) {
    issues.finite("top.mean_x_m", top.mean_x_m);
    issues.finite("top.mean_y_m", top.mean_y_m);
    if (issues.finite("top.mean_z_m", top.mean_z_m) && !(top.mean_z_m < def.water.depth_m))
      issues.add("top.mean_z_m",
                 fmt::format("the top's mean depth {} m is at or below the seabed (water.depth_m = {} m); expected "
                             "Z < {}",
                             top.mean_z_m, def.water.depth_m, def.water.depth_m),
                 {"water.depth_m"});
  }
  if (top.motion == TopMotionType::Sinusoid) {
    const std::array<std::pair<const char*, const AxisSinusoidDef*>, 3> axes{
        {{"top.x", &top.x}, {"top.y", &top.y}, {"top.z", &top.z}}};
    for (const auto& [path, axis] : axes) {
      if (!(std::isfinite(axis->amplitude_m) && axis->amplitude_m >= 0.0))
        issues.add(std::string(path) + ".amplitude_m",
                   fmt::format("expected an amplitude >= 0, found {}", axis->amplitude_m));
      if (!(std::isfinite(axis->period_s) && axis->period_s > 0.0))
        issues.add(std::string(path) + ".period_s", fmt::format("expected a period > 0, found {}", axis->period_s));
      issues.finite(std::string(path) + ".phase_deg", axis->phase_deg);
    }
  } else if (top.motion == TopMotionType::AiryParticle) {
    if (def.waves.type != WaveType::Airy)
      issues.add("top.motion",
                 fmt::format("an 'airy_particle' top follows the particle of a regular wave: expected waves.type "
                             "'airy', found '{}'",
                             toString(def.waves.type)),
                 {"waves.type"});
  } else {
    const TopTableDef& table = top.table;
    const bool withVelocity = !table.velocity_m_s.empty();
    const std::size_t needed = withVelocity ? kMinHermiteRows : kMinAkimaRows;
    // The loader skips this for a file it could not read (it reported that at top.file).
    if (table.time_s.size() < needed || (withVelocity && table.velocity_m_s.size() != table.time_s.size()))
      issues.add("top.file", fmt::format("the motion table has {} rows; expected at least {} ({})",
                                         table.time_s.size(), needed,
                                         withVelocity ? "with velocities" : "without velocities, for the Akima spline"));
  }
}

}  // namespace

std::vector<DefIssue> validateModelDef(const ModelDef& def) {
  IssueList issues;
  const bool waterValid = validateWater(def.water, issues);
  validateWaves(def, waterValid, issues);
  issues.finite("waves.direction_deg", def.waves.direction_deg);
  validateCurrent(def, waterValid, issues);
  issues.positive("seabed.stiffness_N_m", def.seabed.stiffness_N_m);
  issues.nonNegative("seabed.friction", def.seabed.friction);
  issues.positive("seabed.friction_velocity_m_s", def.seabed.friction_velocity_m_s);
  validateBuoy(def.buoy, def.water.density_kg_m3, issues);
  validateLine(def, issues);
  validateTop(def, issues);
  return issues.take();
}

std::vector<DefIssue> validateSimulationDef(const SimulationDef& def) {
  IssueList issues;
  if (issues.positive("simulation.duration_s", def.duration_s)) {
    const std::string duration = number(def.duration_s);
    if (issues.finite("simulation.output_dt_s", def.output_dt_s) &&
        !(def.output_dt_s > 0.0 && def.output_dt_s <= def.duration_s))
      issues.add("simulation.output_dt_s",
                 "expected 0 < output_dt_s <= duration_s = " + duration + ", found " +
                     number(def.output_dt_s),
                 {"simulation.duration_s"});
    if (issues.finite("simulation.analysis_start_s", def.analysis_start_s) &&
        !(def.analysis_start_s >= 0.0 && def.analysis_start_s < def.duration_s))
      issues.add("simulation.analysis_start_s",
                 "expected 0 <= analysis_start_s < duration_s = " + duration + ", found " +
                     number(def.analysis_start_s),
                 {"simulation.duration_s"});
  }
  const IntegratorDef& integrator = def.integrator;
  issues.positive("simulation.integrator.rtol", integrator.rtol);
  issues.positive("simulation.integrator.atol", integrator.atol);
  const bool maxValid = issues.positive("simulation.integrator.max_step_s", integrator.max_step_s);
  const bool minValid = issues.positive("simulation.integrator.min_step_s", integrator.min_step_s);
  if (maxValid && minValid && integrator.min_step_s >= integrator.max_step_s)
    issues.add("simulation.integrator.min_step_s",
               "expected min_step_s < max_step_s = " + number(integrator.max_step_s) +
                   ", found " + number(integrator.min_step_s),
               {"simulation.integrator.max_step_s"});
  return issues.take();
}

const char* toString(TensionLaw law) {
  switch (law) {
    case TensionLaw::Linear: return "linear";
    case TensionLaw::Synthetic: return "synthetic";
  }
  return "unknown";
}

const char* toString(TopType type) {
  switch (type) {
    case TopType::Buoy: return "buoy";
    case TopType::Prescribed: return "prescribed";
  }
  return "unknown";
}

const char* toString(TopMotionType type) {
  switch (type) {
    case TopMotionType::Sinusoid: return "sinusoid";
    case TopMotionType::AiryParticle: return "airy_particle";
    case TopMotionType::Table: return "table";
  }
  return "unknown";
}

const char* toString(DragModel model) {
  switch (model) {
    case DragModel::LoadingFunctions: return "loading_functions";
    case DragModel::Morison: return "morison";
  }
  return "unknown";
}

const char* toString(DampingActs acts) {
  switch (acts) {
    case DampingActs::WhileTaut: return "while_taut";
    case DampingActs::Always: return "always";
  }
  return "unknown";
}

const char* toString(IntegratorMethod method) {
  switch (method) {
    case IntegratorMethod::Dopri5: return "dopri5";
    case IntegratorMethod::CashKarp: return "cashkarp";
    case IntegratorMethod::Bdf2: return "bdf2";
  }
  return "unknown";
}

const char* toString(WaveType type) {
  switch (type) {
    case WaveType::None: return "none";
    case WaveType::Airy: return "airy";
    case WaveType::Jonswap: return "jonswap";
    case WaveType::Spectrum: return "spectrum";
    case WaveType::Record: return "record";
  }
  return "unknown";
}

const char* toString(WaveKinematics rule) {
  switch (rule) {
    case WaveKinematics::Wheeler: return "wheeler";
    case WaveKinematics::Clamp: return "clamp";
  }
  return "unknown";
}

const char* toString(CurrentProfileType type) {
  switch (type) {
    case CurrentProfileType::Uniform: return "uniform";
    case CurrentProfileType::Power: return "power";
    case CurrentProfileType::Table: return "table";
  }
  return "unknown";
}

std::vector<double> lineBreakpoints_m(const LineDef& line) {
  std::vector<double> points{0.0};
  double arc_m = 0.0;
  for (const SegmentDef& segment : line.segments) {
    arc_m += segment.length_m;
    points.push_back(arc_m);
  }
  for (const ClumpDef& clump : line.clumps) points.push_back(clump.at_m);
  std::sort(points.begin(), points.end());
  const double tolerance_m = 1e-9 * arc_m;
  points.erase(std::unique(points.begin(), points.end(),
                           [&](double a, double b) { return std::abs(a - b) <= tolerance_m; }),
               points.end());
  return points;
}

}  // namespace buoysim
