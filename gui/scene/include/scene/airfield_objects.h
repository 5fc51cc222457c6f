#pragma once
// What stands on the ground: hangars, the tower, a few houses, a windsock, and trees (the
// forest near the field as 3-D trees, in 1 km patches so culling drops those out of view).
#include <osg/Group>

#include "fdm/heightfield_terrain.h"
#include "scene/local_frame.h"

namespace flightsim::scene {

osg::ref_ptr<osg::Group> make_buildings(const fdm::HeightfieldTerrain& terrain, const LocalFrame& frame);
osg::ref_ptr<osg::Group> make_trees(const fdm::HeightfieldTerrain& terrain, const LocalFrame& frame,
                                    double radius_m = 2500.0);

/// The eye point in the tower cab (local frame).
osg::Vec3d tower_eye(const fdm::HeightfieldTerrain& terrain, const LocalFrame& frame);

}  // namespace flightsim::scene
