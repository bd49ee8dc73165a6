cmake_minimum_required(VERSION 3.22)
project(buoysim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUOYSIM_WERROR "Treat warnings as errors" OFF)
option(BUOYSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BUOYSIM_TESTS "Build the tests" ON)
option(BUOYSIM_BENCH "Build the benchmarks" ON)
option(BUOYSIM_FUZZ "Build the libFuzzer target of the scene loader (clang only; scripts/fuzz.sh)" OFF)
option(BUOYSIM_PYTHON "Build the Python module (import buoysim) when Python 3 and pybind11 are found" ON)

# The static libraries go into the Python extension module too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings and sanitizers for the project's own targets only.
add_library(buoysim_options INTERFACE)
target_compile_options(buoysim_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(BUOYSIM_WERROR)
  target_compile_options(buoysim_options INTERFACE -Werror)
endif()
if(BUOYSIM_SANITIZE)
  target_compile_options(buoysim_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(buoysim_options INTERFACE -fsanitize=address,undefined)
endif()

# Code that runs once per run, figure or command, not once per integration step: -O2 in a
# Release build. Its template-heavy files (CLI11, nlohmann-json, yaml-cpp, the field tables)
# compile about a third faster than at -O3 and run no slower, since none of it loops hot; the
# physics (core), the renderer, the encoder and the analysis keep -O3. Neither level changes
# a floating-point result (no -ffast-math): every output stays byte-identical.
add_library(buoysim_cold_code INTERFACE)
target_compile_options(buoysim_cold_code INTERFACE $<$<CONFIG:Release>:-O2>)
# The same libraries compile in batches of files (a unity build), so that the heavy headers
# they share (CLI11, nlohmann-json, yaml-cpp, fmt, the field tables) are parsed once a batch.
option(BUOYSIM_UNITY "Compile the once-per-run libraries in unity batches (a faster build)" ON)
function(buoysim_cold_library target)
  target_link_libraries(${target} PRIVATE buoysim_cold_code)
  if(BUOYSIM_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  endif()
endfunction()

if(BUOYSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BUOYSIM_FUZZ needs clang with libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "(scripts/fuzz.sh does)")
  endif()
  # Coverage feedback for libFuzzer in every project target; the fuzz target links the driver.
  target_compile_options(buoysim_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(buoysim_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)  # header-only: boost.math interpolators (core/top_motion)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SUNDIALS REQUIRED)
# NLopt's C++ package (Debian: libnlopt-cxx-dev) for `buoysim fit`.
# Debian installs the C and the C++ packages under the same name: look in the C++ one first.
find_package(NLopt REQUIRED CONFIG HINTS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx")
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt's C++ library (NLopt::nlopt_cxx) not found: install libnlopt-cxx-dev")
endif()
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_subdirectory(src/core)
add_subdirectory(src/scene)
add_subdirectory(src/io)
add_subdirectory(src/runs)
add_subdirectory(src/colour)
add_subdirectory(src/video)
add_subdirectory(src/render)
add_subdirectory(src/plot)
add_subdirectory(src/report)
add_subdirectory(src/analysis)
add_subdirectory(src/study)
add_subdirectory(src/console)
add_subdirectory(src/app)

set(BUOYSIM_PYTHON_FOUND OFF)
if(BUOYSIM_PYTHON AND (BUOYSIM_SANITIZE OR BUOYSIM_FUZZ))
  # An instrumented extension cannot load into an uninstrumented interpreter.
  message(STATUS "buoysim: no Python module in a sanitizer or fuzz build")
elseif(BUOYSIM_PYTHON)
  # Debian's python3 by default, the one its packages (numpy, pytest, vtk9) serve, even when
  # another comes first on PATH; a virtual environment's with -DPython3_EXECUTABLE=venv/bin/python.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(BUOYSIM_PYTHON_FOUND ON)
    add_subdirectory(src/python)
  else()
    message(STATUS "buoysim: Python 3 or pybind11 not found (pybind11-dev python3-dev): no Python module")
  endif()
endif()

if(BUOYSIM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(BUOYSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(BUOYSIM_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
