#pragma once
// The runway's lights (ICAO Annex 14, 5.3, simplified for a 1200 x 30 m non-instrument runway
// with a simple approach lighting system): white edge lights every 60 m, 3 m outside the edges;
// green threshold lights across each end (seen by an arriving pilot) and red end lights beside
// them (seen by one rolling towards the end) drawn as one row of alternating pairs; a simple
// approach light line of white bars every 60 m out to 420 m before each threshold with a
// crossbar at 300 m. Emissive points a few pixels across, shown when the sun is down.
#include <osg/Switch>

#include "fdm/heightfield_terrain.h"
#include "scene/local_frame.h"

namespace flightsim::scene {

/// Child 0 of the switch holds the lights; the scene turns it on at dusk.
osg::ref_ptr<osg::Switch> make_runway_lights(const fdm::HeightfieldTerrain& terrain, const LocalFrame& frame);

}  // namespace flightsim::scene
