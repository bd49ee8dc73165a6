# Computations on plain numbers (spans in, values out) that depend on nothing else in the
# project, so that plot/ and render/ can draw their results: the watch circle of a buoy track;
# the vertical plane the profiles are drawn in and the envelope of the profiles over a window.
# Running statistics (mean, extremes, std), spectral densities (Welch, FFTW) and extreme
# statistics of sampled signals; the maxima of a signal per cycle of a periodic excitation.
# Round numbers for scale bars and ticks (the renderer's and the figures').
# Fatigue: rainflow counting (ASTM E1049-85), T-N curves (API RP 2SK) and Miner's damage.
# A design assessment's checks (checks/): pure functions of runs' records (checks/mooring_record.hpp).
add_library(buoysim_analysis_base STATIC
  statistics.cpp
  profile_plane.cpp
  profile_envelope.cpp
  watch_circle.cpp
  spectral_density.cpp
  extreme_statistics.cpp
  cycle_maxima.cpp
  round_numbers.cpp
  rainflow.cpp
  tn_curve.cpp
  fatigue_damage.cpp
  checks/check_verdict.cpp
  checks/line_tension_check.cpp
  checks/anchor_checks.cpp
  checks/buoy_checks.cpp
  checks/fatigue_check.cpp
)
target_include_directories(buoysim_analysis_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_analysis_base PRIVATE buoysim_options PkgConfig::FFTW3 fmt::fmt)

# Over a run's frames: the frames a window of time holds (one rule, time_window.hpp), picked
# at given times (time_cursor) or kept (frame_track), and the accumulators for figures and
# sweeps: statistics per element, mean profile (in its plane), buoy track, envelope and
# tension traces; a sinker's drag, displacement and lift-off (sinker_track); the period of a
# prescribed top's periodic motion (top_motion_period). Plain data in, plain data out (no
# plotting).
add_library(buoysim_analysis STATIC
  frame_track.cpp
  time_cursor.cpp
  run_analysis.cpp
  sinker_track.cpp
  spar_track.cpp
  top_motion_period.cpp
  checks/mooring_recorder.cpp
)
target_include_directories(buoysim_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_analysis PUBLIC buoysim_analysis_base buoysim_core PRIVATE buoysim_options)
