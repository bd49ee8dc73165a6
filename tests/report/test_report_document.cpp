// The report document: escaping against known answers, SHA-256 and base64 against their
// standards' test vectors, PLplot's SVG made fit for inline use (ids unique per figure, every
// reference resolving inside its own figure, a size in user units), the document's order and
// refusals, the atomic write, and the PDF printed by headless Chromium.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "plot/curve_panel.hpp"
#include "plot/figure_writer.hpp"
#include "report/content_digest.hpp"
#include "report/html_text.hpp"
#include "report/pdf_printer.hpp"
#include "report/report_document.hpp"
#include "report/software_version.hpp"
#include "report/svg_inline.hpp"
#include "sample_report.hpp"

namespace buoysim {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("buoysim_report_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
  return count;
}

std::set<std::string> matches(const std::string& text, const std::regex& pattern) {
  std::set<std::string> found;
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it) found.insert((*it)[1].str());
  return found;
}

TEST(HtmlText, EscapesMarkupAndKeepsUnicode) {
  EXPECT_EQ(escapeHtml("chain <22 mm> & \"shackle\" 'B'"), "chain &lt;22 mm&gt; &amp; &quot;shackle&quot; &#39;B&#39;");
  EXPECT_EQ(escapeHtml("σ ≥ 5 · 😀"), "σ ≥ 5 · 😀");
  // Not UTF-8: a lone continuation byte, a truncated sequence, an overlong '/', a surrogate.
  EXPECT_EQ(escapeHtml("a\x80" "b"), "a\xEF\xBF\xBD" "b");
  EXPECT_EQ(escapeHtml("\xE2\x89"), "\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_EQ(escapeHtml("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_EQ(escapeHtml("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");
}

TEST(ContentDigest, Sha256AndBase64MatchTheirStandardsVectors) {
  // FIPS 180-4 examples (NIST's SHA-256 test vectors).
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // RFC 4648 section 10.
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(dataUri("video/mp4", "foo"), "data:video/mp4;base64,Zm9v");

  // A file of a million 'a's, read in blocks: the FIPS 180-4 long example.
  const std::filesystem::path folder = scratch("digest");
  { std::ofstream(folder / "a.bin", std::ios::binary) << std::string(1000000, 'a'); }
  EXPECT_EQ(sha256HexOfFile(folder / "a.bin"), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  try {
    sha256HexOfFile(folder / "missing.yaml");
    FAIL() << "a missing file was digested";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("missing.yaml"), std::string::npos) << error.what();
  }
  std::filesystem::remove_all(folder);
}

// A real figure from the project's PLplot writer, as SVG text.
std::string plplotSvg(const std::filesystem::path& folder, const std::string& name, const std::string& title) {
  const Curve curves[] = {{"rising", {0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, 4.0, 9.0}, palette::familySlot(0)},
                          {"falling", {0.0, 1.0, 2.0, 3.0}, {9.0, 4.0, 1.0, 0.0}, palette::familySlot(1)}};
  AxesSpec spec;
  spec.title = title;
  spec.xLabel = "Time t (s)";
  spec.yLabel = "Tension T (kN)";
  spec.x = {0.0, 3.0};
  spec.y = {0.0, 9.0};
  const FigureFiles files = writeFigure(FigureOutput{folder, name, {}, {PlotDevice::Svg}},
                                        [&](PlotStream& stream) { drawCurvePanel(stream, spec, {}, curves); }, {});
  std::ifstream in(files.images.at(0));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(InlineSvg, PlplotFiguresGetTheirOwnIdsAndAUnitlessSize) {
  const std::filesystem::path folder = scratch("svg");
  const std::string raw = plplotSvg(folder, "a", "First figure");
  // What cairo writes: a standalone file, sized in points, with ids every figure shares.
  ASSERT_EQ(raw.rfind("<?xml", 0), 0u);
  ASSERT_NE(raw.find("width=\"1600pt\""), std::string::npos);
  ASSERT_NE(raw.find("id=\"glyph0-1\""), std::string::npos);

  const std::regex idPattern("\\bid=\"([^\"]+)\"");
  const std::regex hrefPattern("href=\"#([^\"]+)\"");
  const std::regex urlPattern("url\\(#([^)]+)\\)");
  const std::string first = inlineSvg(raw, {"fig1-", "Figure 1. First figure"});
  const std::string second = inlineSvg(plplotSvg(folder, "b", "Second figure"), {"fig2-", "Figure 2."});
  for (const auto& [svg, prefix] : {std::pair{first, std::string("fig1-")}, std::pair{second, std::string("fig2-")}}) {
    EXPECT_EQ(svg.rfind("<svg", 0), 0u) << "no XML declaration before the element";
    EXPECT_NE(svg.find("width=\"1600\" height=\"1000\""), std::string::npos);
    EXPECT_NE(svg.find("viewBox=\"0 0 1600 1000\""), std::string::npos);
    EXPECT_NE(svg.find("role=\"img\""), std::string::npos);
    const std::set<std::string> ids = matches(svg, idPattern);
    ASSERT_GT(ids.size(), 20u);
    for (const std::string& id : ids) EXPECT_EQ(id.rfind(prefix, 0), 0u) << id;
    // Every reference resolves to an id of the same figure.
    std::set<std::string> references = matches(svg, hrefPattern);
    references.merge(matches(svg, urlPattern));
    ASSERT_GT(references.size(), 10u);
    for (const std::string& reference : references) EXPECT_TRUE(ids.count(reference)) << reference;
  }
  std::set<std::string> shared;
  const std::set<std::string> firstIds = matches(first, idPattern), secondIds = matches(second, idPattern);
  std::set_intersection(firstIds.begin(), firstIds.end(), secondIds.begin(), secondIds.end(),
                        std::inserter(shared, shared.begin()));
  EXPECT_TRUE(shared.empty()) << *shared.begin();
  EXPECT_NE(first.find("aria-label=\"Figure 1. First figure\""), std::string::npos);
  // The same figure drawn again differs in cairo's surface counter, not once inlined.
  const std::string again = plplotSvg(folder, "a", "First figure");
  EXPECT_NE(again, raw);
  EXPECT_EQ(inlineSvg(again, {"fig1-", "Figure 1. First figure"}), first);
  std::filesystem::remove_all(folder);
}

TEST(InlineSvg, ASizeWithoutViewBoxAndTheSvgsItRefuses) {
  const std::string sized = inlineSvg(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400pt\" height=\"300pt\"><rect id=\"r\" "
      "style=\"fill:url(#g)\"/><linearGradient id=\"g\"/></svg>",
      {"f-", ""});
  EXPECT_NE(sized.find("viewBox=\"0 0 400 300\""), std::string::npos) << sized;
  EXPECT_NE(sized.find("width=\"400\" height=\"300\""), std::string::npos) << sized;
  EXPECT_NE(sized.find("<rect id=\"f-1\" style=\"fill:url(#f-2)\"/>"), std::string::npos) << sized;
  EXPECT_NE(sized.find("<linearGradient id=\"f-2\"/>"), std::string::npos) << sized;

  const auto refused = [](const std::string& svg, const std::string& words) {
    try {
      inlineSvg(svg, {"f-", ""});
      ADD_FAILURE() << "accepted " << svg;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  };
  refused("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\"><script>alert(1)</script></svg>",
          "a <script> element (line 1)");
  refused("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\" onload=\"alert(1)\"/>", "'onload'");
  refused("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\"><foreignObject/></svg>", "<foreignObject>");
  refused("<html><body/></html>", "not an <svg> element in the SVG namespace");
  refused("<svg viewBox=\"0 0 1 1\"/>", "not an <svg> element in the SVG namespace");
  refused("<svg xmlns=\"http://www.w3.org/2000/svg\">\n<g>\n</svg>", "not well-formed XML (line 3)");
  refused("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 0 5\"/>", "positive width and height");
  refused("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\"><use href=\"#nowhere\"/></svg>",
          "a reference to '#nowhere' (line 1) that no element of the figure has");
  refused("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\"><g id=\"a\"/><g id=\"a\"/></svg>",
          "the id 'a' appears twice");
  EXPECT_THROW(inlineSvg("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\"/>", {"1bad", ""}),
               std::invalid_argument);
}

ReportDocument smallDocument(const std::filesystem::path& folder) {
  ReportDocument document;
  document.title = "Assessment <of> a buoy";
  document.summary = "Checks & sentences.";
  document.softwareVersion = std::string(buoysimVersion());
  document.verdicts = {{"Line safety factor", "proof load / max tension >= 5", "6.1", "+22 %", true, "top chain"},
                       {"<script>alert(1)</script>", "none", "1", "0", false, "nowhere"},
                       {"Watch circle", "radius <= 25 m", "21 m", "4 m to spare", true, "condition 3"}};
  document.addSection("Tension")
      .paragraph("The top tension's statistics.")
      .table(ReportTable{"Tension", {{"Condition", ""}, {"Maximum", "kN", true}}, {{"1", "12.5"}, {"2", "14.0"}}})
      .figure(ReportFigure{"A figure", plplotSvg(folder, "tension", "Tension")});
  document.addSection("Second").subheading("More").paragraph("Text.");
  document.inputs.push_back(ReportInput{"Assessment file", "a&b.assess.yaml", sha256Hex("x")});
  return document;
}

TEST(ReportDocument, OrderNumberingAndEscaping) {
  const std::filesystem::path folder = scratch("document");
  const ReportDocument document = smallDocument(folder);
  const std::string html = reportHtml(document);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  // Title escaped; the verdict table first, one row per check, then the sections, then the provenance.
  EXPECT_NE(html.find("<h1>Assessment &lt;of&gt; a buoy</h1>"), std::string::npos);
  const std::size_t verdicts = html.find("<table class=\"verdicts\">");
  const std::size_t firstSection = html.find("<section id=\"section-1\">");
  const std::size_t provenance = html.find("<footer id=\"provenance\">");
  ASSERT_NE(verdicts, std::string::npos);
  EXPECT_LT(verdicts, firstSection);
  EXPECT_LT(firstSection, html.find("<section id=\"section-2\">"));
  EXPECT_LT(html.find("<section id=\"section-2\">"), provenance);
  EXPECT_EQ(countOf(html, "<tr class=\"pass\">") + countOf(html, "<tr class=\"fail\">"), 3u);
  EXPECT_NE(html.find("1 of 3 checks fails: &lt;script&gt;alert(1)&lt;/script&gt;."), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos) << "no script in the document, escaped or not";
  // Units in the headings; numbered captions; the figure inline with its own ids.
  EXPECT_NE(html.find("<th class=\"number\">Maximum (kN)</th>"), std::string::npos);
  EXPECT_NE(html.find("<caption>Table 1. Tension</caption>"), std::string::npos);
  EXPECT_NE(html.find("<b>Figure 1.</b> A figure"), std::string::npos);
  EXPECT_NE(html.find("id=\"fig1-1\""), std::string::npos);
  EXPECT_NE(html.find("<td>a&amp;b.assess.yaml</td>"), std::string::npos);
  EXPECT_NE(html.find(sha256Hex("x")), std::string::npos);
  EXPECT_NE(html.find("Written by buoysim "), std::string::npos);
  // Nothing to fetch: no http(s) URL but the SVG and XLink namespace names.
  const std::regex url("(https?://[^\"' )<>]+)");
  for (const std::string& found : matches(html, url)) {
    EXPECT_TRUE(found == "http://www.w3.org/2000/svg" || found == "http://www.w3.org/1999/xlink") << found;
  }
  // The same document gives the same bytes.
  EXPECT_EQ(reportHtml(document), html);
  std::filesystem::remove_all(folder);
}

TEST(ReportDocument, RefusesWhatItCannotWriteAndWritesNothingThen) {
  const std::filesystem::path folder = scratch("refusals");
  ReportDocument document = smallDocument(folder);
  document.sections[0].table(ReportTable{"Short row", {{"a", ""}, {"b", ""}}, {{"only one"}}});
  try {
    writeReport(document, folder / "report.html");
    FAIL() << "a row of one cell under two columns was written";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("report table 'Short row': row 1 has 1 cells for 2 columns"),
              std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(folder / "report.html"));

  ReportDocument video = smallDocument(folder);
  video.sections[1].video(ReportVideo{"no duration", "bytes", 0.0});
  EXPECT_THROW(reportHtml(video), std::invalid_argument);
  ReportDocument figure = smallDocument(folder);
  figure.sections[1].figure(ReportFigure{"broken", "<svg"});
  try {
    reportHtml(figure);
    FAIL() << "a broken SVG was embedded";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("report figure 2 ('broken'): figure SVG: not well-formed"),
              std::string::npos)
        << error.what();
  }
  ReportDocument untitled = smallDocument(folder);
  untitled.title.clear();
  EXPECT_THROW(reportHtml(untitled), std::invalid_argument);

  // A good one appears whole, with no temporary file beside it.
  writeReport(smallDocument(folder), folder / "report.html");
  std::ifstream in(folder / "report.html");
  const std::string written{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(written, reportHtml(smallDocument(folder)));
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  std::filesystem::remove_all(folder);
}

TEST(ReportDocument, SampleReportHoldsWhatItsManifestSays) {
  const std::filesystem::path folder = scratch("sample");
  const test::SampleReport sample = test::writeSampleReport(folder);
  std::ifstream in(sample.html);
  const std::string html{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(sample.checks, 7);
  EXPECT_EQ(countOf(html, "<tr class=\"pass\">") + countOf(html, "<tr class=\"fail\">"), 7u);
  EXPECT_EQ(countOf(html, "<tr class=\"fail\">"), static_cast<std::size_t>(sample.failedChecks));
  EXPECT_EQ(countOf(html, "<figure class=\"figure\">"), 2u);
  EXPECT_EQ(countOf(html, "<video controls"), 1u);
  EXPECT_NE(html.find("data-duration-s=\"4\""), std::string::npos);
  EXPECT_NE(html.find(sha256HexOfFile(sample.input)), std::string::npos);
  std::filesystem::remove_all(folder);
}

// The pages of a PDF: its page objects (/Type /Page, not /Pages).
std::size_t pdfPageCount(const std::string& pdf) {
  const std::regex page("/Type\\s*/Page(?![s])");
  return static_cast<std::size_t>(std::distance(std::sregex_iterator(pdf.begin(), pdf.end(), page), std::sregex_iterator()));
}

TEST(PdfPrinter, ChromiumPrintsTheReportToAPdfWithPages) {
  ASSERT_TRUE(findChromium().has_value()) << "no Chromium: scripts/install-deps.sh installs Debian's chromium";
  // The sample report, in a folder whose name needs percent-encoding in a file: URL.
  const std::filesystem::path folder = scratch("pdf with space #1");
  const test::SampleReport sample = test::writeSampleReport(folder);
  printHtmlToPdf(sample.html, folder / "report.pdf");
  std::ifstream in(folder / "report.pdf", std::ios::binary);
  const std::string pdf{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_GE(pdfPageCount(pdf), 3u) << "seven checks, two figures and four tables on A4";
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }

  try {
    printHtmlToPdf(folder / "missing.html", folder / "missing.pdf");
    FAIL() << "a missing page was printed";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("missing.html' to PDF: no such file"), std::string::npos) << error.what();
  }
  ::setenv("BUOYSIM_CHROMIUM", (folder / "no-such-chromium").c_str(), 1);
  EXPECT_FALSE(findChromium().has_value());
  EXPECT_THROW(printHtmlToPdf(sample.html, folder / "other.pdf"), std::runtime_error);
  ::unsetenv("BUOYSIM_CHROMIUM");
  EXPECT_FALSE(std::filesystem::exists(folder / "other.pdf"));
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace buoysim
