# The flight dynamics library: standard library, Eigen and tinyxml2 only (no Qt, OSG or SDL).
file(GLOB FDM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fdm STATIC ${FDM_SOURCES})
target_include_directories(fdm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fdm PUBLIC Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 flightsim_options)
# errno is never read: let sqrt and friends compile to single instructions on the hot path.
target_compile_options(fdm PRIVATE -fno-math-errno)
target_compile_definitions(fdm PUBLIC FLIGHTSIM_VERSION="${PROJECT_VERSION}")
# Link-time optimization in Release builds: a step crosses some forty small functions in twenty
# files (the surfaces, tables, engine, propeller, rotor, equations of motion), and only the linker
# sees them all to inline across them: 3-10 % fewer instructions per RK4 step, the same bits
# (docs/performance.md, "Link-time optimization"; Cli.TheShippedProgramFliesTheSameBits...). The objects are fat (the intermediate language
# and ordinary code): the programs that fly, `flightsim` and the step benchmarks, say so with
# flightsim_link_fdm_optimized() and have the library compiled again at their link, about 25 s
# each here; every other program (the tests' twenty-one) links the ordinary code in a second or two.
# -Werror at that link, as at compile time: the link is where a warning in the library now appears.
option(FLIGHTSIM_LTO "Link-time optimization of the fdm library into the programs that fly (Release)" ON)
if(FLIGHTSIM_LTO AND NOT FLIGHTSIM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT _fdm_ipo OUTPUT _fdm_ipo_why LANGUAGES CXX)
  if(_fdm_ipo)
    target_compile_options(fdm PRIVATE $<$<CONFIG:Release>:-flto=auto -ffat-lto-objects>)
    set(_lto_link $<BOOL:$<TARGET_PROPERTY:FLIGHTSIM_LINK_FDM_OPTIMIZED>>)
    target_link_options(fdm INTERFACE $<$<CONFIG:Release>:$<IF:${_lto_link},-flto=auto;-Werror,-fno-lto>>)
  else()
    message(STATUS "fdm: no link-time optimization (${_fdm_ipo_why})")
  endif()
endif()

# The real-time runtime: the FDM on its own thread (POSIX clocks and scheduling, std::thread).
file(GLOB FDM_RT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/rt/*.cpp)
add_library(fdm_rt STATIC ${FDM_RT_SOURCES})
target_link_libraries(fdm_rt PUBLIC fdm Threads::Threads PRIVATE flightsim_options)

# Flight recording: the recorder, its file format, replay and exports (no Qt, OSG or SDL).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/record/CMakeLists.txt)
  add_subdirectory(src/record)
endif()
