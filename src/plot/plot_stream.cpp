#include "plot/plot_stream.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace buoysim {
namespace {

// PLplot takes text heights in mm; the cairo drivers hand them to Pango, which renders
// at 96 dots per inch, so one mm of PLplot text height is an em of 96/25.4 pixels.
constexpr double kPangoPixelsPerMm = 96.0 / 25.4;

void selectFontFamilyOnce() {
  // The cairo driver reads the family of its "sans" font from this variable at every
  // plinit. Set it once, before the first stream exists, unless the user chose one.
  static std::once_flag once;
  std::call_once(once, [] { ::setenv("PLPLOT_FREETYPE_SANS_FAMILY", kFigureFontFamily, 0); });
}

void setSlot(plstream& pls, int slot, const Rgb& colour) {
  pls.scol0(slot, colour.r, colour.g, colour.b);
}

const char* deviceName(PlotDevice device) {
  switch (device) {
    case PlotDevice::Png: return "pngcairo";
    case PlotDevice::Svg: return "svgcairo";
    case PlotDevice::Pdf: return "pdfcairo";
  }
  throw std::invalid_argument("unknown plot device");
}

}  // namespace

std::mutex& plplotMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string_view fileExtension(PlotDevice device) {
  switch (device) {
    case PlotDevice::Png: return "png";
    case PlotDevice::Svg: return "svg";
    case PlotDevice::Pdf: return "pdf";
  }
  throw std::invalid_argument("unknown plot device");
}

PlotStream::PlotStream(std::unique_ptr<plstream> stream, const FigureStyle& style)
    : stream_(std::move(stream)), style_(style) {}

PlotStream::~PlotStream() = default;  // plstream's destructor ends the stream (plend1)

std::unique_ptr<PlotStream> PlotStream::openFile(PlotDevice device,
                                                 const std::filesystem::path& path,
                                                 const FigureStyle& style) {
  // PLplot exits the process when it cannot open its output; find out first.
  {
    std::ofstream probe(path, std::ios::binary | std::ios::trunc);
    if (!probe) throw std::runtime_error("cannot open " + path.string() + " for writing");
  }
  selectFontFamilyOnce();
  std::unique_ptr<PlotStream> result(new PlotStream(std::make_unique<plstream>(), style));
  plstream& pls = result->pls();
  pls.sdev(deviceName(device));
  pls.sfnam(path.c_str());
  result->configureBeforeInit();
  pls.init();
  result->configureAfterInit();
  return result;
}

std::unique_ptr<PlotStream> PlotStream::openCairo(cairo_t* cairoContext,
                                                  const FigureStyle& style) {
  if (cairoContext == nullptr) throw std::invalid_argument("openCairo: null cairo context");
  selectFontFamilyOnce();
  std::unique_ptr<PlotStream> result(new PlotStream(std::make_unique<plstream>(), style));
  plstream& pls = result->pls();
  pls.sdev("extcairo");
  pls.setopt("drvopt", "set_background=1");  // paint the background at every page
  result->configureBeforeInit();
  pls.init();
  pls.cmd(PLESC_DEVINIT, cairoContext);
  result->configureAfterInit();
  return result;
}

void PlotStream::configureBeforeInit() {
  plstream& pls = *stream_;
  const std::string geometry =
      std::to_string(style_.width_px) + "x" + std::to_string(style_.height_px);
  pls.setopt("geometry", geometry.c_str());
  pls.spause(false);
  pls.scmap0n(colour_slot::kSlotCount);
  setSlot(pls, colour_slot::kBackground, palette::kBackground);
  setSlot(pls, colour_slot::kInk, palette::kInk);
  setSlot(pls, colour_slot::kGrid, palette::kGrid);
  setSlot(pls, colour_slot::kSea, palette::kSea);
  setSlot(pls, colour_slot::kSeabedFill, palette::kSeabedFill);
  setSlot(pls, colour_slot::kSeabedLine, palette::kSeabedLine);
  setSlot(pls, colour_slot::kMuted, palette::kMuted);
  setSlot(pls, colour_slot::kReference, palette::kReference);
  setSlot(pls, colour_slot::kWindow, palette::kWindow);
  setSlot(pls, colour_slot::kScratch, palette::kInk);
  setSlot(pls, colour_slot::kBand, palette::kBand);
  for (int i = 0; i < colour_slot::kFamilyCount; ++i) {
    setSlot(pls, colour_slot::kFamilyFirst + i, palette::family(static_cast<std::size_t>(i)));
  }
}

void PlotStream::configureAfterInit() {
  setTextHeight(style_.fontHeight_px);
  stream_->col0(colour_slot::kInk);
  setLineWidth(style_.axisLineWidth);
}

void PlotStream::setTextHeight(double height_px) {
  stream_->schr(height_px / kPangoPixelsPerMm, 1.0);
  textHeight_px_ = height_px;
}

void PlotStream::useScratchColour(const Rgb& colour, double alpha) {
  stream_->scol0a(colour_slot::kScratch, colour.r, colour.g, colour.b, alpha);
  stream_->col0(colour_slot::kScratch);
}

void PlotStream::setLineWidth(double width_px) { stream_->width(width_px); }

}  // namespace buoysim
