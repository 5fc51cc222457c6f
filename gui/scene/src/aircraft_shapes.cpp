#include "aircraft_shapes.h"
#include "scene/aircraft_model.h"

#include <cmath>
#include <numbers>

#include <osg/BlendFunc>
#include <osg/CullFace>
#include <osg/Depth>

namespace flightsim::scene {

void rod(MeshBuilder& b, const osg::Vec3& from, const osg::Vec3& to, float radius, const osg::Vec4& colour, int sides) {
  tapered_rod(b, from, to, radius, radius, colour, sides);
}

void tapered_rod(MeshBuilder& b, const osg::Vec3& from, const osg::Vec3& to, float r0, float r1,
                 const osg::Vec4& colour, int sides) {
  osg::Vec3 d = to - from;
  const float len = d.length();
  d /= len;
  // The aircraft's builders work in body axes with no transform of their own.
  b.set_transform(osg::Matrixd::rotate(osg::Vec3d(0, 0, 1), osg::Vec3d(d)) * osg::Matrixd::translate(from));
  b.frustum(r0, r1, 0.0f, len, sides, colour);
  b.set_transform(osg::Matrixd());
}

std::vector<osg::Vec3> superellipse_ring(float x, float hw, float top, float bottom, double exponent, int n) {
  std::vector<osg::Vec3> ring;
  const float mid = 0.5f * (top + bottom), hh = 0.5f * (bottom - top);
  for (int m = 0; m < n; ++m) {
    const double a = 2.0 * std::numbers::pi * m / n;
    const double c = std::cos(a), sn = std::sin(a);
    const float y = hw * static_cast<float>(std::copysign(std::pow(std::abs(c), 2.0 / exponent), c));
    const float z = mid + hh * static_cast<float>(std::copysign(std::pow(std::abs(sn), 2.0 / exponent), sn));
    ring.emplace_back(x, y, z);
  }
  return ring;
}

osg::ref_ptr<osg::Group> exterior_group() {
  osg::ref_ptr<osg::Group> g = new osg::Group;
  g->setNodeMask(kMaskExterior);
  g->getOrCreateStateSet()->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
  g->getOrCreateStateSet()->setDefine("SHINY");  // the specular sheen of paint and glass (object.frag)
  return g;
}

osg::ref_ptr<osg::Geode> to_geode(const MeshBuilder& b) {
  osg::ref_ptr<osg::Geode> g = new osg::Geode;
  g->addDrawable(b.build().get());
  return g;
}

void make_translucent(osg::StateSet* ss) {
  ss->setMode(GL_BLEND, osg::StateAttribute::ON);
  ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
  ss->setMode(GL_CULL_FACE, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  // At the top level, after the terrain and the sky, even under the aircraft's own early bin
  // (a nested bin would be drawn within it, before the sky covers the disc).
  ss->setNestRenderBins(false);
}

void make_light(osg::StateSet* ss) { ss->addUniform(new osg::Uniform("u_emissive", 1.0f)); }

void wheel(MeshBuilder& b, const osg::Vec3& centre, float radius, float width, const osg::Vec4& colour) {
  rod(b, centre - osg::Vec3(0, 0.5f * width, 0), centre + osg::Vec3(0, 0.5f * width, 0), radius, colour, 14);
  rod(b, centre - osg::Vec3(0, 0.5f * width + 0.01f, 0), centre + osg::Vec3(0, 0.5f * width + 0.01f, 0), 0.45f * radius,
      osg::Vec4(0.75f, 0.75f, 0.75f, 1), 10);
}

}  // namespace flightsim::scene
