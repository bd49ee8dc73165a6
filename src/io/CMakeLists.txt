# Output files: atomic writes, CSV in the project's convention, VTK XML (zlib-compressed).
find_package(ZLIB REQUIRED)
add_library(buoysim_io STATIC
  atomic_file.cpp
  csv_writer.cpp
  vtk_xml_writer.cpp
)
target_include_directories(buoysim_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_io PUBLIC fmt::fmt PRIVATE ZLIB::ZLIB buoysim_options)
buoysim_cold_library(buoysim_io)
