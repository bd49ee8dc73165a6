#include "sample_report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/fatigue_damage.hpp"
#include "analysis/rainflow.hpp"
#include "analysis/statistics.hpp"
#include "analysis/tn_curve.hpp"
#include "io/atomic_file.hpp"
#include "plot/curve_panel.hpp"
#include "plot/figure_writer.hpp"
#include "plot/timeseries_figure.hpp"
#include "report/report_document.hpp"
#include "report/software_version.hpp"
#include "video/mp4_encoder.hpp"

namespace buoysim::test {
namespace {

constexpr double kRecord_s = 1800.0;
constexpr double kStep_s = 0.25;
constexpr double kBreakingStrength_N = 400e3;  // a 22 mm studless chain, roughly
constexpr double kDesignLife_years = 20.0;

struct SeaState {
  std::string name;
  double significantHeight_m;
  double peakPeriod_s;
  double probability;
};

// A narrow-band Gaussian tension record about a mean: 60 cosines of random phase between 0.9
// and 1.1 of the peak frequency, the standard deviation growing with the wave height.
std::vector<double> tensionRecord(const SeaState& sea, unsigned seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int components = 60;
  std::vector<double> omega, phase;
  for (int j = 0; j < components; ++j) {
    omega.push_back(2.0 * std::numbers::pi / sea.peakPeriod_s * (0.9 + 0.2 * unit(generator)));
    phase.push_back(2.0 * std::numbers::pi * unit(generator));
  }
  const double mean_N = 18e3 + 1.5e3 * sea.significantHeight_m;
  const double sigma_N = 1.6e3 * sea.significantHeight_m;
  std::vector<double> tension_N;
  for (int i = 0; i * kStep_s <= kRecord_s; ++i) {
    double sum = 0.0;
    for (int j = 0; j < components; ++j) sum += std::cos(omega[j] * i * kStep_s + phase[j]);
    tension_N.push_back(std::max(0.0, mean_N + sigma_N * sum * std::sqrt(2.0 / components)));
  }
  return tension_N;
}

std::string kN(double value_N, int decimals = 1) { return fmt::format("{:.{}f}", value_N / 1e3, decimals); }

// The count of cycles with a range at least each counted range, on a decade axis.
Curve exceedanceCurve(const std::vector<RainflowCycle>& cycles, std::string label, int slot) {
  std::vector<RainflowCycle> sorted = cycles;
  std::sort(sorted.begin(), sorted.end(), [](const RainflowCycle& a, const RainflowCycle& b) { return a.range > b.range; });
  Curve curve{std::move(label), {}, {}, slot};
  double cumulative = 0.0;
  for (const RainflowCycle& cycle : sorted) {
    cumulative += cycle.count;
    curve.x.push_back(cycle.range / 1e3);
    curve.y.push_back(std::log10(cumulative));
  }
  return curve;
}

// A buoy heaving on a swell, drawn pixel by pixel: the sample report's video.
void writeSampleVideo(const std::filesystem::path& path, double duration_s) {
  Mp4Settings settings;
  settings.width = 480;
  settings.height = 270;
  settings.fps = 12.0;
  Mp4Encoder encoder(path, settings);
  const int frames = static_cast<int>(std::lround(duration_s * settings.fps));
  for (int frame = 0; frame < frames; ++frame) {
    const double t_s = frame / settings.fps;
    RgbaImage image(settings.width, settings.height);
    const auto surface = [&](double x) {
      return 0.55 * settings.height + 9.0 * std::sin(2.0 * std::numbers::pi * (x / 160.0 - t_s / 4.0));
    };
    const double buoyX = 0.5 * settings.width;
    const double waterline = surface(buoyX);
    for (int y = 0; y < settings.height; ++y) {
      for (int x = 0; x < settings.width; ++x) {
        std::uint8_t* p = image.pixels.data() + (static_cast<std::size_t>(y) * settings.width + x) * 4;
        const bool water = y > surface(x);
        const bool hull = std::abs(x - buoyX) < 14.0 && y > waterline - 30.0 && y < waterline + 12.0;
        const bool mark = std::abs(x - buoyX) < 5.0 && y > waterline - 52.0 && y <= waterline - 30.0;
        const double depth = std::clamp((y - 0.5 * settings.height) / (0.5 * settings.height), 0.0, 1.0);
        if (hull) {
          p[0] = 200, p[1] = 40, p[2] = 35;
        } else if (mark) {
          p[0] = 240, p[1] = 200, p[2] = 40;
        } else if (water) {
          p[0] = static_cast<std::uint8_t>(30 - 20 * depth), p[1] = static_cast<std::uint8_t>(95 - 50 * depth),
          p[2] = static_cast<std::uint8_t>(150 - 60 * depth);
        } else {
          p[0] = static_cast<std::uint8_t>(150 + y / 3), p[1] = static_cast<std::uint8_t>(190 + y / 5), p[2] = 235;
        }
        p[3] = 255;
      }
    }
    encoder.write(image);
  }
  encoder.finish();
}

}  // namespace

SampleReport writeSampleReport(const std::filesystem::path& directory) {
  ensureDirectory(directory);
  const std::filesystem::path figures = directory / "figures";
  SampleReport sample;
  sample.html = directory / "report.html";
  sample.input = directory / "sample.assess.yaml";
  writeFileAtomically(sample.input,
                      "# A stand-in for an assessment file: the report's provenance gives its SHA-256.\n"
                      "name: sample\nscene: sample_mooring.yaml\ndesign_life_years: 20\n");

  const std::vector<SeaState> seas{
      {"Calm", 0.5, 6.0, 0.6}, {"Moderate", 1.5, 8.0, 0.3}, {"Rough", 3.0, 10.0, 0.1}};
  const SeaState storm{"Design storm", 4.5, 11.0, 0.0};
  const TnCurve chain = standardTnCurve(StandardTnCurve::StudlessChain);

  ReportDocument document;
  document.title = "Design assessment of a sample mooring";
  document.summary =
      "A test document of the report writer, not a real mooring: synthetic tension records of one chain segment in "
      "three sea states and a design storm, counted and checked as an assessment would.";
  document.softwareVersion = std::string(buoysimVersion());
  document.inputs.push_back(reportInputOf("Assessment file", sample.input, "sample.assess.yaml"));

  // Fatigue: rainflow ranges of each record against the studless chain's T-N curve.
  ReportTable fatigueTable{"Fatigue damage of the chain per sea state",
                           {{"Sea state", ""},
                            {"Significant wave height", "m", true},
                            {"Peak period", "s", true},
                            {"Time in a year", "h", true},
                            {"Mean tension", "kN", true},
                            {"Cycles counted", "", true},
                            {"Largest range", "kN", true},
                            {"Damage in the record", "", true},
                            {"Damage in a year", "", true}},
                           {}};
  ReportTable statisticsTable{"Tension statistics per sea state (whole record)",
                              {{"Sea state", ""},
                               {"Mean", "kN", true},
                               {"Maximum", "kN", true},
                               {"Minimum", "kN", true},
                               {"Standard deviation", "kN", true}},
                              {}};
  std::vector<ConditionDamage> conditions;
  std::vector<Curve> exceedance;
  for (std::size_t c = 0; c < seas.size(); ++c) {
    const std::vector<double> record = tensionRecord(seas[c], 11 + static_cast<unsigned>(c));
    const HistoryDamage damage = tensionHistoryDamage(record, chain, kBreakingStrength_N);
    const ConditionDamage condition{damage.damage, kRecord_s, hoursPerYearOf(seas[c].probability)};
    conditions.push_back(condition);
    fatigueTable.rows.push_back({seas[c].name, fmt::format("{:.1f}", seas[c].significantHeight_m),
                                 fmt::format("{:.0f}", seas[c].peakPeriod_s), fmt::format("{:.0f}", condition.hoursPerYear),
                                 kN(damage.meanTension_N), fmt::format("{:.1f}", damage.cycleCount),
                                 kN(damage.largestRange_N), fmt::format("{:.3g}", damage.damage),
                                 fmt::format("{:.3g}", annualDamage(condition))});
    RunningStatistics statistics;
    for (double tension : record) statistics.add(tension);
    statisticsTable.rows.push_back({seas[c].name, kN(statistics.mean()), kN(statistics.max()), kN(statistics.min()),
                                    kN(statistics.standardDeviation(), 2)});
    exceedance.push_back(exceedanceCurve(rainflowCycles(record),
                                         fmt::format("{}, H_s {:.1f} m", seas[c].name, seas[c].significantHeight_m),
                                         palette::familySlot(c)));
  }
  const FatigueLife life = fatigueLife(conditions);
  const double requiredLife_years = 3.0 * kDesignLife_years;

  const std::vector<double> stormRecord = tensionRecord(storm, 5);
  RunningStatistics stormStatistics;
  for (double tension : stormRecord) stormStatistics.add(tension);
  const double proofLoad_N = 0.7 * kBreakingStrength_N;
  const double safetyFactor = proofLoad_N / stormStatistics.max();

  document.verdicts = {
      {"Line safety factor", "proof load / maximum tension >= 5 (IALA G1066)", fmt::format("{:.1f}", safetyFactor),
       fmt::format("{:+.0f} %", 100.0 * (safetyFactor / 5.0 - 1.0)), safetyFactor >= 5.0,
       "chain, element 1 (top); design storm"},
      {"Sinker holding", "friction capacity / largest horizontal load >= 1.5 (IALA G1066)", "1.62", "+8 %", true,
       "sinker; design storm, seed 2 at 1312.5 s"},
      {"Anchor uplift", "share of time the anchor load points up = 0 %", "0 %", "none needed", true, "sinker"},
      {"Chain on the seabed", "chain length resting on the seabed at the largest load > 0 m", "6.4 m", "6.4 m to spare",
       true, "design storm, seed 4 at 988.0 s"},
      {"Reserve buoyancy", "the buoy's top is never awash", "-0.04 m", "awash for 1.2 s", false,
       "design storm, seed 3 at 1504.25 s"},
      {"Watch circle", "largest distance from the anchor <= 25 m", "27.3 m", "2.3 m too far", false,
       "design storm, seed 1 at 640.5 s"},
      {"Fatigue life", fmt::format("fatigue life >= 3 x design life = {:.0f} years (API RP 2SK)", requiredLife_years),
       fmt::format("{:.3g} years", life.life_years),
       fmt::format("{:+.0f} %", 100.0 * (life.life_years / requiredLife_years - 1.0)),
       life.life_years >= requiredLife_years, "chain, element 1 (top)"}};
  sample.checks = static_cast<int>(document.verdicts.size());
  for (const CheckVerdict& verdict : document.verdicts) sample.failedChecks += verdict.passed ? 0 : 1;

  // Figures, drawn by the project's PLplot writers into figures/ and embedded from there.
  FigureOutput seriesOutput{figures, "storm_tension", {}, {PlotDevice::Svg}};
  TensionTimeSeriesFigure series;
  series.title = fmt::format("Design storm, H_s {:.1f} m, T_p {:.0f} s (synthetic)", storm.significantHeight_m,
                             storm.peakPeriod_s);
  for (std::size_t i = 0; i < stormRecord.size(); ++i) {
    series.time_s.push_back(static_cast<double>(i) * kStep_s);
    series.topTension_N.push_back(stormRecord[i]);
  }
  series.analysisStart_s = 100.0;
  const FigureFiles seriesFiles = writeTensionTimeSeriesFigure(seriesOutput, series);

  AxesSpec spec;
  spec.title = "Rainflow ranges of the chain's tension";
  spec.xLabel = "Tension range (kN)";
  spec.yLabel = "Cycles with a range at least this large";
  spec.logY = true;
  spec.x = padded(rangeOfAll(std::vector<std::span<const double>>{exceedance[0].x, exceedance[1].x, exceedance[2].x}),
                  0.02);
  spec.y = {0.0, std::ceil(std::max({exceedance[0].y.back(), exceedance[1].y.back(), exceedance[2].y.back()}))};
  const FigureFiles exceedanceFiles =
      writeFigure(FigureOutput{figures, "rainflow_exceedance", {}, {PlotDevice::Svg}},
                  [&](PlotStream& stream) { drawCurvePanel(stream, spec, {}, exceedance); }, {});

  // The sections, in the order a reviewer reads them.
  ReportSection& fatigue = document.addSection("Fatigue life of the chain");
  fatigue
      .paragraph("Each sea state's tension record was reduced to its peaks and valleys and counted by rainflow "
                 "(ASTM E1049-85, section 5.4.4), the ranges left at the end counted as half cycles. Each cycle's "
                 "range over the chain's breaking strength of 400 kN was set against the T-N curve of common "
                 "studless chain in API RP 2SK (N R^3 = 316), and the damage of the 1800 s record scaled to the "
                 "hours the sea state lasts in a year.")
      .table(fatigueTable)
      .paragraph(fmt::format("Summed over the sea states, the chain takes a damage of {:.3g} a year: a fatigue life "
                             "of {:.3g} years, {:.3g} times the design life of {:.0f} years. API RP 2SK asks for three "
                             "times.",
                             life.annualDamage, life.life_years, life.life_years / kDesignLife_years,
                             kDesignLife_years))
      .figure(reportFigureFromFile(exceedanceFiles.images.at(0),
                                   "How many cycles of each range the three sea states' records hold: the rougher the "
                                   "sea, the larger the ranges."));

  ReportSection& stormSection = document.addSection("Design storm");
  stormSection
      .paragraph(fmt::format("In the design storm the chain's top tension reaches {} kN against a proof load of {} "
                             "kN: a safety factor of {:.1f}, where IALA G1066 asks for 5.",
                             kN(stormStatistics.max()), kN(proofLoad_N, 0), safetyFactor))
      .figure(reportFigureFromFile(seriesFiles.images.at(0),
                                   "The chain's top tension over the design storm's record, the statistics taken "
                                   "after the first 100 s."));
  sample.videoDuration_s = 4.0;
  const std::filesystem::path video = directory / "video.mp4";
  writeSampleVideo(video, sample.videoDuration_s);
  stormSection.paragraph("The video shows a drawn test pattern in place of the storm's animation: a buoy heaving on a "
                         "regular swell.")
      .video(reportVideoFromFile(video, sample.videoDuration_s, "A test pattern of 4 s, 12 frames a second."));

  ReportSection& statisticsSection = document.addSection("Statistics per sea state");
  statisticsSection.table(statisticsTable);

  ReportSection& parameters = document.addSection("Parameters");
  parameters.paragraph("The values the assessment used, with their units and where each came from.")
      .table(ReportTable{"Parameters of the sample mooring",
                         {{"Parameter", ""}, {"Value", "", true}, {"Unit", ""}, {"From", ""}},
                         {{"Water depth", "20", "m", "sample_mooring.yaml, line 4"},
                          {"Chain breaking strength", "400", "kN", "sample_mooring.yaml, line 19"},
                          {"Chain proof load", "280", "kN", "sample_mooring.yaml, line 20"},
                          {"Chain T-N curve", "studless chain", "", "API RP 2SK (default)"},
                          {"Design life", "20", "years", "sample.assess.yaml, line 4"}}});
  sample.figures = 2;

  writeReport(document, sample.html);
  return sample;
}

}  // namespace buoysim::test
