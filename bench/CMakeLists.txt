# Benchmarks: programs that print numbers (never pass/fail). Run from the project root.
add_executable(bench_simulation bench_simulation.cpp)
target_link_libraries(bench_simulation PRIVATE buoysim_core buoysim_scene buoysim_options)
set_target_properties(bench_simulation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Renderer and video writers, frames/s (`bench_render`, `--only 1280x720`, `--samples DIR`).
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE buoysim_render buoysim_report buoysim_options)
set_target_properties(bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
