# The report video layout: the 3-D view (render) with live PLplot panels (plot) beside it.
add_library(buoysim_report STATIC
  report_compositor.cpp
  report_preview.cpp
)
target_include_directories(buoysim_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_report PUBLIC buoysim_core buoysim_render buoysim_plot buoysim_analysis
                      PRIVATE buoysim_options)
buoysim_cold_library(buoysim_report)
