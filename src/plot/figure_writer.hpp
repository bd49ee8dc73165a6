// Writes one figure: an image per device (PNG and SVG by default) drawn by the same
// function, and the plotted data beside it as CSV. Every file appears only when complete.
//
//   <directory>/<name>.png, <name>.svg     the figure
//   <directory>/<name>.csv                 the plotted data (table with an empty suffix)
//   <directory>/<name>_<suffix>.csv        further tables (statistics, reference values)
//
// Thread-safe: takes plplotMutex() for the drawing (figures from several threads are
// drawn one at a time).
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "plot/csv_table.hpp"
#include "plot/figure_style.hpp"
#include "plot/plot_stream.hpp"

namespace buoysim {

struct FigureOutput {
  std::filesystem::path directory;  // created if missing
  std::string name;                 // file stem, e.g. "fig6_profiles"
  FigureStyle style;
  std::vector<PlotDevice> devices = {PlotDevice::Png, PlotDevice::Svg};
};

struct NamedTable {
  std::string suffix;  // "" for <name>.csv
  CsvTable table;
};

struct FigureFiles {
  std::vector<std::filesystem::path> images;  // in the order of FigureOutput::devices
  std::vector<std::filesystem::path> tables;  // in the order given
};

// Draws one page; called once per device with plplotMutex() held and a page begun.
using DrawFigure = std::function<void(PlotStream&)>;

FigureFiles writeFigure(const FigureOutput& output, const DrawFigure& draw,
                        std::span<const NamedTable> tables);

}  // namespace buoysim
