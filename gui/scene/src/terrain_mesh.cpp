#include "scene/terrain_mesh.h"

#include "scene/mesh_builder.h"

#include <algorithm>
#include <cfloat>
#include <vector>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LOD>
#include <osg/StateSet>

namespace flightsim::scene {
namespace {

// Levels of detail of a tile: its node step, the eye distance (in tile widths, to the tile's
// centre) from which it is drawn, and its skirt's depth (in cells). At 1280 x 720 and 55 deg,
// one pixel spans 1.4 mm per metre of distance; a level of step s misses the hills' bumps by
// at most a few metres times s, under 2 px at the distance it starts. The near tiles (around the
// eye: its own and its neighbours') are the FDM's grid itself.
struct TerrainLevel {
  int step;
  double from_tiles, skirt_cells;
};
constexpr TerrainLevel kTerrainLevels[] = {{1, 0.0, 0.1}, {2, 1.6, 0.3}, {4, 3.2, 0.6}, {8, 6.4, 1.2}};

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

// One tile at a level of detail: every `step`-th node from (i0, j0) to (i1, j1), split into the
// FDM's triangles ABC and ACD (at step 1 exactly the felt surface), with a skirt hanging `skirt_m`
// down from its edges so that the cracks to a neighbour at another level show no sky.
osg::ref_ptr<osg::Geometry> make_tile(const fdm::HeightfieldTerrain& t, const LocalFrame& frame, int i0, int j0,
                                      int i1, int j1, int step, double skirt_m) {
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> nrm = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> col = new osg::Vec4Array;
  osg::ref_ptr<osg::Vec2Array> tc = new osg::Vec2Array;
  auto node = [&](int i, int j, double below_m) {
    const double h = t.node_height(i, j) - below_m;
    v->push_back(osg::Vec3(frame.from_geodetic(t.geodetic_from_local(t.node_en(i, j), h))));
    nrm->push_back(node_normal(t, i, j));
    col->push_back(cover_weights(t.node_cover(i, j)));
    tc->push_back(osg::Vec2(t.node_cover(i, j) == fdm::LandCover::Airfield ? 1.0f : 0.0f, 0.0f));
    return static_cast<unsigned>(v->size() - 1);
  };
  const int w = (i1 - i0) / step + 1, h = (j1 - j0) / step + 1;
  for (int j = j0; j <= j1; j += step)
    for (int i = i0; i <= i1; i += step) node(i, j, 0.0);
  osg::ref_ptr<osg::DrawElementsUInt> tris = new osg::DrawElementsUInt(GL_TRIANGLES);
  for (int j = 0; j + 1 < h; ++j)
    for (int i = 0; i + 1 < w; ++i) {
      const unsigned a = j * w + i, b = a + 1, c = a + w + 1, d = a + w;  // the FDM's triangles ABC, ACD
      for (unsigned k : {a, b, c, a, c, d}) tris->push_back(k);
    }
  // The skirt: the boundary walked once around, each edge quad drawn from both sides.
  std::vector<std::pair<int, int>> ring;  // grid indices (column, row) of the boundary, in order
  for (int i = 0; i + 1 < w; ++i) ring.emplace_back(i, 0);
  for (int j = 0; j + 1 < h; ++j) ring.emplace_back(w - 1, j);
  for (int i = w - 1; i > 0; --i) ring.emplace_back(i, h - 1);
  for (int j = h - 1; j > 0; --j) ring.emplace_back(0, j);
  std::vector<unsigned> low;
  for (auto [i, j] : ring) low.push_back(node(i0 + i * step, j0 + j * step, skirt_m));
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const std::size_t k1 = (k + 1) % ring.size();
    const unsigned a = ring[k].second * w + ring[k].first, b = ring[k1].second * w + ring[k1].first;
    for (unsigned q : {a, low[k], low[k1], a, low[k1], b, a, low[k1], low[k], a, b, low[k1]}) tris->push_back(q);
  }
  return make_geometry(v.get(), nrm.get(), col.get(), tc.get(), tris.get());
}

// The covers a tile's nodes hold, as the terrain shader's defines (HAS_FIELD and so on):
// llvmpipe runs both sides of a branch (its masked SIMD lanes skip nothing), so a cover's work is
// compiled only into the tiles that show it. Without the define a tile also loses the few specks
// that the borders' jitter raises of a cover none of its nodes holds.
void set_cover_defines(osg::StateSet* ss, const fdm::HeightfieldTerrain& t, int i0, int j0, int i1, int j1) {
  using fdm::LandCover;
  bool has[6] = {};
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) has[static_cast<int>(t.node_cover(i, j))] = true;
  const std::pair<LandCover, const char*> kDefines[] = {{LandCover::Field, "HAS_FIELD"},
                                                        {LandCover::Forest, "HAS_FOREST"},
                                                        {LandCover::Rock, "HAS_ROCK"},
                                                        {LandCover::Water, "HAS_WATER"},
                                                        {LandCover::Airfield, "HAS_AIRFIELD"}};
  for (const auto& [cover, name] : kDefines)
    if (has[static_cast<int>(cover)]) ss->setDefine(name);
}

}  // namespace

osg::ref_ptr<osg::Group> make_terrain_mesh(const fdm::HeightfieldTerrain& t, const LocalFrame& frame,
                                           int cells_per_tile) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->setName("terrain");
  const int last = t.nodes_per_side() - 1;
  const double cell = t.parameters().cell_m;
  for (int j0 = 0; j0 < last; j0 += cells_per_tile)
    for (int i0 = 0; i0 < last; i0 += cells_per_tile) {
      const int i1 = std::min(i0 + cells_per_tile, last), j1 = std::min(j0 + cells_per_tile, last);
      // The levels whose step divides the tile (the last, partial tile may stay finer).
      std::vector<TerrainLevel> levels;
      for (const TerrainLevel& l : kTerrainLevels)
        if ((i1 - i0) % l.step == 0 && (j1 - j0) % l.step == 0) levels.push_back(l);
      osg::ref_ptr<osg::LOD> tile = new osg::LOD;
      set_cover_defines(tile->getOrCreateStateSet(), t, i0, j0, i1, j1);
      for (std::size_t k = 0; k < levels.size(); ++k) {
        osg::ref_ptr<osg::Geode> g = new osg::Geode;
        g->addDrawable(make_tile(t, frame, i0, j0, i1, j1, levels[k].step, levels[k].skirt_cells * cell).get());
        const double tile_m = cells_per_tile * cell;
        const double to = k + 1 < levels.size() ? levels[k + 1].from_tiles * tile_m : FLT_MAX;
        tile->addChild(g.get(), static_cast<float>(levels[k].from_tiles * tile_m), static_cast<float>(to));
      }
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
