// The assessment's report: one self-contained HTML file a reviewer opens in any browser, with
// nothing to fetch (the stylesheet inline, the figures as inline SVG, the video as a base64
// data: URI in a <video controls>), and that prints to PDF (report/pdf_printer.hpp).
//
// Its order is fixed: the title and a one-line overall verdict; the verdict table (one row per
// check: criterion, value, margin, pass or fail, where it occurs); the sections the caller
// adds (paragraphs, subheadings, tables with units in their headings, figures, videos), each
// listed in a contents line; then the provenance (the software's version and every input
// file's name and SHA-256). Figures and tables are numbered in order. Every piece of text is
// HTML-escaped (report/html_text.hpp): the caller writes plain sentences, never markup.
//
// The document holds no time stamp: the same inputs give the same bytes.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace buoysim {

// One row of the verdict table. Values carry their units in the text ("7.3", "48.2 kN").
struct CheckVerdict {
  std::string check;      // "Line safety factor"
  std::string criterion;  // "proof load / maximum tension >= 5 (IALA G1066)"
  std::string value;      // "7.3"
  std::string margin;     // "+46 % (3.4 kN to spare)"
  bool passed = false;
  std::string where;      // "top chain, element 3; condition 7 at 1234.5 s"
};

struct ReportParagraph {
  std::string text;
};

struct ReportSubheading {
  std::string text;
};

struct ReportColumn {
  std::string heading;  // "Maximum tension"
  std::string unit;     // "kN"; empty for a dimensionless or text column. Shown as "(kN)".
  bool numeric = false; // right-aligned
};

struct ReportTable {
  std::string caption;  // "Tension per condition"; numbered "Table N. ..."
  std::vector<ReportColumn> columns;
  std::vector<std::vector<std::string>> rows;  // each as many cells as columns
};

struct ReportFigure {
  std::string caption;  // numbered "Figure N. ..."
  std::string svg;      // the SVG file's text, as plot/figure_writer wrote it (report/svg_inline.hpp)
};

struct ReportVideo {
  std::string caption;
  std::string mp4;          // the MP4 file's bytes (H.264, as video/mp4_encoder writes)
  double duration_s = 0.0;  // what the caller made it: data-duration-s, checked by the browser test
};

using ReportBlock = std::variant<ReportParagraph, ReportSubheading, ReportTable, ReportFigure, ReportVideo>;

struct ReportSection {
  std::string heading;
  std::vector<ReportBlock> blocks;

  ReportSection& paragraph(std::string text);
  ReportSection& subheading(std::string text);
  ReportSection& table(ReportTable table);
  ReportSection& figure(ReportFigure figure);
  ReportSection& video(ReportVideo video);
};

struct ReportInput {
  std::string role;  // "Assessment file", "Scene file"
  std::string name;  // as the reviewer knows it: "scenes/harbour_entrance.assess.yaml"
  std::string sha256;
};

struct ReportDocument {
  std::string title;
  std::string summary;  // a sentence under the title: what was assessed, against what
  std::vector<CheckVerdict> verdicts;
  std::vector<ReportSection> sections;
  std::string softwareVersion;      // "buoysim 0.1.0" (report/software_version.hpp)
  std::vector<ReportInput> inputs;  // in the provenance table

  ReportSection& addSection(std::string heading);
};

// The input's entry with the SHA-256 of its file (report/content_digest.hpp).
ReportInput reportInputOf(std::string role, const std::filesystem::path& file, std::string name);
// A figure from an SVG file plot/figure_writer wrote; a video from an MP4 file.
ReportFigure reportFigureFromFile(const std::filesystem::path& svgFile, std::string caption);
ReportVideo reportVideoFromFile(const std::filesystem::path& mp4File, double duration_s, std::string caption);

// The whole document. Throws std::invalid_argument for a table row of the wrong width, a
// figure whose SVG cannot be inlined, a video without bytes or with a duration that is not
// positive, or a document without a title.
std::string reportHtml(const ReportDocument& document);

// reportHtml written atomically (io/atomic_file): the file appears complete or not at all;
// nothing is written when the document is refused.
void writeReport(const ReportDocument& document, const std::filesystem::path& path);

}  // namespace buoysim
