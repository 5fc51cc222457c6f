# Joystick, game-controller and keyboard input (docs/input.md).
#  flightsim_input_core: actions, axis curves, mappings and their file, keyboard and button
#    logic, the mixer into fdm::Controls. Pure logic: fdm (for Controls, FileError) and tinyxml2.
#  flightsim_input: the SDL2 device layer (joystick + game controller, no video) and the input
#    thread that polls it and publishes to the FDM runtime.
#  flightsim-input: a command-line probe (device list, live mapped controls).
find_package(SDL2 REQUIRED)

add_library(flightsim_input_core STATIC
  src/actions.cpp src/axis_curve.cpp src/mapping.cpp src/default_mappings.cpp src/digital_controls.cpp
  src/keyboard.cpp src/control_mixer.cpp src/mapping_file.cpp src/capture.cpp)
target_include_directories(flightsim_input_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flightsim_input_core PUBLIC fdm PRIVATE tinyxml2::tinyxml2 flightsim_options)

add_library(flightsim_input STATIC src/sdl_devices.cpp src/input_engine.cpp src/input_thread.cpp src/probe.cpp)
target_link_libraries(flightsim_input PUBLIC flightsim_input_core fdm_rt Threads::Threads
                      PRIVATE SDL2::SDL2 flightsim_options)

add_executable(flightsim-input src/probe_main.cpp)
target_link_libraries(flightsim-input PRIVATE flightsim_input flightsim_options)
