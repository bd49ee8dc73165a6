buoysim_add_test(test_assessment_file test_assessment_file.cpp)
target_link_libraries(test_assessment_file PRIVATE buoysim_study_assessment)

# The assessment's report in a real browser (tests/report/report_browser_check.py): the real
# binary's report of a small assessment, loaded by headless Chromium; the screenshot stays in
# artefacts/.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter)
if(BUOYSIM_SANITIZE OR BUOYSIM_FUZZ)
  add_test(NAME assess.browser COMMAND ${CMAKE_COMMAND} -E echo "skipped: not in a sanitizer or fuzz build")
  set_tests_properties(assess.browser PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
elseif(Python3_Interpreter_FOUND)
  add_test(NAME assess.browser
           COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/test_assess_report_browser.py -q
                   -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest_browser
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(assess.browser PROPERTIES
                       ENVIRONMENT "BUOYSIM_EXE=$<TARGET_FILE:buoysim>;BUOYSIM_ASSESS_ARTEFACTS=${CMAKE_CURRENT_BINARY_DIR}/artefacts"
                       TIMEOUT 300)
endif()
