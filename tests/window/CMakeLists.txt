# Window tests (label "window"), built with the scene (not under the tsan preset).
#  window_core_tests: the window's command lines, flight setups as scenario files (read back by
#    the FDM's own reader), the hand-over of the start's controls, the status texts. No Qt, no X.
#  window_tests: the main window itself. Its GL view needs Qt's xcb platform (a GL widget crashes on
#    offscreen: platform notes section 4), so ctest runs the program, also for test discovery,
#    through xvfb.sh (xvfb-run at 1280x720x24); without xcb the tests skip.
add_executable(window_core_tests test_window_core.cpp test_units.cpp)
target_link_libraries(window_core_tests PRIVATE flightsim_window_core test_support GTest::gtest_main flightsim_options)
gtest_discover_tests(window_core_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "window")

find_package(Qt6 REQUIRED COMPONENTS Test)
find_package(SDL2 REQUIRED)
add_executable(window_tests test_window.cpp test_window_replay.cpp test_window_settings.cpp test_new_flight_dialog.cpp
                            test_window_keys.cpp test_window_mouse.cpp test_window_native.cpp test_window_terrain.cpp
                            window_fixture.cpp)
# The keys test reads the README's table of the window's keys.
target_compile_definitions(window_tests PRIVATE FLIGHTSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(window_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/input)  # virtual_device.h
target_link_libraries(window_tests PRIVATE flightsim_window flightsim_paths Qt6::Test SDL2::SDL2 GTest::gtest flightsim_options)
set_target_properties(window_tests PROPERTIES CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_SOURCE_DIR}/xvfb.sh)
# Mesa (llvmpipe, GLX), fontconfig and Qt's platform plugin keep global state they never free.
gtest_discover_tests(window_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "window" TIMEOUT 120 RUN_SERIAL TRUE
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_window.supp")
