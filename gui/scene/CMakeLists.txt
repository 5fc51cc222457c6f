# The OSG scene: terrain, airfield, sky, aircraft and cameras from one fdm::rt::Snapshot. OSG only
# (no Qt, no windowing): the desktop window and the offscreen renderer both draw it.
find_package(OpenSceneGraph REQUIRED COMPONENTS osgDB osgUtil osgViewer osgText)

# Debian's OSG has no imported targets: wrap its variables once.
if(NOT TARGET flightsim_osg)
  add_library(flightsim_osg INTERFACE)
  target_include_directories(flightsim_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
  target_link_libraries(flightsim_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES})
endif()

file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(flightsim_scene STATIC ${SCENE_SOURCES})
target_include_directories(flightsim_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flightsim_scene PUBLIC fdm flightsim_osg flightsim_instruments_core PRIVATE tinyxml2::tinyxml2 flightsim_options)
target_compile_definitions(flightsim_scene PUBLIC FLIGHTSIM_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
