# Flight recording (tests/record/*.cpp): format, reader, recorder thread, re-simulation, replay,
# command-line functions and exports. Label "record"; also run under the asan and tsan presets.
find_package(tinyxml2 CONFIG REQUIRED)
file(GLOB RECORD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(record_tests ${RECORD_TEST_SOURCES})
target_include_directories(record_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/rt)
target_link_libraries(record_tests PRIVATE test_support fdm_record GTest::gtest_main tinyxml2::tinyxml2 flightsim_options)

# The process the SIGKILL test starts and kills (a separate program: no fork of a threaded test).
add_executable(record_kill_child child/kill_child.cpp)
target_include_directories(record_kill_child PRIVATE ${CMAKE_SOURCE_DIR}/tests/rt)
target_link_libraries(record_kill_child PRIVATE fdm_record flightsim_options)
add_dependencies(record_tests record_kill_child)
target_compile_definitions(record_tests PRIVATE FLIGHTSIM_KILL_CHILD="$<TARGET_FILE:record_kill_child>")
