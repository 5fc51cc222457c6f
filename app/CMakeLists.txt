# The flightsim command. Until the desktop window exists it offers the headless commands only.
add_library(flightsim_cli STATIC cli.cpp cli_support.cpp csv.cpp record_cli.cpp render_cli.cpp trim_cli.cpp)
target_include_directories(flightsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flightsim_cli PUBLIC fdm fdm_rt fdm_record PRIVATE flightsim_paths flightsim_options)

if(TARGET flightsim_input)  # `flightsim input`: the joystick probe (gui/input)
  target_link_libraries(flightsim_cli PRIVATE flightsim_input)
  target_compile_definitions(flightsim_cli PRIVATE FLIGHTSIM_HAVE_INPUT)
endif()

if(TARGET flightsim_scene)  # `flightsim run`: elevation images (16-bit PNG) read through OSG
  target_link_libraries(flightsim_cli PRIVATE flightsim_scene)
  target_compile_definitions(flightsim_cli PRIVATE FLIGHTSIM_HAVE_SCENE)
endif()

add_executable(flightsim main.cpp)
target_link_libraries(flightsim PRIVATE flightsim_cli flightsim_options)
flightsim_link_fdm_optimized(flightsim)
# The desktop window (gui/window): `flightsim` with a display, `flightsim replay FILE`,
# `flightsim window ...`. Qt and GLX only: this executable never links OSMesa (platform notes).
if(TARGET flightsim_window)
  target_link_libraries(flightsim PRIVATE flightsim_window)
  target_compile_definitions(flightsim PRIVATE FLIGHTSIM_HAVE_WINDOW)
endif()
