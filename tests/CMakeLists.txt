# One test executable per area; every test is registered with ctest.
function(buoysim_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE buoysim_options GTest::gtest_main)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(plot)
add_subdirectory(figures)
