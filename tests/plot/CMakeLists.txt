buoysim_add_test(plot_tests
  test_csv_table.cpp
  test_profile_figure.cpp
  test_tension_profile_figure.cpp
  test_timeseries_range_figures.cpp
  test_sensitivity_figure.cpp
  test_comparison_table.cpp
  test_report_panels.cpp
  test_concurrent_figures.cpp
  test_watch_circle_figure.cpp
  test_plan_figure.cpp
  test_tilt_figures.cpp
  test_tilt_rose_figure.cpp
)
pkg_check_modules(PLOT_TEST_STB REQUIRED IMPORTED_TARGET stb)  # reads figures' pixels back
target_link_libraries(plot_tests PRIVATE buoysim_plot PkgConfig::PLOT_TEST_STB)
