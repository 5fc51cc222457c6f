#pragma once
// Shared by the render tests: one 320x240 OSMesa renderer and two scenes (the default world, and
// the same airfield on level ground with nothing standing on it, for geometry checks) for the whole program.
#include <osg/Image>

#include "fdm/rt/snapshot.h"
#include "render/offscreen_renderer.h"
#include "scene/scene.h"

namespace flightsim::test {

inline constexpr int kWidth = 320, kHeight = 240;

render::OffscreenRenderer& renderer();
scene::Scene& default_scene();
scene::Scene& flat_scene();

/// The snapshot on the threshold of runway 09, on the centreline, level, heading down the runway.
fdm::rt::Snapshot on_threshold(const scene::Scene& s, double pitch_deg = 0.0, double roll_deg = 0.0);

struct Rgb {
  int r, g, b;
};
/// Pixel (x, y) with y = 0 the top row.
Rgb pixel(const osg::Image& img, int x, int y);
/// Sky: clearly bluer than red (the haze and the grey runway are not).
bool is_sky(const Rgb& p);
/// The first row from the top in column x that is not sky, or -1.
int horizon_row(const osg::Image& img, int x);

}  // namespace flightsim::test
