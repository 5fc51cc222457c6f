# The flight dynamics library: standard library, Eigen and tinyxml2 only (no Qt, OSG or SDL).
file(GLOB FDM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fdm STATIC ${FDM_SOURCES})
target_include_directories(fdm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fdm PUBLIC Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 flightsim_options)
# errno is never read: let sqrt and friends compile to single instructions on the hot path.
target_compile_options(fdm PRIVATE -fno-math-errno)
target_compile_definitions(fdm PUBLIC FLIGHTSIM_VERSION="${PROJECT_VERSION}")

# The real-time runtime: the FDM on its own thread (POSIX clocks and scheduling, std::thread).
file(GLOB FDM_RT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/rt/*.cpp)
add_library(fdm_rt STATIC ${FDM_RT_SOURCES})
target_link_libraries(fdm_rt PUBLIC fdm Threads::Threads PRIVATE flightsim_options)

# Flight recording: the recorder, its file format, replay and exports (no Qt, OSG or SDL).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/record/CMakeLists.txt)
  add_subdirectory(src/record)
endif()
