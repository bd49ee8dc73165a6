// Validation of the sea: a regular wave below its breaking height, an irregular sea whose
// spectrum, record and band hold energy, and the current profile.
#include "core/sea/sea_validation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/sea/ocean.hpp"
#include "core/sea/wave_components.hpp"

namespace buoysim {

namespace {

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
    issues.add(fieldRef(waves.period_s),
               "a period of " + number(waves.period_s) + " s in " + number(water.depth_m) +
                   " m of water gives no finite wavelength (the dispersion relation has no usable solution)",
               {fieldRef(water.depth_m), fieldRef(water.gravity_m_s2)});
    return;
  }
  const double wavelength_m = 2.0 * std::numbers::pi / k_rad_m;
  const double limit = std::tanh(k_rad_m * water.depth_m) / 7.0;
  const double steepness = waves.height_m / wavelength_m;
  if (steepness < limit) return;
  issues.add(fieldRef(waves.height_m),
             "a " + number(waves.height_m) + " m wave of period " + number(waves.period_s) +
                 " s in " + number(water.depth_m) + " m of water would break: H/L = " +
                 approx(steepness) + " with wavelength L = " + approx(wavelength_m) +
                 " m, expected H/L < tanh(kh)/7 = " + approx(limit) + " (H < " +
                 approx(limit * wavelength_m) + " m)",
             {fieldRef(waves.period_s), fieldRef(water.depth_m), fieldRef(water.gravity_m_s2)});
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
// The table comes from waves.file, where its issues are reported.
void validateSpectrumTable(const WaveDef& waves, IssueList& issues) {
  const std::vector<double>& f = waves.spectrum.frequency_Hz;
  const std::vector<double>& s = waves.spectrum.density_m2_Hz;
  if (f.size() < 2 || f.size() != s.size()) {
    issues.add(fieldRef(waves.file), "a spectrum table needs at least 2 rows of (frequency_Hz, density_m2_Hz), found " +
                                 std::to_string(std::min(f.size(), s.size())));
    return;
  }
  for (size_t r = 0; r < f.size(); ++r) {
    const bool ordered = std::isfinite(f[r]) && f[r] >= 0.0 && (r == 0 || f[r] > f[r - 1]);
    if (!ordered || !(std::isfinite(s[r]) && s[r] >= 0.0)) {
      issues.add(fieldRef(waves.file), "row " + std::to_string(r + 1) + " of the spectrum: expected frequencies >= 0 "
                               "strictly increasing and densities >= 0, found (" + number(f[r]) + ", " + number(s[r]) + ")");
      return;
    }
  }
  if (*std::max_element(s.begin(), s.end()) <= 0.0)
    issues.add(fieldRef(waves.file), "the spectrum table holds no energy (every density is 0)");
}

// A record: enough samples at one constant step, finite, not flat.
void validateRecord(const WaveDef& waves, IssueList& issues) {
  const std::vector<double>& t = waves.record.time_s;
  const std::vector<double>& eta = waves.record.elevation_m;
  if (t.size() < kMinRecordSamples || t.size() != eta.size()) {
    issues.add(fieldRef(waves.file), "an elevation record needs at least " + std::to_string(kMinRecordSamples) +
                                 " samples of (time_s, elevation_m), found " + std::to_string(std::min(t.size(), eta.size())));
    return;
  }
  const double step_s = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(std::isfinite(step_s) && step_s > 0.0)) {
    issues.add(fieldRef(waves.file), "the record's times must increase, found " + number(t.front()) + " to " + number(t.back()));
    return;
  }
  for (size_t r = 0; r < t.size(); ++r) {
    const double expected_s = t.front() + static_cast<double>(r) * step_s;
    if (!(std::abs(t[r] - expected_s) <= 1e-6 * step_s + 1e-9 * std::abs(expected_s)) || !std::isfinite(eta[r])) {
      issues.add(fieldRef(waves.file), "sample " + std::to_string(r + 1) + " of the record: expected time " + approx(expected_s) +
                                   " s (a constant step of " + approx(step_s) + " s) and a finite elevation, found (" +
                                   number(t[r]) + ", " + number(eta[r]) + ")");
      return;
    }
  }
  if (std::all_of(eta.begin(), eta.end(), [&](double value) { return value == eta.front(); }))
    issues.add(fieldRef(waves.file), "the record is flat: a constant elevation has no waves");
}

void validateIrregularSea(const ModelDef& def, bool waterValid, IssueList& issues) {
  const WaveDef& waves = def.waves;
  if (waves.type == WaveType::Jonswap) {
    const bool heightValid = issues.positive(waves.height_m);
    const bool periodValid = issues.positive(waves.period_s);
    if (heightValid && periodValid && waterValid) validateWaveBreaking(def, issues);
    if (issues.finite(waves.peak_enhancement) &&
        !(waves.peak_enhancement >= 1.0 && waves.peak_enhancement <= kMaxPeakEnhancement))
      issues.add(fieldRef(waves.peak_enhancement), "expected gamma from 1 (Pierson-Moskowitz) to " +
                                               number(kMaxPeakEnhancement) + ", found " + number(waves.peak_enhancement));
  }
  if (waves.type == WaveType::Spectrum) validateSpectrumTable(waves, issues);
  if (waves.type == WaveType::Record) validateRecord(waves, issues);
  if (issues.finite(waves.spreading) && !(waves.spreading >= 0.0 && waves.spreading <= kMaxSpreading))
    issues.add(fieldRef(waves.spreading), "expected s from 0 (long-crested) to " + number(kMaxSpreading) + ", found " +
                                      number(waves.spreading));
  if (!(waves.components >= 1 && waves.components <= kMaxComponents))
    issues.add(fieldRef(waves.components), "expected 1 to " + std::to_string(kMaxComponents) + " components, found " +
                                       std::to_string(waves.components));
  if (waves.seed < 0) issues.add(fieldRef(waves.seed), "expected a seed >= 0, found " + std::to_string(waves.seed));
  const bool lowValid = issues.nonNegative(waves.frequency_min_Hz);
  const bool highValid = issues.nonNegative(waves.frequency_max_Hz);
  if (lowValid && highValid && waves.frequency_max_Hz > 0.0 && !(waves.frequency_max_Hz > waves.frequency_min_Hz))
    issues.add(fieldRef(waves.frequency_max_Hz), "expected frequency_max_Hz > frequency_min_Hz = " +
                                             number(waves.frequency_min_Hz) + " (0 = automatic), found " +
                                             number(waves.frequency_max_Hz), {fieldRef(waves.frequency_min_Hz)});
}

// Once the sea's own values are valid: its components must carry energy (a band outside
// the spectrum, or a record filtered to nothing, would leave still water that says it is a sea).
void validateSeaEnergy(const ModelDef& def, IssueList& issues, size_t issuesBefore, size_t issuesNow) {
  if (issuesNow != issuesBefore) return;
  const std::vector<WaveComponent> components = seaComponents(def.waves, def.water);
  if (componentsM0_m2(components) > 0.0) return;
  const WaveDef& waves = def.waves;
  issues.add(waves.frequency_min_Hz > 0.0 || waves.frequency_max_Hz > 0.0 ? fieldRef(waves.frequency_min_Hz)
                                                                          : fieldRef(waves.type),
             "the sea's components hold no energy: the frequency band [" + number(def.waves.frequency_min_Hz) + ", " +
                 number(def.waves.frequency_max_Hz) + "] Hz (0 = automatic) misses the spectrum",
             {fieldRef(waves.frequency_max_Hz), fieldRef(waves.file)});
}

// A tabulated profile: rows at increasing depths inside the water, speeds >= 0.
void validateCurrentTable(const ModelDef& def, bool waterValid, IssueList& issues) {
  const std::vector<CurrentRowDef>& rows = def.current.table;
  if (rows.empty()) {
    issues.add(fieldRef(def.current.table), "a 'table' current profile needs at least one row (depth_m, speed_m_s, direction_deg)");
    return;
  }
  for (size_t r = 0; r < rows.size(); ++r) {
    issues.nonNegative(rows[r].speed_m_s);
    issues.finite(rows[r].direction_deg);
    if (!issues.finite(rows[r].depth_m)) continue;
    if (waterValid && !(rows[r].depth_m >= 0.0 && rows[r].depth_m <= def.water.depth_m))
      issues.add(fieldRef(rows[r].depth_m),
                 "expected a depth between 0 (the mean surface) and water.depth_m = " + number(def.water.depth_m) +
                     " m, found " + number(rows[r].depth_m),
                 {fieldRef(def.water.depth_m)});
    if (r > 0 && std::isfinite(rows[r - 1].depth_m) && !(rows[r].depth_m > rows[r - 1].depth_m))
      issues.add(fieldRef(rows[r].depth_m),
                 "expected depths increasing down the table: " + number(rows[r].depth_m) + " m follows " +
                     number(rows[r - 1].depth_m) + " m",
                 {fieldRef(rows[r - 1].depth_m)});
  }
}

}  // namespace

void validateWaves(const ModelDef& def, bool waterValid, IssueList& issues) {
  const WaveDef& waves = def.waves;
  issues.nonNegative(waves.ramp_s);
  if (waves.type == WaveType::None) {
    // Kept for a quick switch back to waves; only required to be numbers.
    issues.finite(waves.height_m);
    issues.finite(waves.period_s);
    return;
  }
  if (isIrregular(waves.type)) {
    const size_t before = issues.size();
    validateIrregularSea(def, waterValid, issues);
    if (waterValid) validateSeaEnergy(def, issues, before, issues.size());
    return;
  }
  const bool heightValid = issues.positive(waves.height_m);
  const bool periodValid = issues.positive(waves.period_s);
  if (heightValid && periodValid && waterValid) validateWaveBreaking(def, issues);
}

void validateCurrent(const ModelDef& def, bool waterValid, IssueList& issues) {
  const CurrentDef& current = def.current;
  switch (current.profile) {
    case CurrentProfileType::Uniform:
      issues.finite(current.speed_m_s);
      issues.finite(current.direction_deg);
      break;
    case CurrentProfileType::Power:
      issues.nonNegative(current.speed_m_s);
      issues.finite(current.direction_deg);
      issues.positive(current.power_exponent);
      break;
    case CurrentProfileType::Table:
      validateCurrentTable(def, waterValid, issues);
      break;
  }
}

}  // namespace buoysim
