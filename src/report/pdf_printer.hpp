// The report printed to PDF by headless Chromium (Debian's `chromium`, installed by
// scripts/install-deps.sh): `chromium --headless --print-to-pdf`, the page's own print
// stylesheet (A4, no video), no header or footer lines. The PDF is written under a temporary
// name and renamed when Chromium has finished and the file is a PDF (io/atomic_file), so a
// PDF under the final name is always whole.
//
// Which Chromium: $BUOYSIM_CHROMIUM when set, else the first of chromium, chromium-browser,
// google-chrome, google-chrome-stable on PATH. It runs in a profile folder of its own, removed
// afterwards, with its output in a log whose last lines a failure quotes. Run as root (a
// container, CI) it needs --no-sandbox, which is then added: the page is the report itself,
// from disk, with no script and nothing fetched.
#pragma once

#include <filesystem>
#include <optional>

namespace buoysim {

struct PdfPrintOptions {
  double timeout_s = 180.0;  // Chromium is killed (with the processes it started) after this
};

// The Chromium executable that would be used, if there is one.
std::optional<std::filesystem::path> findChromium();

// Prints htmlFile (a report.html on disk) to pdfFile. Throws std::runtime_error naming the
// step that failed: no Chromium, Chromium's exit status or a time-out (with the end of its
// log), no PDF written, or the PDF that cannot be renamed into place.
void printHtmlToPdf(const std::filesystem::path& htmlFile, const std::filesystem::path& pdfFile,
                    const PdfPrintOptions& options = {});

}  // namespace buoysim
