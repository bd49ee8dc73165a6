# The command line: one file per subcommand, on top of the libraries.
add_library(buoysim_app STATIC
  interrupt.cpp
  progress_bar.cpp
  render_command.cpp
  run_recorder.cpp
  scene_options.cpp
  simulate_command.cpp
  statics_command.cpp
  statics_report.cpp
)
target_include_directories(buoysim_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_app PUBLIC buoysim_core buoysim_scene buoysim_io buoysim_render CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json PRIVATE buoysim_options)

add_executable(buoysim main.cpp)
target_link_libraries(buoysim PRIVATE buoysim_app buoysim_options)
set_target_properties(buoysim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
