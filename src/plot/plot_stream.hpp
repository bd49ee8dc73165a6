// One PLplot stream, configured in the house style, drawing into a file (pngcairo,
// svgcairo, pdfcairo) or onto a caller's cairo context (extcairo).
//
// THREAD SAFETY: PLplot keeps global state (the current stream, the cairo driver's font
// table, the C++ binding's stream count). Nothing here may run concurrently: hold the
// lock returned by plplotMutex() for the whole life of a PlotStream and for every call
// on it. The figure writers and ReportPanels take that lock themselves.
#pragma once

#include <cairo.h>
#include <plstream.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <string_view>

#include "plot/figure_style.hpp"

namespace buoysim {

// The single lock serialising all PLplot use in the process.
std::mutex& plplotMutex();

enum class PlotDevice { Png, Svg, Pdf };

std::string_view fileExtension(PlotDevice device);  // "png", "svg", "pdf"

class PlotStream {
 public:
  // Requires plplotMutex() held. The file is complete once the stream is destroyed.
  static std::unique_ptr<PlotStream> openFile(PlotDevice device,
                                              const std::filesystem::path& path,
                                              const FigureStyle& style);
  // Requires plplotMutex() held. Draws onto cairoContext, whose surface is
  // style.width_px x style.height_px; the caller keeps the context alive longer than this.
  static std::unique_ptr<PlotStream> openCairo(cairo_t* cairoContext, const FigureStyle& style);

  PlotStream(const PlotStream&) = delete;
  PlotStream& operator=(const PlotStream&) = delete;
  ~PlotStream();

  plstream& pls() { return *stream_; }
  const FigureStyle& style() const { return style_; }

  // Text size (em, in pixels of the page) for following text.
  void setTextHeight(double height_px);
  // PLplot measures text offsets (plmtex "disp") in character heights, which the cairo
  // drivers make 0.75 em: the ratio of their 72 dpi page to Pango's 96 dpi text.
  double characterHeight_px() const { return 0.75 * textHeight_px_; }
  // Sets colour slot kScratch to colour (alpha in [0, 1]) and selects it.
  void useScratchColour(const Rgb& colour, double alpha);
  // PLplot line widths are in device pixels for the cairo drivers.
  void setLineWidth(double width_px);

 private:
  PlotStream(std::unique_ptr<plstream> stream, const FigureStyle& style);
  void configureBeforeInit();
  void configureAfterInit();

  std::unique_ptr<plstream> stream_;
  FigureStyle style_;
  double textHeight_px_ = 0.0;
};

}  // namespace buoysim
