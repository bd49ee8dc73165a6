# Computations on plain numbers (no core, no plotting): the watch circle.
buoysim_add_test(analysis_tests
  test_watch_circle.cpp
)
target_link_libraries(analysis_tests PRIVATE buoysim_analysis_base)
