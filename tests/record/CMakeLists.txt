# Flight recording (tests/record/*.cpp): format, reader, recorder thread, re-simulation, replay,
# command-line functions and exports. Label "record"; also run under the asan and tsan presets.
find_package(tinyxml2 CONFIG REQUIRED)
file(GLOB RECORD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(record_tests ${RECORD_TEST_SOURCES})
target_include_directories(record_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/rt)
target_link_libraries(record_tests PRIVATE test_support fdm_record GTest::gtest_main tinyxml2::tinyxml2 flightsim_options)

# The command-line functions (app/record_cli.cpp): from flightsim_cli once app/CMakeLists.txt
# builds them into it, until then from a library of their own here.
get_target_property(_cli_sources flightsim_cli SOURCES)
if("record_cli.cpp" IN_LIST _cli_sources)
  target_link_libraries(record_tests PRIVATE flightsim_cli)
else()
  add_library(record_cli_for_tests STATIC ${CMAKE_SOURCE_DIR}/app/record_cli.cpp ${CMAKE_SOURCE_DIR}/app/csv.cpp)
  target_include_directories(record_cli_for_tests PUBLIC ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(record_cli_for_tests PUBLIC fdm_record PRIVATE flightsim_options)
  target_link_libraries(record_tests PRIVATE record_cli_for_tests)
endif()
gtest_discover_tests(record_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "record" TIMEOUT 120)

# The process the SIGKILL test starts and kills (a separate program: no fork of a threaded test).
add_executable(record_kill_child child/kill_child.cpp)
target_include_directories(record_kill_child PRIVATE ${CMAKE_SOURCE_DIR}/tests/rt)
target_link_libraries(record_kill_child PRIVATE fdm_record flightsim_options)
add_dependencies(record_tests record_kill_child)
target_compile_definitions(record_tests PRIVATE FLIGHTSIM_KILL_CHILD="$<TARGET_FILE:record_kill_child>")

# Benchmark of the recording costs (docs/recording.md). Beside its tests until bench/ takes it.
if(FLIGHTSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_recording bench/bench_recording.cpp)
  target_link_libraries(bench_recording PRIVATE fdm_record benchmark::benchmark_main flightsim_options)
  target_compile_definitions(bench_recording PRIVATE FLIGHTSIM_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
endif()
