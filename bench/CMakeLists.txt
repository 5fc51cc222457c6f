# Google Benchmark programs (docs/performance.md). Timing lives here, never in the tests.
find_package(benchmark REQUIRED)

add_executable(flightsim_bench
  bench_atmosphere.cpp
  bench_geodesy.cpp
  bench_rk4.cpp
  bench_fdm.cpp
  bench_c172.cpp
  bench_r44.cpp)
target_link_libraries(flightsim_bench PRIVATE fdm benchmark::benchmark_main flightsim_options)
flightsim_link_fdm_optimized(flightsim_bench)  # the step as `flightsim` has it
target_compile_definitions(flightsim_bench PRIVATE FLIGHTSIM_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

# Fixed-count stepping for callgrind's instructions per step (docs/performance.md).
add_executable(flightsim_step_profile step_profile.cpp)
target_link_libraries(flightsim_step_profile PRIVATE fdm flightsim_options)
flightsim_link_fdm_optimized(flightsim_step_profile)
target_compile_definitions(flightsim_step_profile PRIVATE FLIGHTSIM_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
