# libFuzzer target of the scene loader: any bytes must become a scene or a SceneError.
add_executable(fuzz_scene_loader fuzz_scene_loader.cpp)
target_link_libraries(fuzz_scene_loader PRIVATE buoysim_scene buoysim_core buoysim_options)
target_link_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer)
set_target_properties(fuzz_scene_loader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
