#include "aircraft_shapes.h"

namespace flightsim::scene {

void rod(MeshBuilder& b, const osg::Vec3& from, const osg::Vec3& to, float radius, const osg::Vec4& colour, int sides) {
  osg::Vec3 d = to - from;
  const float len = d.length();
  d /= len;
  // The aircraft's builders work in body axes with no transform of their own.
  b.set_transform(osg::Matrixd::rotate(osg::Vec3d(0, 0, 1), osg::Vec3d(d)) * osg::Matrixd::translate(from));
  b.frustum(radius, radius, 0.0f, len, sides, colour);
  b.set_transform(osg::Matrixd());
}

void wheel(MeshBuilder& b, const osg::Vec3& centre, float radius, float width, const osg::Vec4& colour) {
  rod(b, centre - osg::Vec3(0, 0.5f * width, 0), centre + osg::Vec3(0, 0.5f * width, 0), radius, colour, 14);
  rod(b, centre - osg::Vec3(0, 0.5f * width + 0.01f, 0), centre + osg::Vec3(0, 0.5f * width + 0.01f, 0), 0.45f * radius,
      osg::Vec4(0.75f, 0.75f, 0.75f, 1), 10);
}

}  // namespace flightsim::scene
