#pragma once
// The drawn terrain: the nodes of fdm::HeightfieldTerrain, each at its geodetic position, split
// into tiles (so the cull traversal drops those out of view), each an osg::LOD of the full grid
// near the eye and every 2nd, 4th, 8th node farther out (with skirts), with the same triangles as the
// FDM's interpolation. Per vertex: the normal, the land cover as weights (colour: forest,
// field, rock, water; texcoord 0 x: airfield grass) for the terrain shader.
#include <osg/Group>

#include "fdm/heightfield_terrain.h"
#include "scene/local_frame.h"

namespace flightsim::scene {

osg::ref_ptr<osg::Group> make_terrain_mesh(const fdm::HeightfieldTerrain& terrain, const LocalFrame& frame,
                                           int cells_per_tile = 32);

/// A point of the terrain surface in the scene: the FDM's height at a local plane point, placed
/// like the mesh's nodes (for objects standing on the ground).
osg::Vec3d ground_point(const fdm::HeightfieldTerrain& terrain, const LocalFrame& frame, double east_m,
                        double north_m, double above_m = 0.0);

}  // namespace flightsim::scene
