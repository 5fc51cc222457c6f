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
