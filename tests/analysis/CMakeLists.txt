# Computations on plain numbers (no core, no plotting): the watch circle, the profiles' plane.
buoysim_add_test(analysis_tests
  test_watch_circle.cpp
  test_profile_plane.cpp
)
target_link_libraries(analysis_tests PRIVATE buoysim_analysis_base)
