# Scene tests (label "scene"): the heightfield terrain (no GL), and small offscreen renders with
# OSMesa: horizon geometry, the runway ahead, terrain drawn = terrain felt, shader errors, goldens.
add_executable(heightfield_tests test_heightfield_terrain.cpp)
target_link_libraries(heightfield_tests PRIVATE fdm GTest::gtest_main flightsim_options)
gtest_discover_tests(heightfield_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "scene")

# The render tests are not built under TSan: the scene is single-threaded, and OSMesa's
# llvmpipe worker threads are not instrumented (TSan would only see the one thread that is ours,
# at a cost of minutes per frame).
if(NOT FLIGHTSIM_SANITIZE STREQUAL "thread")
  file(GLOB SCENE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_render_*.cpp)
  add_executable(scene_tests ${SCENE_TEST_SOURCES} render_fixture.cpp)
  # OSMesa first in the link line (platform notes: libOSMesa before libGL/libOpenGL).
  target_link_libraries(scene_tests PRIVATE PkgConfig::OSMESA flightsim_offscreen GTest::gtest_main flightsim_options)
  target_compile_definitions(scene_tests PRIVATE
    FLIGHTSIM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    FLIGHTSIM_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
  # libOSMesa keeps a few hundred bytes of global state it never frees (platform notes).
  gtest_discover_tests(scene_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "scene" TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp")
endif()

# Picture checks for the script tests (here and in tests/packaging): a scene or not, same or not.
add_executable(png_stats png_stats.cpp)
target_link_libraries(png_stats PRIVATE flightsim_osg flightsim_options)

# `flightsim render --replay`: a recorded flight on the downwind leg, rendered at a time, is the
# scenario's own picture at that time.
if(NOT FLIGHTSIM_SANITIZE STREQUAL "thread")
  add_test(NAME Render.AReplayAtATimeIsTheFlightAtThatTime
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_replay_test.sh $<TARGET_FILE:flightsim>
                   ${CMAKE_SOURCE_DIR}/data/scenarios/c172/downwind.xml $<TARGET_FILE:png_stats>)
  set_tests_properties(Render.AReplayAtATimeIsTheFlightAtThatTime PROPERTIES LABELS "scene" TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp")
  # The replay of an R44 recording is drawn as the R44 (the recording's aircraft folder), not as the
  # default aircraft.
  add_test(NAME Render.AReplayIsDrawnAsTheRecordingsAircraft
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_replay_aircraft_test.sh $<TARGET_FILE:flightsim>
                   ${CMAKE_SOURCE_DIR}/data $<TARGET_FILE:png_stats>)
  set_tests_properties(Render.AReplayIsDrawnAsTheRecordingsAircraft PROPERTIES LABELS "scene" TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp")
  # A scenario on a user's elevation file is drawn on that ground (PNG and .r16 alike).
  add_test(NAME Render.AUserElevationFileIsTheGroundDrawn
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_elevation_test.sh $<TARGET_FILE:flightsim>
                   ${CMAKE_SOURCE_DIR}/tests/data/elevation ${CMAKE_SOURCE_DIR}/data/scenarios/c172/runway.xml
                   $<TARGET_FILE:png_stats>)
  set_tests_properties(Render.AUserElevationFileIsTheGroundDrawn PROPERTIES LABELS "scene" TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp")
endif()
