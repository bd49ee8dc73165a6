# The Python module's tests (pytest, python3-numpy; python3-vtk9 for the ParaView read-back),
# one ctest entry per file so that they run in parallel, each with the build tree's module on
# PYTHONPATH and the CLI in BUOYSIM_BINARY for the comparisons.
set(BUOYSIM_PYTHON_TESTS test_scene test_simulate test_threads_and_interrupts test_vtk_export test_study
                          test_readme_example test_install test_fit test_assess)
foreach(test ${BUOYSIM_PYTHON_TESTS})
  if(BUOYSIM_PYTHON_FOUND)
    add_test(NAME python.${test}
             COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/${test}.py -q -p no:cacheprovider
                     --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest_${test}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${test} PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;BUOYSIM_BINARY=$<TARGET_FILE:buoysim>;BUOYSIM_BUILD_DIR=${PROJECT_BINARY_DIR}"
                         TIMEOUT 600)
  else()
    # Configured without pybind11 or Python's headers (or sanitized): reported as skipped, not failed.
    add_test(NAME python.${test} COMMAND ${CMAKE_COMMAND} -E echo "skipped: no Python module in this build (pybind11-dev, python3-dev; not sanitized)")
    set_tests_properties(python.${test} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
  endif()
endforeach()
