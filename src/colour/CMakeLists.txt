# Colour maps shared by the figures (plot/) and the renderer (render/). Plain arithmetic:
# no GL and no PLplot, so that both libraries can link it.
add_library(buoysim_colour STATIC
  viridis.cpp
)
target_include_directories(buoysim_colour PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_colour PRIVATE buoysim_options)
