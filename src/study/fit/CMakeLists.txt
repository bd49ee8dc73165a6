# The fit engine (buoysim fit, buoysim.fit): the fit file, the cached evaluator, the NLopt
# search, the objective, the sensitivities, the report and the fitted scene.
add_library(buoysim_study_fit STATIC
  fit_evaluator.cpp
  fit_file.cpp
  fit_objective.cpp
  fit_progress.cpp
  fit_report.cpp
  fit_run.cpp
  fit_scenes.cpp
  fit_search.cpp
  fit_sensitivity.cpp
  fitted_scene.cpp
)
target_include_directories(buoysim_study_fit PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_study_fit PUBLIC buoysim_study fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE NLopt::nlopt_cxx buoysim_options)
buoysim_cold_library(buoysim_study_fit)
