# One test executable per area; every test is registered with ctest.
function(buoysim_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE buoysim_options buoysim_cold_code GTest::gtest_main)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# A pytest file that loads a report in headless Chromium (tests/report/report_browser_check.py)
# as the ctest entry NAME, with ENVIRONMENT ("VAR=value;..."), run from the project root; its
# screenshots go where the environment says. Reported as skipped in the sanitizer and fuzz
# builds, which build only their own suites. Debian's python3, whose python3-pytest the
# packages install, as the top level chooses it.
function(buoysim_add_browser_test name file environment)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter)
  if(BUOYSIM_SANITIZE OR BUOYSIM_FUZZ)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "skipped: not in a sanitizer or fuzz build")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
  elseif(Python3_Interpreter_FOUND)
    add_test(NAME ${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/${file} -q -p no:cacheprovider
                     --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest_${name}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${environment}" TIMEOUT 300)
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(analysis)
add_subdirectory(colour)
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(plot)
add_subdirectory(figures)
add_subdirectory(report)
add_subdirectory(assessment)
add_subdirectory(runs)
add_subdirectory(python)
