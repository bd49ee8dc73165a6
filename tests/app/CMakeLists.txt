buoysim_add_test(test_simulate test_simulate.cpp)
target_link_libraries(test_simulate PRIVATE buoysim_app)

# The command line as a user meets it: the real binary, its exit codes, its messages, the
# files it leaves, signals and full disks.
add_library(buoysim_process_runner STATIC process_runner.cpp)
target_link_libraries(buoysim_process_runner PUBLIC GTest::gtest PRIVATE buoysim_options)
target_compile_definitions(buoysim_process_runner PRIVATE BUOYSIM_EXE="$<TARGET_FILE:buoysim>")

buoysim_add_test(test_cli
  test_check_command.cpp
  test_duration_option.cpp
  test_output_safety.cpp
  test_run_failures.cpp
  test_malformed_scenes.cpp
)
target_link_libraries(test_cli PRIVATE buoysim_process_runner buoysim_app)
target_compile_definitions(test_cli PRIVATE BUOYSIM_MALFORMED_DIR="${PROJECT_SOURCE_DIR}/tests/scene/malformed")
add_dependencies(test_cli buoysim)

# Longer runs of the real binary, kept out of test_cli because CI runs test_cli under the
# sanitizers too, where these would spend minutes in OSMesa, x264 and fsync: a rendered
# video stopped by a signal and read back with FFmpeg, videos whose run fails on a full
# disk or is shortened by --duration, the video's colour bar, and a sweep of 400 runs; a small
# assessment, interrupted and resumed.
pkg_check_modules(APP_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
buoysim_add_test(test_cli_video test_interrupted_render.cpp test_failed_video.cpp test_shortened_video.cpp
  test_render_external.cpp test_video_colour_scale.cpp test_assess_command.cpp
  ${PROJECT_SOURCE_DIR}/tests/render/mp4_probe.cpp)
target_link_libraries(test_cli_video PRIVATE buoysim_process_runner PkgConfig::APP_TEST_FFMPEG buoysim_plot
                      nlohmann_json::nlohmann_json fmt::fmt)
add_dependencies(test_cli_video buoysim)

buoysim_add_test(test_cli_load test_sweep_load.cpp)
target_link_libraries(test_cli_load PRIVATE buoysim_process_runner buoysim_plot nlohmann_json::nlohmann_json)
add_dependencies(test_cli_load buoysim)

# `buoysim fit`: the objective, synthetic identifications, sensitivities and constraints on
# short coarse runs (the library), and the command's refusals and resume (the binary).
buoysim_add_test(test_fit test_fit.cpp)
target_link_libraries(test_fit PRIVATE buoysim_study_fit)
buoysim_add_test(test_fit_command test_fit_command.cpp)
target_link_libraries(test_fit_command PRIVATE buoysim_process_runner nlohmann_json::nlohmann_json)
add_dependencies(test_fit_command buoysim)
