# Benchmarks: programs that print numbers (never pass/fail). Run from the project root.
add_executable(bench_simulation bench_simulation.cpp)
target_link_libraries(bench_simulation PRIVATE buoysim_core buoysim_scene buoysim_options)
set_target_properties(bench_simulation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
