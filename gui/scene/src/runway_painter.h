#pragma once
// Paints rectangles in the coordinates of a paved area (s along it from one end, t to the right
// of that direction) onto the terrain surface, so paint lies exactly on the ground the FDM sees.
#include <string>

#include "fdm/heightfield_terrain.h"
#include "scene/local_frame.h"
#include "scene/mesh_builder.h"

namespace flightsim::scene {

class RunwayPainter {
 public:
  /// `from_far_end`: s runs from the area's far end back (the reciprocal runway direction).
  RunwayPainter(const fdm::HeightfieldTerrain& t, const LocalFrame& frame, MeshBuilder& out, const osg::Vec4& colour,
                const fdm::PavedArea& area, bool from_far_end);
  void rect(double s0, double s1, double t0, double t1);
  void surface() { rect(0.0, area_.length_m, -0.5 * area_.width_m, 0.5 * area_.width_m); }
  /// Digits (0-9) of `height_m`, upright for a pilot looking along +s, starting at s0, centred.
  void text(const std::string& digits, double s0, double height_m);

 private:
  osg::Vec3 at(double s, double t) const;
  const fdm::HeightfieldTerrain& terrain_;
  const LocalFrame& frame_;
  MeshBuilder& out_;
  osg::Vec4 colour_;
  fdm::PavedArea area_;
  Eigen::Vector2d start_, along_, right_;
};

}  // namespace flightsim::scene
