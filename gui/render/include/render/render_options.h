#pragma once
// The command line of flightsim-render:
//   flightsim-render (SCENARIO.xml [--at-time S] | --replay FILE.flrec --time S)
//                    [--view cockpit|chase|orbit|tower] [--size WxH] [--time-of-day HH:MM]
//                    [--day-of-year N] [--look-deg YAW,PITCH] -o OUT.png
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/camera_rig.h"

namespace flightsim::render {

struct RenderOptions {
  std::filesystem::path scenario, replay, output;  // one of scenario and replay
  double at_time_s = 0.0;  // on the scenario's clock, or the recording's timeline
  scene::View view = scene::View::Chase;
  int width = 1280, height = 720;
  double time_of_day_h = 12.0;  // local civil time at the airfield
  int day_of_year = 172;
  // The cockpit view's head turned from its rest (scene::pan_head): right and up positive [deg].
  double look_yaw_deg = 0.0, look_pitch_deg = 0.0;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws UsageError naming the argument, what was expected and what was found.
RenderOptions parse_render_options(const std::vector<std::string>& args);
const char* render_usage();

}  // namespace flightsim::render
