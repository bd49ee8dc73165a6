// The report document's stylesheet, written inline into its <head>: system fonts only (DejaVu
// on Debian, the platform's sans-serif elsewhere), no web fonts, nothing fetched. A readable
// column, tables with tabular figures, pass and fail in colour and in words, figures scaled to
// the column, and a print layout (A4, no video, no contents line) for the PDF.
#pragma once

#include <string_view>

namespace buoysim {

std::string_view reportStylesheet();

}  // namespace buoysim
