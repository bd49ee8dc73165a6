buoysim_add_test(figures_tests
  test_run_analysis.cpp
  test_sweep_file.cpp
  test_sweep_runs.cpp
  test_figure_outputs.cpp
  test_seed_ensemble.cpp
  test_run_control.cpp
)
target_link_libraries(figures_tests PRIVATE buoysim_app)
