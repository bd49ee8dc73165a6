#include "report/report_document.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "report/content_digest.hpp"
#include "report/html_text.hpp"
#include "report/report_stylesheet.hpp"
#include "report/svg_inline.hpp"

namespace buoysim {
namespace {

// Numbers for figures, tables and videos, in document order, and the figures' id prefixes.
struct Numbering {
  int figures = 0;
  int tables = 0;
  int videos = 0;
};

std::string columnHeading(const ReportColumn& column) {
  if (column.unit.empty()) return escapeHtml(column.heading);
  return escapeHtml(column.heading) + " (" + escapeHtml(column.unit) + ")";
}

// A number for a data-* attribute: the shortest text that reads back to the same double.
std::string attributeNumber(double value) { return fmt::format("{}", value); }

void writeTable(std::string& html, const ReportTable& table, Numbering& numbering) {
  if (table.columns.empty()) throw std::invalid_argument(fmt::format("report table '{}' has no columns", table.caption));
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (table.rows[r].size() != table.columns.size()) {
      throw std::invalid_argument(fmt::format("report table '{}': row {} has {} cells for {} columns", table.caption,
                                              r + 1, table.rows[r].size(), table.columns.size()));
    }
  }
  ++numbering.tables;
  html += "<div class=\"table-scroll\">\n<table class=\"data\">\n";
  html += fmt::format("<caption>Table {}. {}</caption>\n", numbering.tables, escapeHtml(table.caption));
  html += "<thead><tr>";
  for (const ReportColumn& column : table.columns) {
    html += fmt::format("<th{}>{}</th>", column.numeric ? " class=\"number\"" : "", columnHeading(column));
  }
  html += "</tr></thead>\n<tbody>\n";
  for (const std::vector<std::string>& row : table.rows) {
    html += "<tr>";
    for (std::size_t c = 0; c < row.size(); ++c) {
      html += fmt::format("<td{}>{}</td>", table.columns[c].numeric ? " class=\"number\"" : "", escapeHtml(row[c]));
    }
    html += "</tr>\n";
  }
  html += "</tbody>\n</table>\n</div>\n";
}

void writeFigure(std::string& html, const ReportFigure& figure, Numbering& numbering) {
  ++numbering.figures;
  const std::string label = fmt::format("Figure {}. {}", numbering.figures, figure.caption);
  std::string svg;
  try {
    svg = inlineSvg(figure.svg, InlineSvgOptions{fmt::format("fig{}-", numbering.figures), label});
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(fmt::format("report figure {} ('{}'): {}", numbering.figures, figure.caption,
                                            error.what()));
  }
  html += "<figure class=\"figure\">\n";
  html += svg;
  html += fmt::format("\n<figcaption><b>Figure {}.</b> {}</figcaption>\n</figure>\n", numbering.figures,
                      escapeHtml(figure.caption));
}

void writeVideo(std::string& html, const ReportVideo& video, Numbering& numbering) {
  if (video.mp4.empty()) throw std::invalid_argument(fmt::format("report video '{}' has no bytes", video.caption));
  if (!std::isfinite(video.duration_s) || video.duration_s <= 0.0) {
    throw std::invalid_argument(fmt::format("report video '{}': its duration must be positive, not {} s",
                                            video.caption, video.duration_s));
  }
  ++numbering.videos;
  html += "<figure class=\"video\">\n";
  html += fmt::format("<video controls preload=\"auto\" data-duration-s=\"{}\" src=\"",
                      attributeNumber(video.duration_s));
  html += dataUri("video/mp4", video.mp4);
  html += "\"></video>\n";
  html += "<p class=\"print-only\">The video plays in the HTML version of this report.</p>\n";
  html += fmt::format("<figcaption><b>Video {}.</b> {}</figcaption>\n</figure>\n", numbering.videos,
                      escapeHtml(video.caption));
}

struct BlockWriter {
  std::string& html;
  Numbering& numbering;
  void operator()(const ReportParagraph& paragraph) const { html += "<p>" + escapeHtml(paragraph.text) + "</p>\n"; }
  void operator()(const ReportSubheading& subheading) const {
    html += "<h3>" + escapeHtml(subheading.text) + "</h3>\n";
  }
  void operator()(const ReportTable& table) const { writeTable(html, table, numbering); }
  void operator()(const ReportFigure& figure) const { writeFigure(html, figure, numbering); }
  void operator()(const ReportVideo& video) const { writeVideo(html, video, numbering); }
};

std::string overallVerdict(const std::vector<CheckVerdict>& verdicts) {
  std::vector<std::string> failed;
  for (const CheckVerdict& verdict : verdicts) {
    if (!verdict.passed) failed.push_back(verdict.check);
  }
  if (verdicts.empty()) return "<p class=\"overall fail\">No check was assessed.</p>\n";
  if (failed.empty()) {
    return verdicts.size() == 1 ? std::string("<p class=\"overall pass\">The check passes.</p>\n")
                                : fmt::format("<p class=\"overall pass\">All {} checks pass.</p>\n", verdicts.size());
  }
  std::string names;
  for (std::size_t i = 0; i < failed.size(); ++i) names += (i == 0 ? "" : ", ") + escapeHtml(failed[i]);
  return fmt::format("<p class=\"overall fail\">{} of {} {} {}: {}.</p>\n", failed.size(), verdicts.size(),
                     verdicts.size() == 1 ? "check" : "checks", failed.size() == 1 ? "fails" : "fail", names);
}

void writeVerdicts(std::string& html, const std::vector<CheckVerdict>& verdicts) {
  html += "<section id=\"verdicts\">\n<h2>Verdicts</h2>\n";
  html += "<table class=\"verdicts\">\n<thead><tr><th>Check</th><th>Criterion</th><th class=\"number\">Value</th>"
          "<th class=\"number\">Margin</th><th>Verdict</th><th>Where</th></tr></thead>\n<tbody>\n";
  for (const CheckVerdict& verdict : verdicts) {
    html += fmt::format(
        "<tr class=\"{}\"><td>{}</td><td>{}</td><td class=\"number\">{}</td><td class=\"number\">{}</td>"
        "<td class=\"verdict\">{}</td><td>{}</td></tr>\n",
        verdict.passed ? "pass" : "fail", escapeHtml(verdict.check), escapeHtml(verdict.criterion),
        escapeHtml(verdict.value), escapeHtml(verdict.margin), verdict.passed ? "\u2714 Pass" : "\u2718 Fail",
        escapeHtml(verdict.where));
  }
  html += "</tbody>\n</table>\n</section>\n";
}

void writeProvenance(std::string& html, const ReportDocument& document) {
  html += "<footer id=\"provenance\">\n<h2>Provenance</h2>\n";
  if (!document.softwareVersion.empty()) {
    html += "<p>Written by " + escapeHtml(document.softwareVersion) + ".</p>\n";
  }
  if (!document.inputs.empty()) {
    html += "<table class=\"provenance\">\n<thead><tr><th>Input</th><th>File</th><th>SHA-256</th></tr></thead>\n"
            "<tbody>\n";
    for (const ReportInput& input : document.inputs) {
      html += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"hash\">{}</td></tr>\n", escapeHtml(input.role),
                          escapeHtml(input.name), escapeHtml(input.sha256));
    }
    html += "</tbody>\n</table>\n";
  }
  html += "</footer>\n";
}

}  // namespace

ReportSection& ReportSection::paragraph(std::string text) {
  blocks.emplace_back(ReportParagraph{std::move(text)});
  return *this;
}
ReportSection& ReportSection::subheading(std::string text) {
  blocks.emplace_back(ReportSubheading{std::move(text)});
  return *this;
}
ReportSection& ReportSection::table(ReportTable table) {
  blocks.emplace_back(std::move(table));
  return *this;
}
ReportSection& ReportSection::figure(ReportFigure figure) {
  blocks.emplace_back(std::move(figure));
  return *this;
}
ReportSection& ReportSection::video(ReportVideo video) {
  blocks.emplace_back(std::move(video));
  return *this;
}

ReportSection& ReportDocument::addSection(std::string heading) {
  sections.push_back(ReportSection{std::move(heading), {}});
  return sections.back();
}

ReportInput reportInputOf(std::string role, const std::filesystem::path& file, std::string name) {
  return ReportInput{std::move(role), std::move(name), sha256HexOfFile(file)};
}

ReportFigure reportFigureFromFile(const std::filesystem::path& svgFile, std::string caption) {
  return ReportFigure{std::move(caption), readFileBytes(svgFile)};
}

ReportVideo reportVideoFromFile(const std::filesystem::path& mp4File, double duration_s, std::string caption) {
  return ReportVideo{std::move(caption), readFileBytes(mp4File), duration_s};
}

std::string reportHtml(const ReportDocument& document) {
  if (document.title.empty()) throw std::invalid_argument("a report needs a title");
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  if (!document.softwareVersion.empty()) {
    html += "<meta name=\"generator\" content=\"" + escapeHtml(document.softwareVersion) + "\">\n";
  }
  html += "<title>" + escapeHtml(document.title) + "</title>\n<style>" + std::string(reportStylesheet()) +
          "</style>\n</head>\n<body>\n";

  html += "<header>\n<h1>" + escapeHtml(document.title) + "</h1>\n";
  if (!document.summary.empty()) html += "<p class=\"summary\">" + escapeHtml(document.summary) + "</p>\n";
  html += overallVerdict(document.verdicts);
  html += "<nav class=\"contents\">Contents: <a href=\"#verdicts\">Verdicts</a>";
  for (std::size_t s = 0; s < document.sections.size(); ++s) {
    html += fmt::format("<a href=\"#section-{}\">{}</a>", s + 1, escapeHtml(document.sections[s].heading));
  }
  html += "<a href=\"#provenance\">Provenance</a></nav>\n</header>\n";

  writeVerdicts(html, document.verdicts);
  Numbering numbering;
  for (std::size_t s = 0; s < document.sections.size(); ++s) {
    const ReportSection& section = document.sections[s];
    html += fmt::format("<section id=\"section-{}\">\n<h2>{}</h2>\n", s + 1, escapeHtml(section.heading));
    for (const ReportBlock& block : section.blocks) std::visit(BlockWriter{html, numbering}, block);
    html += "</section>\n";
  }
  writeProvenance(html, document);
  html += "</body>\n</html>\n";
  return html;
}

void writeReport(const ReportDocument& document, const std::filesystem::path& path) {
  const std::string html = reportHtml(document);  // refused before any file is opened
  writeFileAtomically(path, html);
}

}  // namespace buoysim
