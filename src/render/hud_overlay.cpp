#include "render/hud_overlay.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "analysis/round_numbers.hpp"

namespace buoysim {

namespace {

enum Face { kBody = 0, kTitle = 1, kSmall = 2, kBodyBold = 3 };
const Eigen::Vector4f kText(1.0f, 1.0f, 1.0f, 1.0f);
const Eigen::Vector4f kShadow(0.0f, 0.0f, 0.0f, 0.55f);
const Eigen::Vector4f kPanel(0.03f, 0.06f, 0.10f, 0.55f);
constexpr int kBarSegments = 32;

std::vector<FontFaceSpec> faces(const std::filesystem::path& directory, float unit_px) {
  return {{directory / "DejaVuSans.ttf", 19.0f * unit_px},
          {directory / "DejaVuSans-Bold.ttf", 27.0f * unit_px},
          {directory / "DejaVuSans.ttf", 15.0f * unit_px},
          {directory / "DejaVuSans-Bold.ttf", 19.0f * unit_px}};
}

// Decimals that tell ticks `step_kN` apart without trailing noise.
int decimalsFor(double step_kN) {
  if (step_kN >= 1.0) return 0;
  return std::min(3, static_cast<int>(std::ceil(-std::log10(step_kN) - 1e-9)));
}

}  // namespace

HudOverlay::HudOverlay(int width_px, int height_px, const TensionScale& scale,
                       const std::filesystem::path& fontDirectory)
    : width_px_(width_px),
      height_px_(height_px),
      unit_px_(static_cast<float>(height_px) / 720.0f),
      scale_(scale),
      font_(faces(fontDirectory, unit_px_)) {
  const auto w = static_cast<float>(width_px), h = static_cast<float>(height_px);
  const float barWidth = 18.0f * unit_px_;
  const float x1 = w - 62.0f * unit_px_;
  colourBar_ = {x1 - barWidth, 0.30f * h, x1, 0.84f * h};
}

float HudOverlay::textWithShadow(int face, float x_px, float baseline_px, const std::string& text,
                                 OverlayBatch& batch) const {
  const float offset = std::max(1.0f, 1.2f * unit_px_);
  font_.appendText(face, x_px + offset, baseline_px + offset, text, kShadow, batch);
  return font_.appendText(face, x_px, baseline_px, text, kText, batch);
}

void HudOverlay::build(const HudReadings& readings, OverlayBatch& batch) const {
  batch.clear();
  const float u = unit_px_;
  const float margin = 18.0f * u, pad = 12.0f * u;

  // Title and sea state, top left.
  const std::string waves =
      readings.waveHeight_m > 0.0
          ? fmt::format("{} {:.2f} m   {} {:.1f} s   towards {:.0f}\u00b0", readings.irregularSea ? "Hs" : "H",
                        readings.waveHeight_m, readings.irregularSea ? "Tp" : "T", readings.wavePeriod_s,
                        readings.waveDirection_deg)
          : std::string("no waves");
  const std::string current = readings.current_m_s > 0.0 ? fmt::format("current {:.2f} m/s towards {:.0f}\u00b0",
                                                                        readings.current_m_s, readings.currentDirection_deg)
                                                          : std::string("no current");
  const std::string seaState = waves + "     " + current;
  // The wind, when it blows, on a line of its own (the sea state's would not fit a report
  // layout's narrower view).
  const std::string wind = readings.wind_m_s > 0.0
                               ? fmt::format("wind {:.1f} m/s{} towards {:.0f}\u00b0", readings.wind_m_s,
                                             readings.windHeight_m > 0.0
                                                 ? fmt::format(" at {:g} m", readings.windHeight_m)
                                                 : std::string(),
                                             readings.windDirection_deg)
                               : std::string();
  const float leftWidth = std::max({font_.measure_px(kTitle, readings.title), font_.measure_px(kBody, seaState),
                                    font_.measure_px(kBody, wind)});
  const float titleBaseline = margin + pad + font_.ascent_px(kTitle);
  const float stateBaseline = titleBaseline + font_.lineHeight_px(kBody) + 6.0f * u;
  const float windBaseline = stateBaseline + (wind.empty() ? 0.0f : font_.lineHeight_px(kBody) + 4.0f * u);
  const float leftRight = margin + leftWidth + 2.0f * pad;
  const float leftBottom = windBaseline + pad + 5.0f * u;
  batch.addRectangle({margin, margin}, {leftRight, leftBottom}, kPanel);
  textWithShadow(kTitle, margin + pad, titleBaseline, readings.title, batch);
  textWithShadow(kBody, margin + pad, stateBaseline, seaState, batch);
  if (!wind.empty()) textWithShadow(kBody, margin + pad, windBaseline, wind, batch);

  // Time and top tension, top right.
  const std::string time = fmt::format("t = {:.1f} s", readings.time_s);
  const std::string tension = fmt::format("top tension {:.3f} kN", readings.topTension_N / 1000.0) +
                              (readings.tilt_deg ? fmt::format("   tilt {:.1f}\u00b0", *readings.tilt_deg) : "");
  const float rightWidth = std::max(font_.measure_px(kBodyBold, time), font_.measure_px(kBody, tension));
  const auto w = static_cast<float>(width_px_);
  const float rightX = w - margin - pad - rightWidth;
  // In a narrow view (the report layout's) the two boxes would overlap: this one then
  // goes below the title's.
  const float rightTop = rightX - pad < leftRight + 0.5f * margin ? leftBottom + 0.5f * margin : margin;
  const float timeBaseline = rightTop + pad + font_.ascent_px(kBodyBold);
  const float tensionBaseline = timeBaseline + font_.lineHeight_px(kBody) + 4.0f * u;
  batch.addRectangle({rightX - pad, rightTop}, {w - margin, tensionBaseline + pad + 5.0f * u}, kPanel);
  textWithShadow(kBodyBold, rightX, timeBaseline, time, batch);
  textWithShadow(kBody, rightX, tensionBaseline, tension, batch);

  // Colour bar: gradient, frame, ticks in kN and a label.
  const PixelRect& bar = colourBar_;
  const std::vector<double> ticks = scale_.ticks_N(5);
  const float labelX = bar.x1 + 6.0f * u;
  batch.addRectangle({bar.x0 - pad, bar.y0 - 2.0f * pad - font_.lineHeight_px(kSmall)}, {w - 6.0f * u, bar.y1 + pad},
                     kPanel);
  const Eigen::Vector4f frameColour(0.9f, 0.9f, 0.9f, 0.9f);
  batch.addRectangle({bar.x0 - 1.5f * u, bar.y0 - 1.5f * u}, {bar.x1 + 1.5f * u, bar.y1 + 1.5f * u}, frameColour);
  for (int s = 0; s < kBarSegments; ++s) {
    const double lowFraction = static_cast<double>(s) / kBarSegments, highFraction = (s + 1.0) / kBarSegments;
    const Eigen::Vector3f low = viridis(lowFraction), high = viridis(highFraction);
    const Eigen::Vector4f low4(low.x(), low.y(), low.z(), 1.0f), high4(high.x(), high.y(), high.z(), 1.0f);
    const float yHigh = bar.y1 - static_cast<float>(highFraction) * (bar.y1 - bar.y0);
    const float yLow = bar.y1 - static_cast<float>(lowFraction) * (bar.y1 - bar.y0);
    batch.addRectangle({bar.x0, yHigh}, {bar.x1, yLow}, high4, high4, low4, low4);
  }
  const double step_kN = ticks.size() > 1 ? (ticks[1] - ticks[0]) / 1000.0 : 1.0;
  const int decimals = decimalsFor(step_kN);
  for (const double tick_N : ticks) {
    const float y = bar.y1 - static_cast<float>(scale_.normalised(tick_N)) * (bar.y1 - bar.y0);
    batch.addRectangle({bar.x1, y - 0.75f * u}, {bar.x1 + 4.0f * u, y + 0.75f * u}, frameColour);
    textWithShadow(kSmall, labelX, y + 0.36f * font_.ascent_px(kSmall), fmt::format("{:.{}f}", tick_N / 1000.0, decimals),
                   batch);
  }
  textWithShadow(kSmall, bar.x0 - 4.0f * u, bar.y0 - pad, "T [kN]", batch);
  if (readings.metresPerPixel > 0.0) buildScaleBar(readings, batch);
}

void HudOverlay::buildScaleBar(const HudReadings& readings, OverlayBatch& batch) const {
  const double metresPerPixel = readings.metresPerPixel;
  // The round length (1, 2 or 5 x 10^k m) closest below ~140 pixels of a 720-line picture.
  const double wanted_m = 140.0 * unit_px_ * metresPerPixel;
  const double length_m = roundNumberAtMost(wanted_m);
  const float u = unit_px_;
  const auto length_px = static_cast<float>(length_m / metresPerPixel);
  const float x0 = 30.0f * u, y = static_cast<float>(height_px_) - 26.0f * u;
  const Eigen::Vector4f white(1.0f, 1.0f, 1.0f, 0.95f);
  std::string label = fmt::format("{:g} m{}", length_m, readings.northUp ? "    north \u2191" : "");
  if (!readings.planLegend.empty()) label += "    " + readings.planLegend;
  const float labelX = x0 + length_px + 8.0f * u;
  batch.addRectangle({x0 - 12.0f * u, y - 19.0f * u}, {labelX + font_.measure_px(kSmall, label) + 12.0f * u, y + 14.0f * u},
                     kPanel);
  batch.addRectangle({x0, y}, {x0 + length_px, y + 3.0f * u}, white);
  for (const float x : {x0, x0 + length_px}) batch.addRectangle({x, y - 7.0f * u}, {x + 2.0f * u, y + 3.0f * u}, white);
  textWithShadow(kSmall, labelX, y + 4.0f * u, label, batch);
}

}  // namespace buoysim
