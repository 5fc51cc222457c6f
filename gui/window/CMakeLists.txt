# The desktop window (docs/window.md): the OSG scene in a QOpenGLWindow (GLX through Qt's xcb
# platform, never OSMesa: nothing here may link PkgConfig::OSMESA, see the platform notes), the
# instrument panel and live plots (gui/instruments), the controls dialog (gui/controls), menus,
# the replay bar and the status bar, around an FDM runtime or a recording's player.
#  flightsim_window_core: the parts without Qt or OSG (flight setups as scenario files, the
#    hand-over of the start's controls to the pilot, status and fault texts), tested on their own.
#  flightsim_window: the Qt widgets.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL)
find_package(OpenSceneGraph REQUIRED COMPONENTS osgGA osgViewer)  # the embedded viewer and its event queue

add_library(flightsim_window_core STATIC
  src/flight_setup.cpp src/control_handover.cpp src/status_text.cpp src/window_options.cpp
  src/units.cpp src/loading_check.cpp)
target_include_directories(flightsim_window_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flightsim_window_core PUBLIC fdm fdm_rt fdm_record PRIVATE flightsim_options)

set(WINDOW_HEADERS
  include/flightsim/window/main_window.h include/flightsim/window/scene_view.h
  include/flightsim/window/replay_bar.h include/flightsim/window/new_flight_dialog.h
  include/flightsim/window/flight_session.h include/flightsim/window/run_window.h src/panels.h src/key_map.h)
add_library(flightsim_window STATIC ${WINDOW_HEADERS}
  src/main_window.cpp src/main_window_menus.cpp src/scene_view.cpp src/replay_bar.cpp
  src/new_flight_dialog.cpp src/flight_session.cpp src/key_map.cpp src/run_window.cpp src/panels.cpp)
set_target_properties(flightsim_window PROPERTIES AUTOMOC ON)
target_link_libraries(flightsim_window
  PUBLIC flightsim_window_core flightsim_scene flightsim_input fdm_record Qt6::Widgets Qt6::OpenGL
  PRIVATE ${OPENSCENEGRAPH_LIBRARIES} flightsim_paths flightsim_options)

if(TARGET flightsim_instruments)
  target_link_libraries(flightsim_window PRIVATE flightsim_instruments)
  target_compile_definitions(flightsim_window PRIVATE FLIGHTSIM_HAVE_INSTRUMENTS)
endif()
if(TARGET flightsim_controls_dialog)
  target_link_libraries(flightsim_window PRIVATE flightsim_controls_dialog)
  target_compile_definitions(flightsim_window PRIVATE FLIGHTSIM_HAVE_CONTROLS_DIALOG)
endif()
