# The design assessment (buoysim assess, issue 23): the assessment file and its runs, one
# ordinary scene per condition or design storm x seed, run on the sweeps' pool with a cache of
# finished runs; the checks over them and the report document.
add_library(buoysim_study_assessment STATIC
  assessment_file.cpp
  assessment_runs.cpp
  assessment_verdicts.cpp
  assessment_report.cpp
  assessment_figures.cpp
  assessment_video.cpp
  assessment_outputs.cpp
)
target_include_directories(buoysim_study_assessment PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_study_assessment PUBLIC buoysim_study buoysim_scene buoysim_analysis buoysim_plot
                      buoysim_report_document fmt::fmt nlohmann_json::nlohmann_json PRIVATE buoysim_options)
buoysim_cold_library(buoysim_study_assessment)
