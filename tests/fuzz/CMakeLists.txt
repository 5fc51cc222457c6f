# Fuzz targets for the two XML readers (vehicle and scenario files), see README.md.
#  - Every build: replay_<target> = the target + replay_main.cpp, and a ctest test
#    fuzz_replay_<target> (label "fuzz") that runs it over corpus/<target>/ (the seeds and every
#    input that ever crashed a reader). Under the asan preset these run with ASan + UBSan.
#  - FLIGHTSIM_FUZZ=ON (clang only): the libFuzzer programs fuzz_<target>, with fdm itself
#    instrumented for coverage, ASan and UBSan.
set(FLIGHTSIM_FUZZ_TARGETS vehicle scenario recording)
# The library each target exercises (fdm_record carries fdm).
set(_fuzz_lib_vehicle fdm)
set(_fuzz_lib_scenario fdm)
set(_fuzz_lib_recording fdm_record)

if(FLIGHTSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLIGHTSIM_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(_fuzz_san address,undefined)
  # Instrument the library under test; whatever links fdm must then link the sanitizer runtimes.
  target_compile_options(fdm PRIVATE -fsanitize=fuzzer-no-link,${_fuzz_san} -fno-omit-frame-pointer
                         -fno-sanitize-recover=all)
  target_link_options(fdm INTERFACE -fsanitize=${_fuzz_san})
  foreach(lib fdm_rt fdm_record)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,${_fuzz_san} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all)
  endforeach()
endif()

foreach(t IN LISTS FLIGHTSIM_FUZZ_TARGETS)
  add_executable(replay_${t} fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(replay_${t} PRIVATE ${_fuzz_lib_${t}} flightsim_options)
  add_test(NAME fuzz_replay_${t} COMMAND replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz_replay_${t} PROPERTIES LABELS "fuzz" TIMEOUT 300)

  if(FLIGHTSIM_FUZZ)
    target_compile_options(replay_${t} PRIVATE -fsanitize=${_fuzz_san} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all)
    target_link_options(replay_${t} PRIVATE -fsanitize=${_fuzz_san})

    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${_fuzz_lib_${t}} flightsim_options)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,${_fuzz_san} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,${_fuzz_san})
  endif()
endforeach()

# The scene's visual.xml reader (gui/scene): its one source compiled into the target, so that it
# is instrumented with the target and the rest of the scene (OSG) is not linked. Not under
# FLIGHTSIM_HEADLESS, which builds no scene.
if(TARGET flightsim_scene)
  set(_visual_sources fuzz_visual.cpp ${PROJECT_SOURCE_DIR}/gui/scene/src/aircraft_visual.cpp)
  add_executable(replay_visual ${_visual_sources} replay_main.cpp)
  target_include_directories(replay_visual PRIVATE ${PROJECT_SOURCE_DIR}/gui/scene/include)
  target_link_libraries(replay_visual PRIVATE fdm flightsim_osg tinyxml2::tinyxml2 flightsim_options)
  add_test(NAME fuzz_replay_visual COMMAND replay_visual ${CMAKE_CURRENT_SOURCE_DIR}/corpus/visual)
  set_tests_properties(fuzz_replay_visual PROPERTIES LABELS "fuzz" TIMEOUT 300)
  if(FLIGHTSIM_FUZZ)
    target_compile_options(replay_visual PRIVATE -fsanitize=${_fuzz_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(replay_visual PRIVATE -fsanitize=${_fuzz_san})
    add_executable(fuzz_visual ${_visual_sources})
    target_include_directories(fuzz_visual PRIVATE ${PROJECT_SOURCE_DIR}/gui/scene/include)
    target_link_libraries(fuzz_visual PRIVATE fdm flightsim_osg tinyxml2::tinyxml2 flightsim_options)
    target_compile_options(fuzz_visual PRIVATE -fsanitize=fuzzer,${_fuzz_san} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all)
    target_link_options(fuzz_visual PRIVATE -fsanitize=fuzzer,${_fuzz_san})
  endif()
endif()
