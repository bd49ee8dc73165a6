#include "plot/report_panels.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"
#include "plot/profile_drawing.hpp"
#include "plot/units.hpp"

namespace buoysim {
namespace {

constexpr double kProfileShare = 0.6;  // of the page, for the profile panel
constexpr int kNowSlot = colour_slot::kFamilyFirst;  // blue
constexpr double kEnvelopeAlpha = 0.28;
constexpr double kInsetShare = 0.42;  // side of the plan inset, of the profile frame's smaller side
constexpr double kInsetGap_em = 0.6;  // between the inset and the frame

struct PanelRegions {
  PageBox profile;
  PageBox trace;
};

PanelRegions regionsOf(PanelArrangement arrangement) {
  if (arrangement == PanelArrangement::Stacked) {
    return {{0.0, 1.0, 1.0 - kProfileShare, 1.0}, {0.0, 1.0, 0.0, 1.0 - kProfileShare}};
  }
  return {{0.0, 0.5, 0.0, 1.0}, {0.5, 1.0, 0.0, 1.0}};
}

void validate(const ReportPanelFrame& frame) {
  if (frame.nodeX_m.size() != frame.nodeZ_down_m.size() || frame.nodeX_m.size() < 2) {
    throw std::invalid_argument("report panels: need >= 2 nodes with one X and one Z each");
  }
  if (frame.traceTime_s.size() != frame.traceTopTension_N.size()) {
    throw std::invalid_argument("report panels: trace times and tensions differ in length");
  }
  if (frame.envelopeSoFar != nullptr) frame.envelopeSoFar->validate();
}

// The points (x, z) of the profile panel's window inside box (page coordinates).
int pointsInside(const AxesSpec& spec, const PageBox& box, std::span<const double> x,
                 std::span<const double> z) {
  const AxisRange wx = drawableRange(spec.x), wz = drawableRange(spec.y);
  const auto pageX = [&](double v) { return spec.frame.x0 + (v - wx.min) / (wx.max - wx.min) * (spec.frame.x1 - spec.frame.x0); };
  const auto pageY = [&](double v) { return spec.frame.y0 + (v - wz.min) / (wz.max - wz.min) * (spec.frame.y1 - spec.frame.y0); };
  int inside = 0;
  for (std::size_t i = 0; i < x.size() && i < z.size(); ++i) {
    const double px = pageX(x[i]), py = pageY(z[i]);
    if (px >= box.x0 && px <= box.x1 && py >= box.y0 && py <= box.y1) ++inside;
  }
  return inside;
}

// The plan inset's square in the profile frame: the bottom-right corner (under a buoyant
// line, which rises above its chord) unless the line or its envelope runs through it
// (a sagging chain), then the top left, under the legend of legendEntries lines.
PageBox planInsetBox(const FigureStyle& style, const AxesSpec& spec, const ReportPanelFrame& frame,
                     std::size_t legendEntries) {
  const double frameWidth_px = (spec.frame.x1 - spec.frame.x0) * style.width_px;
  const double frameHeight_px = (spec.frame.y1 - spec.frame.y0) * style.height_px;
  const double side_px = kInsetShare * std::min(frameWidth_px, frameHeight_px);
  const double w = side_px / style.width_px, h = side_px / style.height_px;
  const double gapX = kInsetGap_em * style.fontHeight_px / style.width_px;
  const double gapY = kInsetGap_em * style.fontHeight_px / style.height_px;
  const double legendHeight = (1.45 * static_cast<double>(legendEntries) + 1.2) * style.fontHeight_px / style.height_px;
  // Above the seabed's band at the bottom of the frame (a few percent of the depth axis).
  const double seabedBand = 0.08 * (spec.frame.y1 - spec.frame.y0);
  const PageBox bottomRight{spec.frame.x1 - gapX - w, spec.frame.x1 - gapX, spec.frame.y0 + seabedBand + gapY,
                            spec.frame.y0 + seabedBand + gapY + h};
  const PageBox topLeft{spec.frame.x0 + gapX, spec.frame.x0 + gapX + w, spec.frame.y1 - legendHeight - gapY - h,
                        spec.frame.y1 - legendHeight - gapY};
  const auto crowding = [&](const PageBox& box) {
    int points = pointsInside(spec, box, frame.nodeX_m, frame.nodeZ_down_m);
    if (frame.envelopeSoFar != nullptr && !frame.envelopeSoFar->empty()) {
      points += pointsInside(spec, box, frame.envelopeSoFar->xMin_m, frame.envelopeSoFar->zMax_down_m);
      points += pointsInside(spec, box, frame.envelopeSoFar->xMax_m, frame.envelopeSoFar->zMin_down_m);
    }
    return points;
  };
  return crowding(topLeft) < crowding(bottomRight) ? topLeft : bottomRight;
}

void drawProfilePanel(PlotStream& stream, const ReportPanelsDef& def, const ReportPanelFrame& frame,
                      const PageBox& region) {
  const FigureStyle& style = stream.style();
  char title[128];
  std::snprintf(title, sizeof title, "%s, t = %.1f s", def.profileTitle.c_str(), frame.time_s);
  ProfileAxesRequest request;
  request.title = title;
  request.xLabel = def.profileXLabel;
  request.waterDepth_m = def.waterDepth_m;
  request.region = region;
  std::vector<std::span<const double>> xs = {frame.nodeX_m};
  std::vector<std::span<const double>> zs = {frame.nodeZ_down_m};
  if (frame.envelopeSoFar != nullptr && !frame.envelopeSoFar->empty()) {
    xs.push_back(frame.envelopeSoFar->xMin_m);
    xs.push_back(frame.envelopeSoFar->xMax_m);
    zs.push_back(frame.envelopeSoFar->zMin_down_m);
    zs.push_back(frame.envelopeSoFar->zMax_down_m);
  }
  request.dataX_m = def.x_m.value_or(rangeOfAll(xs));
  request.dataZ_down_m = rangeOfAll(zs);
  const AxesSpec spec = profileAxes(style, request);

  beginAxes(stream, spec);
  drawSeaAndSeabed(stream, spec, def.waterDepth_m);
  std::vector<LegendEntry> legend = {lineEntry("Now", kNowSlot, style.lineWidth)};
  if (frame.envelopeSoFar != nullptr && !frame.envelopeSoFar->empty() &&
      frame.envelopeSoFar->nodeCount() == frame.nodeX_m.size()) {
    drawEnvelopeBand(stream, spec, *frame.envelopeSoFar, palette::family(0), kEnvelopeAlpha);
    legend.push_back(boxEntry("Envelope so far", colour_slot::kBand));
  }
  drawPolyline(stream, frame.nodeX_m, frame.nodeZ_down_m, kNowSlot, style.lineWidth);
  drawClumpMarkers(stream, frame.nodeX_m, frame.nodeZ_down_m, frame.clumpNodes);
  const double buoyX[] = {frame.nodeX_m.front()};
  const double buoyZ[] = {frame.nodeZ_down_m.front()};
  drawMarkers(stream, buoyX, buoyZ, marker::kCircle, colour_slot::kReference, 1.1);
  legend.push_back(symbolEntry(def.topLabel, colour_slot::kReference, marker::kCircle, 1.1));
  finishAxes(stream, spec);
  drawLegend(stream, spec.frame, legend, LegendPlacement::InsideTopLeft);
  if (frame.plan != nullptr && def.planEast_m && def.planNorth_m) {
    drawPlanInset(stream, planInsetBox(style, spec, frame, legend.size()), *def.planEast_m, *def.planNorth_m,
                  *frame.plan);
  }
}

void drawTracePanel(PlotStream& stream, const ReportPanelsDef& def, const ReportPanelFrame& frame,
                    const PageBox& region) {
  const FigureStyle& style = stream.style();
  std::vector<double> pastTime, pastKN, futureTime, futureKN;
  double now_kN = 0.0;
  bool haveNow = false;
  for (std::size_t i = 0; i < frame.traceTime_s.size(); ++i) {
    const double kN = kilonewtonsFromNewtons(frame.traceTopTension_N[i]);
    if (frame.traceTime_s[i] <= frame.time_s) {
      pastTime.push_back(frame.traceTime_s[i]);
      pastKN.push_back(kN);
      now_kN = kN;
      haveNow = true;
    } else {
      if (futureTime.empty() && !pastTime.empty()) {  // join the two parts
        futureTime.push_back(pastTime.back());
        futureKN.push_back(pastKN.back());
      }
      futureTime.push_back(frame.traceTime_s[i]);
      futureKN.push_back(kN);
    }
  }
  char title[160];
  if (haveNow) {
    std::snprintf(title, sizeof title, "%s: %.2f kN", def.traceTitle.c_str(), now_kN);
  } else {
    std::snprintf(title, sizeof title, "%s", def.traceTitle.c_str());
  }

  AxesSpec spec;
  spec.title = title;
  spec.xLabel = "Time t (s)";
  spec.yLabel = "Tension (kN)";
  spec.x = def.time_s.value_or(includeValue(rangeOf({frame.traceTime_s}), frame.time_s));
  spec.y = def.tension_kN.value_or(padded(rangeOf({pastKN, futureKN}), 0.1));
  spec.targetTicksX = 6;
  spec.targetTicksY = 4;
  const AxesMargins margins = axesMargins(style, spec);
  spec.frame = insetBox(style, region, margins.left_px, margins.right_px, margins.bottom_px,
                        margins.top_px);

  beginAxes(stream, spec);
  drawPolyline(stream, futureTime, futureKN, colour_slot::kMuted, 0.6 * style.lineWidth);
  drawPolyline(stream, pastTime, pastKN, kNowSlot, 0.6 * style.lineWidth);
  drawSegment(stream, frame.time_s, spec.y.low(), frame.time_s, spec.y.high(), colour_slot::kInk,
              style.axisLineWidth);
  if (haveNow) {
    const double x[] = {frame.time_s};
    const double y[] = {now_kN};
    drawMarkers(stream, x, y, marker::kCircle, colour_slot::kReference, 1.0);
  }
  finishAxes(stream, spec);
}

// Copies cairo's premultiplied ARGB32 words into the caller's layout.
void copyPixels(const std::uint8_t* source, int sourceStride, int width, int height,
                std::uint8_t* target, int targetStride, PixelLayout layout) {
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* from = source + static_cast<std::ptrdiff_t>(row) * sourceStride;
    std::uint8_t* to = target + static_cast<std::ptrdiff_t>(row) * targetStride;
    if (layout == PixelLayout::CairoArgb32) {
      std::memcpy(to, from, static_cast<std::size_t>(width) * 4);
      continue;
    }
    for (int x = 0; x < width; ++x) {
      std::uint32_t word;
      std::memcpy(&word, from + 4 * x, 4);  // native-endian 0xAARRGGBB
      const std::uint32_t a = word >> 24;
      std::uint32_t r = (word >> 16) & 0xFFu;
      std::uint32_t g = (word >> 8) & 0xFFu;
      std::uint32_t b = word & 0xFFu;
      if (a != 0 && a != 255) {  // undo premultiplication
        r = std::min<std::uint32_t>(255, (r * 255 + a / 2) / a);
        g = std::min<std::uint32_t>(255, (g * 255 + a / 2) / a);
        b = std::min<std::uint32_t>(255, (b * 255 + a / 2) / a);
      }
      to[4 * x + 0] = static_cast<std::uint8_t>(r);
      to[4 * x + 1] = static_cast<std::uint8_t>(g);
      to[4 * x + 2] = static_cast<std::uint8_t>(b);
      to[4 * x + 3] = static_cast<std::uint8_t>(a);
    }
  }
}

}  // namespace

struct ReportPanels::Impl {
  ReportPanelsDef def;
  cairo_surface_t* surface = nullptr;
  cairo_t* context = nullptr;
  std::unique_ptr<PlotStream> stream;

  ~Impl() {
    stream.reset();  // before the context it draws on
    if (context != nullptr) cairo_destroy(context);
    if (surface != nullptr) cairo_surface_destroy(surface);
  }
};

ReportPanels::ReportPanels(const ReportPanelsDef& def) : impl_(std::make_unique<Impl>()) {
  if (def.width_px < 64 || def.height_px < 64) {
    throw std::invalid_argument("report panels: need at least 64 x 64 pixels");
  }
  impl_->def = def;
  impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, def.width_px, def.height_px);
  if (cairo_surface_status(impl_->surface) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("report panels: cannot create a cairo surface");
  }
  impl_->context = cairo_create(impl_->surface);
  std::lock_guard lock(plplotMutex());
  impl_->stream = PlotStream::openCairo(impl_->context, FigureStyle::scaledTo(def.width_px, def.height_px));
}

ReportPanels::~ReportPanels() {
  std::lock_guard lock(plplotMutex());
  impl_.reset();
}

int ReportPanels::width_px() const { return impl_->def.width_px; }
int ReportPanels::height_px() const { return impl_->def.height_px; }

void ReportPanels::draw(const ReportPanelFrame& frame, std::span<std::uint8_t> pixels,
                        int strideBytes, PixelLayout layout) {
  validate(frame);
  const int width = impl_->def.width_px;
  const int height = impl_->def.height_px;
  const std::size_t needed =
      static_cast<std::size_t>(strideBytes) * static_cast<std::size_t>(height - 1) +
      static_cast<std::size_t>(width) * 4;
  if (strideBytes < 4 * width || pixels.size() < needed) {
    throw std::invalid_argument("report panels: pixel buffer smaller than " +
                                std::to_string(width) + " x " + std::to_string(height) + " x 4");
  }
  {
    std::lock_guard lock(plplotMutex());
    PlotStream& stream = *impl_->stream;
    const PanelRegions regions = regionsOf(impl_->def.arrangement);
    stream.pls().bop();
    drawProfilePanel(stream, impl_->def, frame, regions.profile);
    drawTracePanel(stream, impl_->def, frame, regions.trace);
    stream.pls().eop();
  }
  cairo_surface_flush(impl_->surface);
  copyPixels(cairo_image_surface_get_data(impl_->surface),
             cairo_image_surface_get_stride(impl_->surface), width, height, pixels.data(),
             strideBytes, layout);
}

}  // namespace buoysim
