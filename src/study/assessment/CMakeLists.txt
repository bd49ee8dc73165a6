# The design assessment (buoysim assess, issue 23): the assessment file and its runs, one
# ordinary scene per condition or design storm x seed.
add_library(buoysim_study_assessment STATIC
  assessment_file.cpp
)
target_include_directories(buoysim_study_assessment PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_study_assessment PUBLIC buoysim_scene buoysim_analysis_base fmt::fmt
                      PRIVATE buoysim_options)
buoysim_cold_library(buoysim_study_assessment)
