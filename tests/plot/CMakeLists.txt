buoysim_add_test(plot_tests
  test_csv_table.cpp
  test_profile_figure.cpp
  test_tension_profile_figure.cpp
  test_timeseries_range_figures.cpp
  test_sensitivity_figure.cpp
  test_comparison_table.cpp
  test_report_panels.cpp
  test_concurrent_figures.cpp
)
target_link_libraries(plot_tests PRIVATE buoysim_plot)
