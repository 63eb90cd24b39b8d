cmake_minimum_required(VERSION 3.25)
project(magsim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the speed targets in bench/ are defined for this build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MAGSIM_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(MAGSIM_WITH_MPI "Build the MPI Monte Carlo driver (OpenMPI)" OFF)
option(MAGSIM_BUILD_TESTS "Build the unit tests" ON)
option(MAGSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MAGSIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MAGSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; coverage-instruments all code)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(MAGSIM_NATIVE)
  add_compile_options(-march=native)
endif()
if(MAGSIM_SANITIZE)
  # Any UBSan report fails the test or fuzz run (no recovery), like an ASan report.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MAGSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MAGSIM_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback from every library the targets call, not only from the target files.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

# GeographicLib is a comparator for benchmarks and tests only, never linked into magsim itself.
# Debian ships a find module instead of a package config; wrap it in an imported target.
if(MAGSIM_BUILD_TESTS OR MAGSIM_BUILD_BENCH)
  list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
  find_package(GeographicLib REQUIRED)
  if(NOT TARGET GeographicLib::GeographicLib)
    add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
    target_link_libraries(GeographicLib::GeographicLib INTERFACE ${GeographicLib_LIBRARIES})
    target_include_directories(GeographicLib::GeographicLib INTERFACE ${GeographicLib_INCLUDE_DIRS})
  endif()
endif()

# The Python module (python/, docs/python.md): built when Debian's pybind11-dev is found, for
# /usr/bin/python3 (MAGSIM_PYTHON_EXECUTABLE names another interpreter). A Python extension is a shared
# object, so every library it links is then compiled as position-independent code;
# -fno-semantic-interposition keeps the calls between them as direct (and inlinable) as in the
# executable's position-independent build. Not with the sanitizers or libFuzzer, whose runtimes a
# python3 process does not load.
option(MAGSIM_PYTHON "Build the Python module (needs pybind11-dev; off when it is not found)" ON)
set(MAGSIM_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the Python module is built for")
set(MAGSIM_PYTHON_ENABLED OFF)
if(MAGSIM_PYTHON AND (MAGSIM_SANITIZE OR MAGSIM_FUZZ))
  message(STATUS "magsim: the Python module is not built with MAGSIM_SANITIZE or MAGSIM_FUZZ")
elseif(MAGSIM_PYTHON)
  set(Python_EXECUTABLE ${MAGSIM_PYTHON_EXECUTABLE})
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(MAGSIM_PYTHON_ENABLED ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      add_compile_options(-fno-semantic-interposition)
    endif()
  else()
    message(STATUS "magsim: pybind11 not found (apt-get install pybind11-dev); the Python module is not built")
  endif()
endif()

# Where the coefficient files are looked for when neither --data-dir nor MAGSIM_DATA_DIR is given.
set(MAGSIM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(fieldmodels)
add_subdirectory(orbits)
add_subdirectory(environment)
add_subdirectory(dynamics)
add_subdirectory(sensors)
add_subdirectory(estimation)
add_subdirectory(control)
add_subdirectory(sim)

# `cmake --install build --prefix P`: P/bin/magsim (sim/CMakeLists.txt), the coefficient files in
# P/share/magsim/data/ (found by the binary relative to itself, so a moved prefix still works), and
# the example configurations and plot scripts in P/share/magsim/.
install(DIRECTORY data/ DESTINATION share/magsim/data)
install(DIRECTORY configs/ DESTINATION share/magsim/configs)
install(PROGRAMS scripts/plot_run.py scripts/plot_study.py scripts/plot_mc.py DESTINATION share/magsim/scripts)

if(MAGSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# After enable_testing(): its pytest and example cases are CTest cases.
if(MAGSIM_PYTHON_ENABLED)
  add_subdirectory(python)
endif()

if(MAGSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
