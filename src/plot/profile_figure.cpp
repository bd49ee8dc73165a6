#include "plot/profile_figure.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "plot/plot_primitives.hpp"

namespace buoysim {
namespace {

constexpr double kEnvelopeAlpha = 0.22;

void validate(const ProfileFamilyFigure& figure) {
  if (figure.series.empty()) throw std::invalid_argument("profile figure: no series");
  for (const ProfileSeries& s : figure.series) {
    if (s.x_m.size() != s.z_down_m.size() || s.x_m.size() < 2) {
      throw std::invalid_argument("profile figure: series '" + s.label +
                                  "' needs equal x and z arrays of at least 2 nodes");
    }
    if (s.envelope) {
      s.envelope->validate();
      if (s.envelope->nodeCount() != s.x_m.size()) {
        throw std::invalid_argument("profile figure: envelope of '" + s.label +
                                    "' has another node count");
      }
    }
  }
}

CsvTable tableOf(const ProfileFamilyFigure& figure) {
  const ProfileHorizontal& horizontal = figure.horizontal;
  CsvTable table({{"series", "-"},
                  {"node", "-"},
                  {horizontal.column("_m"), "m"},
                  {"z_down_m", "m"},
                  {horizontal.column("_min_m"), "m"},
                  {horizontal.column("_max_m"), "m"},
                  {"z_min_down_m", "m"},
                  {"z_max_down_m", "m"},
                  {"clump", "-"}});
  for (const ProfileSeries& s : figure.series) {
    for (std::size_t i = 0; i < s.x_m.size(); ++i) {
      const bool clump =
          std::find(s.clumpNodes.begin(), s.clumpNodes.end(), i) != s.clumpNodes.end();
      const auto envelopeCell = [&](const std::vector<double> ProfileEnvelope::*field) {
        return s.envelope ? CsvTable::formatNumber(((*s.envelope).*field)[i]) : std::string();
      };
      table.addRow({s.label, std::to_string(i), CsvTable::formatNumber(s.x_m[i]),
                    CsvTable::formatNumber(s.z_down_m[i]), envelopeCell(&ProfileEnvelope::xMin_m),
                    envelopeCell(&ProfileEnvelope::xMax_m),
                    envelopeCell(&ProfileEnvelope::zMin_down_m),
                    envelopeCell(&ProfileEnvelope::zMax_down_m), clump ? "1" : "0"});
    }
  }
  return table;
}

std::vector<LegendEntry> legendOf(const ProfileFamilyFigure& figure, const FigureStyle& style) {
  std::vector<LegendEntry> entries;
  bool anyClump = false;
  bool anyEnvelope = false;
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    entries.push_back(lineEntry(figure.series[i].label, palette::familySlot(i), style.lineWidth));
    anyClump = anyClump || !figure.series[i].clumpNodes.empty();
    anyEnvelope = anyEnvelope || figure.series[i].envelope.has_value();
  }
  if (anyEnvelope) {
    // One series: its band's own tint; several: a neutral grey for all their bands.
    const int slot = figure.series.size() == 1 ? colour_slot::kBand : colour_slot::kMuted;
    entries.push_back(boxEntry(figure.envelopeLabel, slot));
  }
  if (anyClump) entries.push_back(clumpLegendEntry(figure.clumpLabel));
  for (const std::string& note : figure.notes) entries.push_back(noteEntry(note));
  return entries;
}

void draw(PlotStream& stream, const ProfileFamilyFigure& figure) {
  const FigureStyle& style = stream.style();
  const std::vector<LegendEntry> legend = legendOf(figure, style);

  std::vector<std::span<const double>> xs, zs;
  for (const ProfileSeries& s : figure.series) {
    xs.push_back(s.x_m);
    zs.push_back(s.z_down_m);
    if (s.envelope) {
      xs.push_back(s.envelope->xMin_m);
      xs.push_back(s.envelope->xMax_m);
      zs.push_back(s.envelope->zMin_down_m);
      zs.push_back(s.envelope->zMax_down_m);
    }
  }
  ProfileAxesRequest request;
  request.title = figure.title;
  request.xLabel = figure.horizontal.axisLabel;
  request.dataX_m = rangeOfAll(xs);
  request.dataZ_down_m = rangeOfAll(zs);
  request.waterDepth_m = figure.waterDepth_m;
  request.rightMargin_px = legendWidth_px(style, legend);
  request.equalAspect = figure.equalAspect;
  const AxesSpec spec = profileAxes(style, request);

  beginAxes(stream, spec);
  drawSeaAndSeabed(stream, spec, figure.waterDepth_m);
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    if (figure.series[i].envelope) {
      drawEnvelopeBand(stream, spec, *figure.series[i].envelope, palette::family(i),
                       kEnvelopeAlpha);
    }
  }
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    const ProfileSeries& s = figure.series[i];
    drawPolyline(stream, s.x_m, s.z_down_m, palette::familySlot(i), style.lineWidth);
  }
  for (const ProfileSeries& s : figure.series) drawClumpMarkers(stream, s.x_m, s.z_down_m, s.clumpNodes);
  finishAxes(stream, spec);
  drawLegend(stream, spec.frame, legend, LegendPlacement::OutsideRight);
}

}  // namespace

FigureFiles writeProfileFamilyFigure(const FigureOutput& output, const ProfileFamilyFigure& figure) {
  validate(figure);
  const NamedTable tables[] = {{"", tableOf(figure)}};
  return writeFigure(output, [&figure](PlotStream& stream) { draw(stream, figure); }, tables);
}

}  // namespace buoysim
