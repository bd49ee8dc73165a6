# The work the front ends orchestrate, below both the command line (src/app) and the Python
# module (src/python): the one run pipeline (a RunStart past the statics gate, the run driver,
# a recorded run and its consumers), sweeps on a thread pool, a run's figures, the video
# windows and the output folder's safety rules. The front ends steer and watch it through a
# RunControl (a stop callback and a progress sink); nothing here prints or reads a
# process-wide flag. (namespace buoysim::study)
add_library(buoysim_study STATIC
  ensemble_summary.cpp
  output_folder.cpp
  parallel_runs.cpp
  peaks_between_samples.cpp
  recorded_run.cpp
  render_settings_from_scene.cpp
  run_control.cpp
  run_driver.cpp
  run_duration.cpp
  run_figures.cpp
  run_recorder.cpp
  run_start.cpp
  scene_parameters.cpp
  sea_run_figures.cpp
  statics_gate.cpp
  statics_report.cpp
  sweep_file.cpp
  sweep_grid.cpp
  sweep_runner.cpp
  video_colour_scale.cpp
  video_painter.cpp
  video_window.cpp
  vtk_export.cpp
)
target_include_directories(buoysim_study PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_study PUBLIC buoysim_core buoysim_scene buoysim_io buoysim_render buoysim_plot
                      buoysim_report buoysim_analysis buoysim_runs fmt::fmt nlohmann_json::nlohmann_json
                      Threads::Threads PRIVATE buoysim_options)

add_subdirectory(fit)
add_subdirectory(paper)
add_subdirectory(assessment)
buoysim_cold_library(buoysim_study)
