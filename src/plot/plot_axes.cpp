#include "plot/plot_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace buoysim {
namespace {

constexpr double kDigitWidth_em = 0.64;     // DejaVu Sans digits advance 0.636 em
constexpr double kTickLabelGap_em = 0.6;    // frame to tick labels
constexpr double kAxisLabelGap_em = 0.7;    // tick labels to the axis label
constexpr double kOuterGap_em = 0.5;        // axis label to the edge of its region

// Draws tick marks and labels of the current window with the given options.
void drawBox(PlotStream& stream, const char* xOptions, const TickSpacing& xTicks,
             const char* yOptions, const TickSpacing& yTicks) {
  plstream& pls = stream.pls();
  TickLabelFormat format{xTicks.decimals, yTicks.decimals};
  pls.slabelfunc(writeTickLabel, &format);
  pls.box(xOptions, xTicks.step, xTicks.minorPerMajor, yOptions, yTicks.step,
          yTicks.minorPerMajor);
  pls.slabelfunc(nullptr, nullptr);
}

double em(const PlotStream& stream) { return stream.style().fontHeight_px; }

// A decade axis has a tick at every power of ten (PLplot's own 10^k labels, log minor ticks).
TickSpacing yTicksOf(const AxesSpec& spec, AxisRange y) {
  if (spec.logY) return {1.0, 0, 0};
  return chooseTicks(y.span(), spec.targetTicksY);
}

// A title is moved or made smaller only when it surely runs off the page: its width is
// taken near the average of the figures' titles (0.51 em a character), not above it.
constexpr double kTitleWidthPerChar_em = 0.53;
constexpr double kPageEdge_em = 0.5;  // a title keeps this far from the page's edges

// A title's text height and centre (pixels from the page's left edge): wanted centre, unless
// the title would run off the page; smaller if it is wider than the page.
struct TitlePlacement {
  double height_px = 0.0;
  double centre_px = 0.0;
};
TitlePlacement placeTitle(const FigureStyle& style, std::string_view title,
                          double wantedCentre_px) {
  const double edge_px = kPageEdge_em * style.fontHeight_px;
  const double room_px = style.width_px - 2.0 * edge_px;
  const double height_px = style.fontHeight_px * style.titleScale;
  const double natural_px = textWidth_em(title, kTitleWidthPerChar_em) * height_px;
  TitlePlacement placement;
  placement.height_px = natural_px > room_px ? height_px * room_px / natural_px : height_px;
  const double half_px = 0.5 * std::min(natural_px, room_px);
  placement.centre_px =
      std::clamp(wantedCentre_px, edge_px + half_px, style.width_px - edge_px - half_px);
  return placement;
}

}  // namespace

double textWidth_em(std::string_view utf8, double widthPerCharacter_em) {
  const auto characters =
      std::count_if(utf8.begin(), utf8.end(), [](char c) { return (c & 0xC0) != 0x80; });
  return widthPerCharacter_em * static_cast<double>(characters);
}

AxisRange rangeOf(std::initializer_list<std::span<const double>> series) {
  return rangeOfAll(std::span<const std::span<const double>>(series.begin(), series.size()));
}

namespace {

// A span this small against the values cannot be ticked or drawn.
bool degenerate(double low, double high) {
  return high - low <= 1e-9 * std::max({1.0, std::abs(low), std::abs(high)});
}

AxisRange widenedAround(double value) {
  const double half = std::max(0.5, 0.05 * std::abs(value));
  return {value - half, value + half};
}

}  // namespace

AxisRange rangeOfAll(std::span<const std::span<const double>> series) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const auto& values : series) {
    for (double v : values) {
      if (!std::isfinite(v)) continue;
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (!(low <= high)) return {0.0, 1.0};
  if (degenerate(low, high)) return widenedAround(high);
  return {low, high};
}

AxisRange drawableRange(AxisRange range) {
  if (!std::isfinite(range.min) || !std::isfinite(range.max)) return {0.0, 1.0};
  if (!degenerate(range.low(), range.high())) return range;
  const AxisRange widened = widenedAround(range.high());
  return range.min <= range.max ? widened : reversed(widened);
}

AxisRange includeValue(AxisRange range, double value) {
  if (!std::isfinite(value)) return range;
  if (range.min <= range.max) return {std::min(range.min, value), std::max(range.max, value)};
  return {std::max(range.min, value), std::min(range.max, value)};
}

AxisRange padded(AxisRange range, double fraction) {
  const double pad = fraction * range.span();
  if (range.min <= range.max) return {range.min - pad, range.max + pad};
  return {range.min + pad, range.max - pad};
}

AxisRange reversed(AxisRange range) { return {range.max, range.min}; }

TickSpacing chooseTicks(double span, int targetMajorTicks) {
  const double raw = std::max(span, 1e-12) / std::max(1, targetMajorTicks);
  const double exponent = std::floor(std::log10(raw));
  const double power = std::pow(10.0, exponent);
  const double fraction = raw / power;
  TickSpacing ticks;
  double mantissa = 10.0;
  if (fraction < 1.5) {
    mantissa = 1.0;
  } else if (fraction < 3.5) {
    mantissa = 2.0;
    ticks.minorPerMajor = 4;
  } else if (fraction < 7.5) {
    mantissa = 5.0;
  }
  ticks.step = mantissa * power;
  const int stepExponent = static_cast<int>(exponent) + (mantissa == 10.0 ? 1 : 0);
  ticks.decimals = std::max(0, -stepExponent);
  return ticks;
}

std::string formatTickLabel(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string label(text);
  // "-0" and "-0.0" are zero.
  if (label.front() == '-' && label.find_first_not_of("-0.") == std::string::npos) {
    label.erase(0, 1);
  }
  return label;
}

void writeTickLabel(PLINT axis, PLFLT value, char* label, PLINT length, PLPointer data) {
  const auto* format = static_cast<const TickLabelFormat*>(data);
  const int decimals = axis == PL_X_AXIS ? format->xDecimals : format->yDecimals;
  const std::string text = formatTickLabel(value, decimals);
  std::snprintf(label, static_cast<std::size_t>(length), "%s", text.c_str());
}

double tickLabelWidth_em(AxisRange range, int targetMajorTicks) {
  const TickSpacing ticks = chooseTicks(range.span(), targetMajorTicks);
  std::size_t widest = 1;
  for (double v : {range.low(), range.high()}) {
    const double onTick = std::round(v / ticks.step) * ticks.step;
    widest = std::max(widest, formatTickLabel(onTick, ticks.decimals).size());
  }
  return kDigitWidth_em * static_cast<double>(widest);
}

PageBox insetBox(const FigureStyle& style, PageBox region, double left_px, double right_px,
                 double bottom_px, double top_px) {
  const double w = style.width_px;
  const double h = style.height_px;
  return {region.x0 + left_px / w, region.x1 - right_px / w, region.y0 + bottom_px / h,
          region.y1 - top_px / h};
}

AxesMargins axesMargins(const FigureStyle& style, const AxesSpec& spec) {
  const double e = style.fontHeight_px;
  AxesMargins margins;
  const double yTicks = tickLabelWidth_em(spec.y, spec.targetTicksY);
  margins.left_px = e * (kTickLabelGap_em + yTicks + kAxisLabelGap_em + 1.0 + kOuterGap_em);
  margins.bottom_px = e * (kTickLabelGap_em + 1.0 + kAxisLabelGap_em + 1.0 + kOuterGap_em);
  margins.top_px = spec.title.empty() ? e * 0.8 : e * (style.titleScale + 1.4);
  margins.right_px = e * 1.2;
  return margins;
}

double secondAxisMargin_px(const FigureStyle& style, AxisRange secondY, int targetTicksY) {
  const double e = style.fontHeight_px;
  return e * (kTickLabelGap_em + tickLabelWidth_em(secondY, targetTicksY) + kAxisLabelGap_em +
              1.0 + kOuterGap_em);
}

void beginAxes(PlotStream& stream, const AxesSpec& spec) {
  plstream& pls = stream.pls();
  const AxisRange x = drawableRange(spec.x), y = drawableRange(spec.y);
  pls.vpor(spec.frame.x0, spec.frame.x1, spec.frame.y0, spec.frame.y1);
  pls.wind(x.min, x.max, y.min, y.max);
  pls.col0(colour_slot::kGrid);
  stream.setLineWidth(1.0);
  pls.lsty(1);
  drawBox(stream, "g", chooseTicks(x.span(), spec.targetTicksX), spec.logY ? "gl" : "g", yTicksOf(spec, y));
  pls.col0(colour_slot::kInk);
}

void finishAxes(PlotStream& stream, const AxesSpec& spec) {
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  const AxisRange x = drawableRange(spec.x), y = drawableRange(spec.y);
  pls.vpor(spec.frame.x0, spec.frame.x1, spec.frame.y0, spec.frame.y1);
  pls.wind(x.min, x.max, y.min, y.max);
  pls.lsty(1);
  pls.col0(colour_slot::kInk);
  stream.setLineWidth(style.axisLineWidth);
  pls.smaj(0.0, 0.7);
  pls.smin(0.0, 0.45);
  const TickSpacing yTicks = yTicksOf(spec, y);
  drawBox(stream, "bcnsto", chooseTicks(x.span(), spec.targetTicksX), spec.logY ? "bcnstvl" : "bcnstvo", yTicks);

  const double ch = stream.characterHeight_px();
  const double e = em(stream);
  if (!spec.xLabel.empty()) {
    const double centre_px = e * (kTickLabelGap_em + 1.0 + kAxisLabelGap_em + 0.5);
    pls.mtex("b", centre_px / ch, 0.5, 0.5, plotText(spec.xLabel).c_str());
  }
  if (!spec.yLabel.empty()) {
    const double centre_px = e * (kTickLabelGap_em + tickLabelWidth_em(spec.y, spec.targetTicksY) +
                                  kAxisLabelGap_em + 0.5);
    pls.mtex("l", centre_px / ch, 0.5, 0.5, plotText(spec.yLabel).c_str());
  }
  if (!spec.title.empty()) {
    const double frameWidth_px = (spec.frame.x1 - spec.frame.x0) * style.width_px;
    const TitlePlacement title =
        placeTitle(style, spec.title, 0.5 * (spec.frame.x0 + spec.frame.x1) * style.width_px);
    stream.setTextHeight(title.height_px);
    const double above_px = e * (0.7 + 0.5 * style.titleScale);
    const double along = (title.centre_px - spec.frame.x0 * style.width_px) / frameWidth_px;
    pls.mtex("t", above_px / stream.characterHeight_px(), along, 0.5, plotText(spec.title).c_str());
    stream.setTextHeight(style.fontHeight_px);
  }
}

void drawSecondAxis(PlotStream& stream, const AxesSpec& spec, AxisRange secondY,
                    std::string_view label) {
  plstream& pls = stream.pls();
  const AxisRange x = drawableRange(spec.x), y = drawableRange(spec.y), second = drawableRange(secondY);
  pls.wind(x.min, x.max, second.min, second.max);
  pls.col0(colour_slot::kInk);
  stream.setLineWidth(stream.style().axisLineWidth);
  const TickSpacing yTicks = chooseTicks(second.span(), spec.targetTicksY);
  drawBox(stream, "", chooseTicks(x.span(), spec.targetTicksX), "cmstvo", yTicks);
  const double e = em(stream);
  const double centre_px = e * (kTickLabelGap_em + tickLabelWidth_em(second, spec.targetTicksY) +
                                kAxisLabelGap_em + 0.5);
  pls.mtex("r", centre_px / stream.characterHeight_px(), 0.5, 0.5,
           plotText(label).c_str());
  pls.wind(x.min, x.max, y.min, y.max);
}

void drawPageTitle(PlotStream& stream, std::string_view title, double centreY) {
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  pls.vpor(0.0, 1.0, 0.0, 1.0);
  pls.wind(0.0, 1.0, 0.0, 1.0);
  pls.col0(colour_slot::kInk);
  const TitlePlacement placement = placeTitle(style, title, 0.5 * style.width_px);
  stream.setTextHeight(placement.height_px);
  pls.ptex(0.5, centreY, 1.0, 0.0, 0.5, plotText(title).c_str());
  stream.setTextHeight(style.fontHeight_px);
}

std::string plotText(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (char c : text) {
    escaped += c;
    if (c == '#') escaped += '#';
  }
  return escaped;
}

}  // namespace buoysim
