cmake_minimum_required(VERSION 3.22)
project(flightsim VERSION 0.1.0 DESCRIPTION "Desktop flight simulator with a validated flight dynamics model"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(FLIGHTSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FLIGHTSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FLIGHTSIM_BUILD_GUI "Build the scene (OSG), input (SDL2) and desktop (Qt) parts" ON)
# The OSG scene and its renderer are single-threaded: the tsan preset leaves them out (they are the
# heaviest part of the build, and llvmpipe's own threads are not instrumented anyway).
option(FLIGHTSIM_BUILD_SCENE "Build the OSG scene and the offscreen renderer (with FLIGHTSIM_BUILD_GUI)" ON)
# The test programs of single-threaded code (the FDM's, the command line's, the instruments'): the
# tsan preset leaves them out, as ThreadSanitizer has nothing to check in them.
option(FLIGHTSIM_BUILD_SEQUENTIAL_TESTS "Build the test programs of single-threaded code" ON)
option(FLIGHTSIM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(FLIGHTSIM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address;undefined or thread")
set(FLIGHTSIM_REFDATA_DIR "${CMAKE_SOURCE_DIR}/../shared/refdata" CACHE PATH
    "External reference data (NASA check cases, atmosphere tables, ...), never copied into the project")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/ProjectOptions.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(fdm)
add_subdirectory(app/paths)  # before gui and app: both find their resources through it
if(FLIGHTSIM_BUILD_GUI)
  add_subdirectory(gui)  # before app: flightsim links what of it exists
endif()
add_subdirectory(app)
add_subdirectory(packaging)  # install rules and the Debian package (after the programs)

if(FLIGHTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLIGHTSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
