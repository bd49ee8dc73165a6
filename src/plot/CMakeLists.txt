# Figures and report panels drawn with PLplot (cairo drivers). Works on plain data; does
# not link the simulation core.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot cairo)

add_library(buoysim_plot STATIC
  csv_table.cpp
  figure_style.cpp
  plot_stream.cpp
  plot_axes.cpp
  plot_legend.cpp
  plot_primitives.cpp
  figure_writer.cpp
  profile_drawing.cpp
  profile_figure.cpp
  colour_scale.cpp
  tension_profile_figure.cpp
  timeseries_figure.cpp
  range_figure.cpp
  sensitivity_figure.cpp
  comparison_table.cpp
  report_panels.cpp
  watch_circle_figure.cpp
  direction_text.cpp
  direction_compass.cpp
  plan_axes.cpp
  plan_figure.cpp
  plan_inset.cpp
  curve_panel.cpp
  sea_figures.cpp
  convergence_figure.cpp
  tilt_samples.cpp
  tilt_figures.cpp
  tilt_rose_figure.cpp
)
target_include_directories(buoysim_plot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_plot PUBLIC buoysim_io buoysim_analysis_base PkgConfig::PLPLOT Threads::Threads
                      PRIVATE buoysim_colour buoysim_options fmt::fmt)
buoysim_cold_library(buoysim_plot)
