# Runs made elsewhere (MoorDyn) or earlier (buoysim's nodes.csv), read into Frames for the
# renderer.
add_library(buoysim_runs STATIC
  external_run.cpp
  moordyn_input.cpp
  moordyn_run.cpp
  nodes_csv_run.cpp
  text_table.cpp
)
target_include_directories(buoysim_runs PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_runs PUBLIC buoysim_core buoysim_scene fmt::fmt PRIVATE buoysim_options)
buoysim_cold_library(buoysim_runs)
