buoysim_add_test(test_simulate test_simulate.cpp)
target_link_libraries(test_simulate PRIVATE buoysim_app)

# The command line as a user meets it: the real binary, its exit codes, its messages, the
# files it leaves, signals and full disks.
add_library(buoysim_process_runner STATIC process_runner.cpp)
target_link_libraries(buoysim_process_runner PUBLIC GTest::gtest PRIVATE buoysim_options)
target_compile_definitions(buoysim_process_runner PRIVATE BUOYSIM_EXE="$<TARGET_FILE:buoysim>")

buoysim_add_test(test_cli
  test_check_command.cpp
  test_output_safety.cpp
  test_run_failures.cpp
  test_malformed_scenes.cpp
)
target_link_libraries(test_cli PRIVATE buoysim_process_runner buoysim_app)
target_compile_definitions(test_cli PRIVATE BUOYSIM_MALFORMED_DIR="${PROJECT_SOURCE_DIR}/tests/scene/malformed")
add_dependencies(test_cli buoysim)
