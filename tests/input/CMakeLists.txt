# Input: axis curves, keyboard, mixer and mapping file (pure logic), the SDL device layer with
# SDL virtual joysticks (no display, no /dev/input needed), and the input thread (run under TSan
# in the tsan preset).
file(GLOB INPUT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(SDL2 REQUIRED)
add_executable(input_tests ${INPUT_TEST_SOURCES})
target_link_libraries(input_tests PRIVATE flightsim_input SDL2::SDL2 GTest::gtest_main flightsim_options)
target_compile_definitions(input_tests PRIVATE
  FLIGHTSIM_INPUT_CORPUS_DIR="${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/input_mapping"
  FLIGHTSIM_INPUT_DOC="${CMAKE_SOURCE_DIR}/docs/input.md")

gtest_discover_tests(input_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "input" TIMEOUT 120)

# The mapping reader's fuzz corpus, replayed in every build (as tests/fuzz does for its targets).
# Remove these lines once tests/fuzz/CMakeLists.txt lists input_mapping among its targets.
add_executable(input_mapping_replay ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_input_mapping.cpp
               ${CMAKE_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
target_include_directories(input_mapping_replay PRIVATE ${CMAKE_SOURCE_DIR}/tests/fuzz)
target_link_libraries(input_mapping_replay PRIVATE flightsim_input_core flightsim_options)
add_test(NAME input_mapping_corpus_replay
         COMMAND input_mapping_replay ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/input_mapping)
set_tests_properties(input_mapping_corpus_replay PROPERTIES LABELS "input;fuzz" TIMEOUT 120)
