# `buoysim figures --paper`: the paper's sweeps and Table 1 cases run together, and its
# figures and tables drawn against Driscoll & Nahon (1996)'s numbers.
add_library(buoysim_study_paper STATIC
  paper_figures.cpp
  paper_reference.cpp
)
target_include_directories(buoysim_study_paper PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_study_paper PUBLIC buoysim_study fmt::fmt PRIVATE buoysim_options)
buoysim_cold_library(buoysim_study_paper)
