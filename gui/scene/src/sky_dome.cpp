#include "scene/sky_dome.h"

#include <cmath>
#include <numbers>

#include <osg/Depth>
#include <osg/Geode>
#include <osg/Geometry>

#include "scene/local_frame.h"

namespace flightsim::scene {

SkyDome::SkyDome(double radius_m) : transform_(new osg::MatrixTransform) {
  constexpr int kRings = 24, kSegments = 48;
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  for (int r = 0; r <= kRings; ++r) {
    const double el = std::numbers::pi * (0.5 - static_cast<double>(r) / kRings);
    for (int s = 0; s <= kSegments; ++s) {
      const double az = 2.0 * std::numbers::pi * s / kSegments;
      v->push_back(osg::Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)) * radius_m);
    }
  }
  osg::ref_ptr<osg::DrawElementsUShort> tris = new osg::DrawElementsUShort(GL_TRIANGLES);
  for (int r = 0; r < kRings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const unsigned short a = r * (kSegments + 1) + s, b = a + 1, c = a + kSegments + 1, d = c + 1;
      for (unsigned short k : {a, c, b, b, c, d}) tris->push_back(k);
    }
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  g->setVertexArray(v.get());
  g->addPrimitiveSet(tris.get());
  g->setCullingActive(false);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(g.get());
  geode->setCullingActive(false);
  osg::StateSet* ss = geode->getOrCreateStateSet();
  // After the opaque bin (0), before the transparent one (10, blended over the sky); its vertex
  // shader puts it on the far plane, so the depth test leaves only what nothing else covers.
  ss->setRenderBinDetails(5, "RenderBin");
  ss->setAttributeAndModes(new osg::Depth(osg::Depth::LEQUAL, 0.0, 1.0, false));
  transform_->addChild(geode.get());
  transform_->setName("sky");
}

void SkyDome::follow(const osg::Vec3d& eye, const Eigen::Matrix3d& enu_from_level) {
  transform_->setMatrix(LocalFrame::to_osg(enu_from_level, eye));
}

}  // namespace flightsim::scene
