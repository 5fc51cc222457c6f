#include "scene/terrain_mesh.h"

#include "scene/mesh_builder.h"

#include <algorithm>

#include <osg/Geode>
#include <osg/Geometry>

namespace flightsim::scene {
namespace {

osg::Vec4 cover_weights(fdm::LandCover c) {
  using fdm::LandCover;
  return {c == LandCover::Forest ? 1.0f : 0.0f, c == LandCover::Field ? 1.0f : 0.0f,
          c == LandCover::Rock ? 1.0f : 0.0f, c == LandCover::Water ? 1.0f : 0.0f};
}

osg::Vec3 node_normal(const fdm::HeightfieldTerrain& t, int i, int j) {
  const int n = t.nodes_per_side();
  const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, n - 1), j0 = std::max(j - 1, 0), j1 = std::min(j + 1, n - 1);
  const double c = t.parameters().cell_m;
  const double he = (t.node_height(i1, j) - t.node_height(i0, j)) / ((i1 - i0) * c);
  const double hn = (t.node_height(i, j1) - t.node_height(i, j0)) / ((j1 - j0) * c);
  osg::Vec3 nv(static_cast<float>(-he), static_cast<float>(-hn), 1.0f);
  nv.normalize();
  return nv;
}

osg::ref_ptr<osg::Geometry> make_tile(const fdm::HeightfieldTerrain& t, const LocalFrame& frame, int i0, int j0,
                                      int i1, int j1) {
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> nrm = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> col = new osg::Vec4Array;
  osg::ref_ptr<osg::Vec2Array> tc = new osg::Vec2Array;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const osg::Vec3d p = frame.from_geodetic(t.geodetic_from_local(t.node_en(i, j), t.node_height(i, j)));
      v->push_back(osg::Vec3(p));
      nrm->push_back(node_normal(t, i, j));
      col->push_back(cover_weights(t.node_cover(i, j)));
      tc->push_back(osg::Vec2(t.node_cover(i, j) == fdm::LandCover::Airfield ? 1.0f : 0.0f, 0.0f));
    }
  const int w = i1 - i0 + 1;
  osg::ref_ptr<osg::DrawElementsUInt> tris = new osg::DrawElementsUInt(GL_TRIANGLES);
  for (int j = 0; j < j1 - j0; ++j)
    for (int i = 0; i < i1 - i0; ++i) {
      const unsigned a = j * w + i, b = a + 1, c = a + w + 1, d = a + w;  // the FDM's triangles ABC, ACD
      for (unsigned k : {a, b, c, a, c, d}) tris->push_back(k);
    }
  return make_geometry(v.get(), nrm.get(), col.get(), tc.get(), tris.get());
}

}  // namespace

osg::ref_ptr<osg::Group> make_terrain_mesh(const fdm::HeightfieldTerrain& t, const LocalFrame& frame,
                                           int cells_per_tile) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->setName("terrain");
  const int last = t.nodes_per_side() - 1;
  for (int j0 = 0; j0 < last; j0 += cells_per_tile)
    for (int i0 = 0; i0 < last; i0 += cells_per_tile) {
      osg::ref_ptr<osg::Geode> tile = new osg::Geode;
      tile->addDrawable(make_tile(t, frame, i0, j0, std::min(i0 + cells_per_tile, last),
                                  std::min(j0 + cells_per_tile, last)));
      root->addChild(tile.get());
    }
  return root;
}

osg::Vec3d ground_point(const fdm::HeightfieldTerrain& t, const LocalFrame& frame, double east_m, double north_m,
                        double above_m) {
  const Eigen::Vector2d en(east_m, north_m);
  return frame.from_geodetic(t.geodetic_from_local(en, t.height_at(en) + above_m));
}

}  // namespace flightsim::scene
