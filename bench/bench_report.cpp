// What the assessment's last steps cost once its runs are done (issue 23: "the report is
// written in at most 10 s after the runs"): the rainflow counting and Miner damage of every
// element's tension record, the figures drawn by PLplot as SVG, the report.html with them
// inlined and a video embedded, and (with --pdf) its print through headless Chromium.
// Prints numbers, never pass/fail, with the machine's load.
//
//   bench_report [--figures 12] [--video-mb 25] [--elements 40] [--record-s 3600] [--pdf] [-o DIR]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/fatigue_damage.hpp"
#include "analysis/tn_curve.hpp"
#include "machine_load.hpp"
#include "plot/curve_panel.hpp"
#include "plot/figure_writer.hpp"
#include "report/pdf_printer.hpp"
#include "report/report_document.hpp"
#include "report/software_version.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A narrow-band tension record (30 random-phase cosines about 0.1 Hz), sampled every 0.1 s.
std::vector<double> tensionRecord(std::mt19937_64& generator, double duration_s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> omega, phase;
  for (int j = 0; j < 30; ++j) {
    omega.push_back(2.0 * std::numbers::pi * (0.09 + 0.02 * unit(generator)));
    phase.push_back(2.0 * std::numbers::pi * unit(generator));
  }
  std::vector<double> tension_N;
  for (double t = 0.0; t <= duration_s; t += 0.1) {
    double sum = 0.0;
    for (int j = 0; j < 30; ++j) sum += std::cos(omega[j] * t + phase[j]);
    tension_N.push_back(20e3 + 3e3 * sum * std::sqrt(2.0 / 30.0));
  }
  return tension_N;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cost of the assessment's fatigue counting, figures, report.html and PDF"};
  int figureCount = 12;
  double videoMegabytes = 25.0;
  int elements = 40;
  double record_s = 3600.0;
  bool pdf = false;
  std::filesystem::path directory = "output/bench_report";
  app.add_option("--figures", figureCount, "figures in the report")->check(CLI::Range(1, 200));
  app.add_option("--video-mb", videoMegabytes, "size of the embedded video (MB)")->check(CLI::Range(0.1, 500.0));
  app.add_option("--elements", elements, "tension records counted (one per element)")->check(CLI::Range(1, 2000));
  app.add_option("--record-s", record_s, "length of each record at 0.1 s (s)")->check(CLI::Range(10.0, 1e6));
  app.add_flag("--pdf", pdf, "also print the report to PDF with headless Chromium");
  app.add_option("-o", directory, "output folder");
  CLI11_PARSE(app, argc, argv);

  std::printf("machine load: %s\n", buoysim::bench::loadAverageText().c_str());
  std::mt19937_64 generator(23);

  // Fatigue: one record per element.
  std::vector<std::vector<double>> records;
  for (int e = 0; e < elements; ++e) records.push_back(tensionRecord(generator, record_s));
  const buoysim::TnCurve chain = buoysim::standardTnCurve(buoysim::StandardTnCurve::StudlessChain);
  Clock::time_point start = Clock::now();
  double damage = 0.0;
  std::size_t samples = 0;
  for (const std::vector<double>& record : records) {
    damage += buoysim::tensionHistoryDamage(record, chain, 400e3).damage;
    samples += record.size();
  }
  const double fatigue_s = secondsSince(start);
  std::printf("rainflow + Miner: %d records of %zu samples in %.3f s (%.1f ns a sample; damage sum %.3g)\n", elements,
              records.front().size(), fatigue_s, 1e9 * fatigue_s / static_cast<double>(samples), damage);

  // Figures: a curve panel of three 6000-point curves each, as SVG.
  const std::filesystem::path figures = directory / "figures";
  std::vector<buoysim::Curve> curves;
  for (int c = 0; c < 3; ++c) {
    buoysim::Curve curve{fmt::format("series {}", c + 1), {}, {}, buoysim::palette::familySlot(c)};
    for (std::size_t i = 0; i < 6000; ++i) {
      curve.x.push_back(0.1 * static_cast<double>(i));
      curve.y.push_back(records[c][i] / 1e3);
    }
    curves.push_back(std::move(curve));
  }
  buoysim::AxesSpec spec;
  spec.xLabel = "Time t (s)";
  spec.yLabel = "Tension (kN)";
  spec.x = {0.0, 600.0};
  spec.y = buoysim::padded(buoysim::rangeOfAll(std::vector<std::span<const double>>{curves[0].y, curves[1].y,
                                                                                    curves[2].y}),
                           0.05);
  start = Clock::now();
  std::vector<std::filesystem::path> svgFiles;
  for (int f = 0; f < figureCount; ++f) {
    spec.title = fmt::format("Figure {}", f + 1);
    const buoysim::FigureFiles files = buoysim::writeFigure(
        buoysim::FigureOutput{figures, fmt::format("figure_{:02d}", f + 1), {}, {buoysim::PlotDevice::Svg}},
        [&](buoysim::PlotStream& stream) { buoysim::drawCurvePanel(stream, spec, {}, curves); }, {});
    svgFiles.push_back(files.images.at(0));
  }
  const double figures_s = secondsSince(start);
  std::printf("figures: %d SVG of 3 x 6000 points in %.3f s (%.0f ms each)\n", figureCount, figures_s,
              1e3 * figures_s / figureCount);

  // The document: the figures inlined, a video embedded (random bytes: base64 costs the same).
  start = Clock::now();
  buoysim::ReportDocument document;
  document.title = "Benchmark report";
  document.softwareVersion = std::string(buoysim::buoysimVersion());
  for (int v = 0; v < 8; ++v) document.verdicts.push_back({fmt::format("check {}", v + 1), "x >= 1", "2", "+100 %", true, "-"});
  buoysim::ReportSection& section = document.addSection("Figures");
  for (std::size_t f = 0; f < svgFiles.size(); ++f) {
    section.figure(buoysim::reportFigureFromFile(svgFiles[f], fmt::format("Figure {}", f + 1)));
  }
  std::string video(static_cast<std::size_t>(videoMegabytes * 1e6), '\0');
  for (char& byte : video) byte = static_cast<char>(generator());
  section.video(buoysim::ReportVideo{"A video", std::move(video), 60.0});
  const std::filesystem::path html = directory / "report.html";
  buoysim::writeReport(document, html);
  const double report_s = secondsSince(start);
  std::printf("report.html: %d figures and a %.1f MB video, %.1f MB written in %.3f s\n", figureCount, videoMegabytes,
              static_cast<double>(std::filesystem::file_size(html)) / 1e6, report_s);

  if (pdf) {
    start = Clock::now();
    buoysim::printHtmlToPdf(html, directory / "report.pdf");
    std::printf("report.pdf: %.1f MB printed by Chromium in %.3f s\n",
                static_cast<double>(std::filesystem::file_size(directory / "report.pdf")) / 1e6, secondsSince(start));
  }
  std::printf("after the runs (fatigue + figures + report.html): %.2f s\n", fatigue_s + figures_s + report_s);
  std::printf("machine load: %s\n", buoysim::bench::loadAverageText().c_str());
  return 0;
}
