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
