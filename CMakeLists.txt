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

add_subdirectory(src/core)
add_subdirectory(src/scene)
add_subdirectory(src/io)
add_subdirectory(src/colour)
add_subdirectory(src/video)
add_subdirectory(src/render)
add_subdirectory(src/plot)
add_subdirectory(src/report)
add_subdirectory(src/analysis)
add_subdirectory(src/app)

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
