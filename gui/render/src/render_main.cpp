// flightsim-render: runs a scenario headless to a time (or reads a recording at a time) and
// renders that state to a PNG with OSMesa (no display needed). `flightsim render ...` runs this
// program.
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>

#include <osgDB/WriteFile>

#include "fdm/scenario.h"
#include "flightsim/paths.h"
#include "render/offscreen_renderer.h"
#include "render/render_options.h"
#include "render/replay_state.h"
#include "render/scenario_state.h"
#include "scene/elevation_image.h"
#include "scene/scene.h"

int main(int argc, char** argv) {
  using namespace flightsim;
  render::RenderOptions o;
  try {
    o = render::parse_render_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const render::UsageError& e) {
    std::fprintf(stderr, "flightsim-render: %s\n%s", e.what(), render::render_usage());
    return 2;
  }
  try {
    scene::SceneOptions options;
    options.shader_dir = paths::find_resources().shader_dir();  // installed or in the build tree
    // The scenario's terrain when it is a heightfield (its user elevation file read by OSG), or
    // the recording's when it was flown over one.
    const fdm::ScenarioOptions with_images = scene::scenario_options_with_images();
    std::optional<fdm::Scenario> scenario;
    std::optional<render::ReplayFrame> replayed;
    if (o.replay.empty()) scenario = fdm::load_scenario(o.scenario, with_images);
    else replayed = render::replay_frame_at(o.replay, o.at_time_s, std::cerr);
    const auto heightfield = scenario ? scenario->heightfield : replayed->heightfield;
    if (heightfield) options.terrain = heightfield->parameters();
    scene::Scene world(options);
    // The scenario's aircraft, or the recording's (the folder of its vehicle file; the default
    // aircraft when that cannot be found).
    fdm::rt::Snapshot s;
    if (scenario) {
      world.set_aircraft(scenario->vehicle_file.parent_path());
      s = render::run_scenario_to(o.scenario, o.at_time_s, world.shared_terrain(), with_images);
    } else {
      if (replayed->aircraft_dir) world.set_aircraft(*replayed->aircraft_dir);
      s = replayed->snapshot;
    }
    render::OffscreenRenderer renderer(o.width, o.height);
    scene::FrameRequest r;
    r.view = o.view;
    r.local_time_h = o.time_of_day_h;
    r.day_of_year = o.day_of_year;
    scene::pan_head(r.view_parameters, o.look_yaw_deg, o.look_pitch_deg);
    osg::ref_ptr<osg::Image> img = renderer.render(world, s, r);
    if (!osgDB::writeImageFile(*img, o.output.string())) {
      std::fprintf(stderr, "flightsim-render: %s: cannot write the image\n", o.output.c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flightsim-render: %s\n", e.what());
    return 1;
  }
  return 0;
}
