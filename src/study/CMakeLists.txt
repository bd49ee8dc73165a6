# The work the front ends orchestrate, below both the command line (src/app) and the Python
# module (src/python): a recorded run, statics reports, sweeps on a thread pool, a run's
# figures, the video painter, the interrupt flag and the output folder's safety rules.
# (The namespace stays buoysim::app for now: the code moved here from src/app unchanged.)
add_library(buoysim_study STATIC
  ensemble_summary.cpp
  interrupt.cpp
  output_folder.cpp
  parallel_runs.cpp
  progress_bar.cpp
  recorded_run.cpp
  render_settings_from_scene.cpp
  run_duration.cpp
  run_figures.cpp
  run_recorder.cpp
  sea_run_figures.cpp
  statics_gate.cpp
  statics_report.cpp
  sweep_file.cpp
  sweep_runner.cpp
  video_painter.cpp
  video_window.cpp
  vtk_export.cpp
)
target_include_directories(buoysim_study PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_study PUBLIC buoysim_core buoysim_scene buoysim_io buoysim_render buoysim_plot
                      buoysim_report buoysim_analysis buoysim_runs fmt::fmt nlohmann_json::nlohmann_json
                      Threads::Threads PRIVATE buoysim_options)
