#include "scene/runway_lights.h"

#include <cmath>

#include <osg/Geode>
#include <osg/Point>

#include "scene/aircraft_model.h"
#include "scene/mesh_builder.h"
#include "scene/terrain_mesh.h"

namespace flightsim::scene {
namespace {

const osg::Vec4 kWhite(1.0f, 0.95f, 0.80f, 1), kGreen(0.20f, 1.0f, 0.35f, 1), kRed(1.0f, 0.15f, 0.10f, 1);
constexpr double kHeight = 0.35;  // the fittings' height above the ground [m]

struct Lights {
  const fdm::HeightfieldTerrain& terrain;
  const LocalFrame& frame;
  osg::ref_ptr<osg::Vec3Array> at = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> colour = new osg::Vec4Array;
  // A light at (s along the runway from its 09 threshold, t to the right) [m].
  void add(const fdm::PavedArea& rw, double s, double t, const osg::Vec4& c) {
    const Eigen::Vector2d along(std::sin(rw.heading_rad), std::cos(rw.heading_rad)), right(along.y(), -along.x());
    const Eigen::Vector2d en = rw.centre_en_m + (s - 0.5 * rw.length_m) * along + t * right;
    at->push_back(osg::Vec3(ground_point(terrain, frame, en.x(), en.y()) + osg::Vec3d(0, 0, kHeight)));
    colour->push_back(c);
  }
};

}  // namespace

osg::ref_ptr<osg::Switch> make_runway_lights(const fdm::HeightfieldTerrain& terrain, const LocalFrame& frame) {
  const fdm::PavedArea& rw = terrain.parameters().airfield.runway;
  Lights l{terrain, frame};
  const double L = rw.length_m, edge = 0.5 * rw.width_m + 3.0;
  for (double s = 0.0; s <= L + 1e-6; s += 60.0)
    for (double t : {-edge, edge}) l.add(rw, s, t, kWhite);
  // Across both ends, 3 m apart: green towards the approach, red towards the runway (alternating).
  for (double t = -0.5 * rw.width_m; t <= 0.5 * rw.width_m + 1e-6; t += 3.0)
    for (double s : {-1.0, L + 1.0}) l.add(rw, s, t, (static_cast<int>(std::lround(t / 3.0)) % 2 == 0) ? kGreen : kRed);
  // Approach lights: a bar of five lights 1 m apart every 60 m, and the 300 m crossbar 30 m wide.
  for (double d = 60.0; d <= 420.0 + 1e-6; d += 60.0)
    for (double s : {-d, L + d})
      for (double t = -2.0; t <= 2.0 + 1e-6; t += 1.0) l.add(rw, s, t, kWhite);
  for (double s : {-300.0, L + 300.0})
    for (double t = -15.0; t <= 15.0 + 1e-6; t += 2.5) l.add(rw, s, t, kWhite);
  osg::ref_ptr<osg::Vec3Array> up = new osg::Vec3Array;
  up->resize(l.at->size(), osg::Vec3(0, 0, 1));
  osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
  uv->resize(l.at->size(), osg::Vec2(0, 0));
  osg::ref_ptr<osg::Geode> g = new osg::Geode;
  g->addDrawable(make_geometry(l.at.get(), up.get(), l.colour.get(), uv.get(),
                               new osg::DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(l.at->size())))
                     .get());
  osg::StateSet* ss = g->getOrCreateStateSet();
  ss->setAttributeAndModes(new osg::Point(4.0f));
  ss->addUniform(new osg::Uniform("u_emissive", 1.0f));
  osg::ref_ptr<osg::Switch> sw = new osg::Switch;
  sw->setName("runway lights");
  sw->setNodeMask(~kMaskCockpitInterior & ~kMaskExterior);
  sw->addChild(g.get(), false);
  return sw;
}

}  // namespace flightsim::scene
