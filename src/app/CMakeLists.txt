# The command line: one file per subcommand, on top of the libraries.
add_library(buoysim_app STATIC
  assess_command.cpp
  check_command.cpp
  figures_command.cpp
  fit_command.cpp
  interrupt.cpp
  render_command.cpp
  render_external.cpp
  run_printout.cpp
  video_options.cpp
  scene_options.cpp
  simulate_command.cpp
  statics_command.cpp
  sweep_command.cpp
)
target_include_directories(buoysim_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_app PUBLIC buoysim_study buoysim_study_assessment buoysim_study_fit buoysim_study_paper buoysim_console buoysim_core buoysim_scene buoysim_io buoysim_render buoysim_plot buoysim_report buoysim_analysis buoysim_runs CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json PRIVATE buoysim_options)

add_executable(buoysim main.cpp)
target_link_libraries(buoysim PRIVATE buoysim_app buoysim_options)
set_target_properties(buoysim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS buoysim RUNTIME DESTINATION bin)
buoysim_cold_library(buoysim_app)
target_link_libraries(buoysim PRIVATE buoysim_cold_code)
