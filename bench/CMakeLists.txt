# Benchmarks: programs that print numbers (never pass/fail). Run from the project root.
# Real-time factors and convergence tables (`bench_simulation --help`), and where one run's
# steps go (`--profile`).
add_executable(bench_simulation bench_simulation.cpp convergence_table.cpp measured_run.cpp step_profile.cpp
               peak_table.cpp machine_load.cpp)
target_link_libraries(bench_simulation PRIVATE buoysim_core buoysim_scene buoysim_analysis CLI11::CLI11 fmt::fmt
                      buoysim_options)
set_target_properties(bench_simulation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Renderer and video writers, frames/s, with the encoder on its own thread and without
# (`bench_render`, `--only 1280x720`, `--layout report`, `--frames N`, `--samples DIR`).
add_executable(bench_render bench_render.cpp machine_load.cpp)
target_link_libraries(bench_render PRIVATE buoysim_render buoysim_report buoysim_options)
set_target_properties(bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# An irregular sea's kinematics: ns per node and component, batched and plain (`bench_sea`).
add_executable(bench_sea bench_sea.cpp)
target_link_libraries(bench_sea PRIVATE buoysim_core buoysim_options)
set_target_properties(bench_sea PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The assessment's steps after its runs: rainflow + Miner over the elements' records, SVG
# figures, report.html with a video, and its PDF (`bench_report --help`).
add_executable(bench_report bench_report.cpp machine_load.cpp)
target_link_libraries(bench_report PRIVATE buoysim_analysis_base buoysim_plot buoysim_report_document CLI11::CLI11
                      fmt::fmt buoysim_options)
set_target_properties(bench_report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
