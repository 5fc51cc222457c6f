# The parts that see or touch the user: the OSG scene and its offscreen renderer, SDL2 input and
# (later) the Qt desktop window. Each part has its own folder and CMakeLists.txt.
foreach(part scene render input)
  if((part STREQUAL "scene" OR part STREQUAL "render") AND NOT FLIGHTSIM_BUILD_SCENE)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
