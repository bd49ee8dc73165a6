# The report video layout: split, composition with the plain view, the preview pass, and
# the real binary's `run --layout report` read back with FFmpeg.
pkg_check_modules(REPORT_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)

buoysim_add_test(test_report test_report_compositor.cpp)
target_link_libraries(test_report PRIVATE buoysim_report)
target_include_directories(test_report PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)

buoysim_add_test(test_report_video test_report_video.cpp ${PROJECT_SOURCE_DIR}/tests/render/mp4_probe.cpp)
target_link_libraries(test_report_video PRIVATE buoysim_process_runner PkgConfig::REPORT_TEST_FFMPEG)
target_include_directories(test_report_video PRIVATE ${PROJECT_SOURCE_DIR}/tests/render ${PROJECT_SOURCE_DIR}/tests/app)
add_dependencies(test_report_video buoysim)

# The report document: escaping, digests, inline SVG, the document's order and refusals, the
# PDF (headless Chromium), and the sample report the browser harness loads.
add_library(buoysim_sample_report STATIC sample_report.cpp)
target_link_libraries(buoysim_sample_report PUBLIC buoysim_report_document buoysim_plot buoysim_video
                      buoysim_analysis_base PRIVATE buoysim_options buoysim_cold_code)
buoysim_add_test(test_report_document test_report_document.cpp)
target_link_libraries(test_report_document PRIVATE buoysim_sample_report)

add_executable(sample_report sample_report_main.cpp)
target_link_libraries(sample_report PRIVATE buoysim_sample_report nlohmann_json::nlohmann_json buoysim_options
                      buoysim_cold_code)

# The report in a real browser: headless Chromium, driven over its DevTools pipe by
# report_browser_check.py, loads the sample report from disk (and hand-made reports that each
# break one assertion); the screenshot stays in artefacts/.
buoysim_add_browser_test(report.browser test_report_browser.py
  "BUOYSIM_SAMPLE_REPORT=$<TARGET_FILE:sample_report>;BUOYSIM_REPORT_ARTEFACTS=${CMAKE_CURRENT_BINARY_DIR}/artefacts")
