find_package(GTest REQUIRED)
include(GoogleTest)

if(NOT EXISTS "${FLIGHTSIM_REFDATA_DIR}/README.md")
  message(FATAL_ERROR "Reference data not found at FLIGHTSIM_REFDATA_DIR=${FLIGHTSIM_REFDATA_DIR}: "
                      "the tests need ../shared/refdata beside the clone.")
endif()

# The test programs themselves at -O1 in the optimised builds: they compile in two thirds of the
# time, and the code under test keeps the build's own optimisation (the libraries are built
# elsewhere). GCC changes no floating-point result between -O levels without -ffast-math.
add_compile_options($<$<CONFIG:Release>:-O1>)

# Support code shared by the test programs: reading the reference CSV files.
add_library(test_support STATIC support/refdata.cpp support/c172_propulsion.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC fdm GTest::gtest PRIVATE flightsim_options)
target_compile_definitions(test_support PUBLIC
  FLIGHTSIM_REFDATA_DIR="${FLIGHTSIM_REFDATA_DIR}"
  FLIGHTSIM_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
  FLIGHTSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# One program for the FDM unit and validation tests (tests/fdm/*.cpp).
if(FLIGHTSIM_BUILD_SEQUENTIAL_TESTS)
  file(GLOB FDM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fdm/*.cpp)
  add_executable(fdm_tests ${FDM_TEST_SOURCES})
  target_link_libraries(fdm_tests PRIVATE test_support fdm GTest::gtest_main flightsim_options)
  gtest_discover_tests(fdm_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "fdm")
endif()

# The real-time runtime: pacing with an injected clock, the lock-free channels, the FDM thread
# (tests/rt/*.cpp). Also run under the tsan preset.
file(GLOB RT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rt/*.cpp)
if(RT_TEST_SOURCES)
  add_executable(rt_tests ${RT_TEST_SOURCES})
  target_link_libraries(rt_tests PRIVATE test_support fdm_rt GTest::gtest_main flightsim_options)
  # RUN_SERIAL: some of these pace the FDM thread by the wall clock, which a test running beside
  # them on the same cores would slow (ctest runs the others in parallel).
  gtest_discover_tests(rt_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "rt" TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# The command-line interface (tests/cli/*.cpp).
if(FLIGHTSIM_BUILD_SEQUENTIAL_TESTS)
  file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(cli_tests ${CLI_TEST_SOURCES})
  target_link_libraries(cli_tests PRIVATE test_support flightsim_cli flightsim_paths GTest::gtest_main
                        flightsim_options)
  # The shipped program, to compare its flights with the library's (Cli.TheShippedProgram...).
  target_compile_definitions(cli_tests PRIVATE FLIGHTSIM_PROGRAM="$<TARGET_FILE:flightsim>")
  add_dependencies(cli_tests flightsim)
  gtest_discover_tests(cli_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "cli")
endif()

# Suites of the other parts, each in its own folder with its own CMakeLists.txt.
foreach(part record scene input instruments controls window packaging)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    if((part STREQUAL "scene" OR part STREQUAL "window" OR part STREQUAL "packaging") AND NOT FLIGHTSIM_BUILD_SCENE)
      continue()
    endif()
    if(part STREQUAL "instruments" AND NOT FLIGHTSIM_BUILD_SEQUENTIAL_TESTS)
      continue()
    endif()
    if(part STREQUAL "packaging" AND FLIGHTSIM_SANITIZE)  # only a release build is packaged
      continue()
    endif()
    if(part STREQUAL "record" OR FLIGHTSIM_BUILD_GUI)
      add_subdirectory(${part})
    endif()
  endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt AND (FLIGHTSIM_BUILD_SEQUENTIAL_TESTS OR FLIGHTSIM_FUZZ))
  add_subdirectory(fuzz)
endif()
