# fdm_record: the recording format, the recorder thread, the reader, replay and re-simulation
# (docs/recording.md). Standard library and Eigen only, on top of fdm and fdm_rt.
file(GLOB FDM_RECORD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fdm_record STATIC ${FDM_RECORD_SOURCES})
target_link_libraries(fdm_record PUBLIC fdm fdm_rt PRIVATE flightsim_options)
