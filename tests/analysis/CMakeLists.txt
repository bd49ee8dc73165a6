# Computations on plain numbers (no core, no plotting): the watch circle, the profiles' plane,
# round numbers; rainflow counting, T-N curves and Miner's damage; a design assessment's checks.
buoysim_add_test(analysis_tests
  test_watch_circle.cpp
  test_profile_plane.cpp
  test_round_numbers.cpp
  test_rainflow.cpp
  test_fatigue_damage.cpp
  test_design_checks.cpp
)
target_link_libraries(analysis_tests PRIVATE buoysim_analysis_base)
buoysim_add_test(test_extreme_statistics test_extreme_statistics.cpp)
target_link_libraries(test_extreme_statistics PRIVATE buoysim_analysis_base)
# The time window's one rule and the frame collectors over it (with core's Frame), and the
# design checks' record of a run.
buoysim_add_test(test_time_window test_time_window.cpp test_mooring_recorder.cpp)
target_link_libraries(test_time_window PRIVATE buoysim_analysis)
# The maxima per whole period of a periodic excitation, and a prescribed top's period.
buoysim_add_test(test_cycle_maxima test_cycle_maxima.cpp)
target_link_libraries(test_cycle_maxima PRIVATE buoysim_analysis)
