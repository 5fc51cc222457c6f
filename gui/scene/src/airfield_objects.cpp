#include "scene/airfield_objects.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>

#include <osg/Geode>
#include <osg/LOD>

#include "scene/mesh_builder.h"
#include "scene/terrain_mesh.h"

namespace flightsim::scene {
namespace {

// Positions in the airfield's own axes: x along the runway (east-ish), y to the north side.
struct FieldAxes {
  Eigen::Vector2d along, north;
  explicit FieldAxes(double heading_rad)
      : along(std::sin(heading_rad), std::cos(heading_rad)), north(-std::cos(heading_rad), std::sin(heading_rad)) {}
  Eigen::Vector2d en(double x, double y) const { return x * along + y * north; }
};

// A builder transform that stands a model (x along the runway, y north, z up) on the ground.
osg::Matrixd placement(const fdm::HeightfieldTerrain& t, const LocalFrame& frame, const FieldAxes& ax, double x,
                       double y, double extra_yaw_rad = 0.0) {
  const Eigen::Vector2d en = ax.en(x, y);
  const double yaw = std::atan2(ax.along.y(), ax.along.x()) + extra_yaw_rad;  // from east, anticlockwise
  return osg::Matrixd::rotate(yaw, osg::Vec3d(0, 0, 1)) * osg::Matrixd::translate(ground_point(t, frame, en.x(), en.y()));
}

void hangar(MeshBuilder& b, float w, float d, float h, const osg::Vec4& wall, const osg::Vec4& roof) {
  b.box({-0.5f * w, -0.5f * d, -0.5f}, {0.5f * w, 0.5f * d, h}, wall);
  // A shallow barrel roof of six flat strips along x.
  constexpr int kStrips = 6;
  for (int k = 0; k < kStrips; ++k) {
    const double a0 = std::numbers::pi * k / kStrips, a1 = std::numbers::pi * (k + 1) / kStrips;
    const float y0 = -0.5f * d * static_cast<float>(std::cos(a0)), y1 = -0.5f * d * static_cast<float>(std::cos(a1));
    const float z0 = h + 0.18f * d * static_cast<float>(std::sin(a0)), z1 = h + 0.18f * d * static_cast<float>(std::sin(a1));
    b.quad({-0.5f * w, y0, z0}, {0.5f * w, y0, z0}, {0.5f * w, y1, z1}, {-0.5f * w, y1, z1}, roof);
  }
  for (float x : {-0.5f * w, 0.5f * w}) {
    const float s = x < 0 ? -1.0f : 1.0f;
    for (int k = 0; k < kStrips; ++k) {
      const double a0 = std::numbers::pi * k / kStrips, a1 = std::numbers::pi * (k + 1) / kStrips;
      const osg::Vec3 p0(x, -0.5f * d * static_cast<float>(std::cos(a0)), h + 0.18f * d * static_cast<float>(std::sin(a0)));
      const osg::Vec3 p1(x, -0.5f * d * static_cast<float>(std::cos(a1)), h + 0.18f * d * static_cast<float>(std::sin(a1)));
      if (s > 0) b.triangle(osg::Vec3(x, 0, h), p0, p1, wall); else b.triangle(osg::Vec3(x, 0, h), p1, p0, wall);
    }
  }
  // The door on the south side (facing the apron): a darker panel just proud of the wall.
  b.quad({-0.4f * w, -0.5f * d - 0.05f, 0.0f}, {0.4f * w, -0.5f * d - 0.05f, 0.0f},
         {0.4f * w, -0.5f * d - 0.05f, 0.8f * h}, {-0.4f * w, -0.5f * d - 0.05f, 0.8f * h}, wall * 0.6f);
}

void house(MeshBuilder& b, float w, float d, float h, const osg::Vec4& wall, const osg::Vec4& roof) {
  b.box({-0.5f * w, -0.5f * d, -0.5f}, {0.5f * w, 0.5f * d, h}, wall);
  const float r = h + 0.35f * d;
  b.quad({-0.5f * w - 0.3f, -0.5f * d - 0.3f, h - 0.2f}, {0.5f * w + 0.3f, -0.5f * d - 0.3f, h - 0.2f},
         {0.5f * w + 0.3f, 0.0f, r}, {-0.5f * w - 0.3f, 0.0f, r}, roof);
  b.quad({0.5f * w + 0.3f, 0.5f * d + 0.3f, h - 0.2f}, {-0.5f * w - 0.3f, 0.5f * d + 0.3f, h - 0.2f},
         {-0.5f * w - 0.3f, 0.0f, r}, {0.5f * w + 0.3f, 0.0f, r}, roof);
  b.triangle({0.5f * w, -0.5f * d, h}, {0.5f * w, 0.5f * d, h}, {0.5f * w, 0.0f, r}, wall);
  b.triangle({-0.5f * w, 0.5f * d, h}, {-0.5f * w, -0.5f * d, h}, {-0.5f * w, 0.0f, r}, wall);
}

void tower(MeshBuilder& b) {
  const osg::Vec4 wall(0.85f, 0.84f, 0.80f, 1), glass(0.12f, 0.18f, 0.22f, 1), roof(0.3f, 0.3f, 0.32f, 1);
  b.box({-3, -3, -0.5f}, {3, 3, 11}, wall);
  b.box({-3.6f, -3.6f, 11}, {3.6f, 3.6f, 14}, glass);
  b.box({-4, -4, 14}, {4, 4, 14.6f}, roof);
}

constexpr double kTowerX = 180.0, kTowerY = 235.0;

double hash01(std::int64_t a, std::int64_t b) {
  std::uint32_t h = static_cast<std::uint32_t>(a) * 0x8da6b343u ^ static_cast<std::uint32_t>(b) * 0xd8163841u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return static_cast<double>(h) / 4294967296.0;
}

// A distant tree: an open pyramid of four faces (eight triangles for a broadleaf's two), no trunk.
void far_tree(MeshBuilder& b, float h, bool conifer, const osg::Vec4& leaf) {
  auto pyramid = [&](float r, float z0, float z1) {
    const osg::Vec3 apex(0, 0, z1);
    const osg::Vec3 c[4] = {{r, 0, z0}, {0, r, z0}, {-r, 0, z0}, {0, -r, z0}};
    for (int k = 0; k < 4; ++k) {  // counter-clockwise seen from outside, apex up or down
      if (z1 > z0) b.triangle(c[k], c[(k + 1) % 4], apex, leaf); else b.triangle(c[(k + 1) % 4], c[k], apex, leaf);
    }
  };
  if (conifer) {
    pyramid(0.23f * h, 0.1f * h, h);
  } else {
    pyramid(0.26f * h, 0.6f * h, 1.05f * h);
    pyramid(0.26f * h, 0.6f * h, 0.2f * h);
  }
}

void near_tree(MeshBuilder& b, float h, bool conifer, const osg::Vec4& leaf) {
  b.frustum(0.25f, 0.2f, 0.0f, 0.3f * h, 4, osg::Vec4(0.25f, 0.18f, 0.12f, 1));
  if (conifer) {
    b.frustum(0.23f * h, 0.0f, 0.2f * h, h, 6, leaf);
  } else {
    b.frustum(0.18f * h, 0.26f * h, 0.25f * h, 0.6f * h, 6, leaf);
    b.frustum(0.26f * h, 0.0f, 0.6f * h, 1.05f * h, 6, leaf);
  }
}

// The trees of one square kilometre: a detailed and a distant version.
struct TreePatch {
  MeshBuilder near, far;
};

}  // namespace

osg::Vec3d tower_eye(const fdm::HeightfieldTerrain& t, const LocalFrame& frame) {
  const FieldAxes ax(t.parameters().airfield.runway.heading_rad);
  const Eigen::Vector2d en = ax.en(kTowerX, kTowerY);
  return ground_point(t, frame, en.x(), en.y(), 12.8);
}

osg::ref_ptr<osg::Group> make_buildings(const fdm::HeightfieldTerrain& t, const LocalFrame& frame) {
  const FieldAxes ax(t.parameters().airfield.runway.heading_rad);
  MeshBuilder b;
  const osg::Vec4 steel(0.70f, 0.72f, 0.74f, 1), green_roof(0.32f, 0.42f, 0.36f, 1), red_roof(0.55f, 0.22f, 0.16f, 1);
  const osg::Vec4 cream(0.86f, 0.82f, 0.72f, 1), grey(0.55f, 0.56f, 0.58f, 1);
  const double hangar_x[] = {-10.0, 45.0, 100.0};
  for (int k = 0; k < 3; ++k) {
    b.set_transform(placement(t, frame, ax, hangar_x[k], 285.0));
    hangar(b, 40.0f, 30.0f, 8.0f, k == 1 ? grey : steel, k == 2 ? red_roof : green_roof);
  }
  b.set_transform(placement(t, frame, ax, kTowerX, kTowerY));
  tower(b);
  b.set_transform(placement(t, frame, ax, 150.0, 290.0));
  house(b, 22.0f, 12.0f, 6.0f, cream, red_roof);  // clubhouse
  // A hamlet west of the field.
  for (int k = 0; k < 9; ++k) {
    const double x = -1350.0 + 45.0 * (k % 3) + 12.0 * hash01(k, 1), y = 420.0 + 40.0 * (k / 3) + 10.0 * hash01(k, 2);
    b.set_transform(placement(t, frame, ax, x, y, 0.3 * hash01(k, 3)));
    house(b, 9.0f + 3.0f * static_cast<float>(hash01(k, 4)), 8.0f, 5.0f, cream, k % 2 ? red_roof : grey);
  }
  // Windsock: mast and an orange cone along the runway, 60 m north of the centreline at 1/4 length.
  b.set_transform(placement(t, frame, ax, -300.0, 60.0));
  b.frustum(0.08f, 0.06f, 0.0f, 6.0f, 6, grey);
  b.set_transform(osg::Matrixd::rotate(osg::PI_2, osg::Vec3d(0, 1, 0)) * osg::Matrixd::translate(0, 0, 5.6) *
                  placement(t, frame, ax, -300.0, 60.0));
  b.frustum(0.45f, 0.25f, 0.0f, 3.6f, 8, osg::Vec4(0.95f, 0.45f, 0.08f, 1));
  osg::ref_ptr<osg::Geode> g = new osg::Geode;
  g->addDrawable(b.build().get());
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->setName("buildings");
  root->addChild(g.get());
  return root;
}

osg::ref_ptr<osg::Group> make_trees(const fdm::HeightfieldTerrain& t, const LocalFrame& frame, double radius_m) {
  std::map<std::pair<int, int>, TreePatch> patches;
  const int n = t.nodes_per_side();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d en0 = t.node_en(i, j);
      if (t.node_cover(i, j) != fdm::LandCover::Forest || en0.norm() > radius_m) continue;
      // Trees along the forest's edges (the inside is the terrain shader's canopy).
      const bool edge = i > 0 && j > 0 && i + 1 < n && j + 1 < n &&
                        (t.node_cover(i - 1, j) != fdm::LandCover::Forest || t.node_cover(i + 1, j) != fdm::LandCover::Forest ||
                         t.node_cover(i, j - 1) != fdm::LandCover::Forest || t.node_cover(i, j + 1) != fdm::LandCover::Forest);
      for (int k = 0; k < (edge ? 8 : 1); ++k) {
        const Eigen::Vector2d en = en0 + t.parameters().cell_m * Eigen::Vector2d(hash01(i * 7 + k, j) - 0.5, hash01(i, j * 7 + k) - 0.5);
        const float h = 9.0f + 9.0f * static_cast<float>(hash01(i + k, j - k));
        const float shade = 0.75f + 0.35f * static_cast<float>(hash01(j + 3 * k, i));
        const bool conifer = hash01(i - k, j + 11) < 0.6;
        TreePatch& p = patches[{static_cast<int>(std::floor(en.x() / 1000.0)), static_cast<int>(std::floor(en.y() / 1000.0))}];
        const osg::Matrixd at = osg::Matrixd::translate(ground_point(t, frame, en.x(), en.y(), -0.3));
        p.near.set_transform(at);
        p.far.set_transform(at);
        osg::Vec4 leaf = conifer ? osg::Vec4(0.06f, 0.17f, 0.05f, 1) : osg::Vec4(0.13f, 0.27f, 0.06f, 1);
        leaf = osg::Vec4(osg::Vec3(leaf.x(), leaf.y(), leaf.z()) * shade, 1.0f);
        near_tree(p.near, h, conifer, leaf);
        far_tree(p.far, h, conifer, leaf);
      }
    }
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->setName("trees");
  // A patch is detailed within 1.2 km of its centre (trees from 500 m, at least 10 px tall at
  // 1280 x 720), open pyramids to 3 km (4 to 10 px: the trunk and the facets are under a pixel or
  // two), and not drawn beyond, where single trees are a pixel or two and the canopy shader reads.
  for (auto& [key, p] : patches) {
    osg::ref_ptr<osg::LOD> lod = new osg::LOD;
    for (const MeshBuilder* b : {&p.near, &p.far}) {
      osg::ref_ptr<osg::Geode> g = new osg::Geode;
      g->addDrawable(b->build().get());
      lod->addChild(g.get(), b == &p.near ? 0.0f : 1200.0f, b == &p.near ? 1200.0f : 3000.0f);
    }
    root->addChild(lod.get());
  }
  return root;
}

}  // namespace flightsim::scene
