# The report video layout: the 3-D view (render) with live PLplot panels (plot) beside it.
add_library(buoysim_report STATIC
  report_compositor.cpp
  report_preview.cpp
)
target_include_directories(buoysim_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_report PUBLIC buoysim_core buoysim_render buoysim_plot buoysim_analysis
                      PRIVATE buoysim_options)
buoysim_cold_library(buoysim_report)

# The report document: one self-contained HTML file (inline CSS, figures as inline SVG made
# fit for it with libxml2, a video as a base64 data: URI, input files' SHA-256 with OpenSSL's
# libcrypto), written atomically, and printed to PDF by headless Chromium. Plain data in: it
# links no simulation, renderer or plotting.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(LibXml2 REQUIRED)
add_library(buoysim_report_document STATIC
  html_text.cpp
  content_digest.cpp
  svg_inline.cpp
  report_stylesheet.cpp
  report_document.cpp
  software_version.cpp
  pdf_printer.cpp
)
target_include_directories(buoysim_report_document PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(buoysim_report_document PRIVATE BUOYSIM_PROJECT_VERSION="${PROJECT_VERSION}")
target_link_libraries(buoysim_report_document PUBLIC buoysim_io
                      PRIVATE OpenSSL::Crypto LibXml2::LibXml2 fmt::fmt buoysim_options)
buoysim_cold_library(buoysim_report_document)
