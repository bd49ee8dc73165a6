# What the two front ends (src/app, src/python) print on a terminal alike: the progress bar
# behind study's progress sink. (namespace buoysim::console)
add_library(buoysim_console STATIC
  progress_bar.cpp
)
target_include_directories(buoysim_console PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_console PUBLIC buoysim_study fmt::fmt PRIVATE buoysim_options)
buoysim_cold_library(buoysim_console)
