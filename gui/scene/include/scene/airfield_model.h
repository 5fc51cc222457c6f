#pragma once
// The paved airfield draped on the terrain: runway with ICAO Annex 14 markings for its length
// and width (threshold bars, designators, centreline, aiming point, touchdown zone, side
// stripes), the taxiways with their yellow centrelines and holding positions, and the apron.
#include <string>

#include <osg/Group>

#include "fdm/heightfield_terrain.h"
#include "scene/local_frame.h"

namespace flightsim::scene {

osg::ref_ptr<osg::Group> make_airfield(const fdm::HeightfieldTerrain& terrain, const LocalFrame& frame);

/// The two runway designators ("09", "27") for a true heading and a magnetic variation.
std::pair<std::string, std::string> runway_designators(double true_heading_rad, double magnetic_variation_rad);

}  // namespace flightsim::scene
