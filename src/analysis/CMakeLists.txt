# Accumulators over a run's frames for figures and sweeps: statistics per element, mean
# profile, envelope and tension traces. Plain data in, plain data out (no plotting).
add_library(buoysim_analysis STATIC
  run_analysis.cpp
)
target_include_directories(buoysim_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_analysis PUBLIC buoysim_core buoysim_plot PRIVATE buoysim_options)
