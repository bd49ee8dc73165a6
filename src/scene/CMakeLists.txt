# Scene files: YAML parsing, the field tables, validation messages, --set overrides, JSON.
add_library(buoysim_scene STATIC
  scene_error.cpp
  suggest.cpp
  scalar_parse.cpp
  key_path.cpp
  read_log.cpp
  tree_reader.cpp
  scene_overrides.cpp
  scene_validation.cpp
  scene_json.cpp
  yaml_documents.cpp
  yaml_file.cpp
  scene_loader.cpp
  data_table_file.cpp
  wave_table_file.cpp
  top_table_file.cpp
)
target_include_directories(buoysim_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_scene
  PUBLIC buoysim_core yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE buoysim_analysis_base buoysim_options)  # the standard T-N curves' names
buoysim_cold_library(buoysim_scene)
