// The heightfield's answer to the FDM (HeightfieldTerrain::at) is its plain forms' to the bit:
// the cell found once for the height, the gradient and the surface, and the paved areas' length
// directions worked out once, give what height_at, gradient_at and the areas' contains() give
// (docs/performance.md, "The leg in body axes"). EXPECT_EQ on doubles: the claim is identity.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fdm/heightfield_terrain.h"

namespace {

const fdm::HeightfieldTerrain& field() {
  static const fdm::HeightfieldTerrain f(fdm::default_heightfield());
  return f;
}

// The surface as the paved areas and the cells give it, each area asked by its own contains().
fdm::Surface plain_surface(const fdm::HeightfieldTerrain& t, const Eigen::Vector2d& en) {
  const fdm::Airfield& f = t.parameters().airfield;
  if (f.runway.contains(en)) return f.runway.surface;
  for (const fdm::PavedArea& a : f.taxiways)
    if (a.contains(en)) return a.surface;
  return t.surface_at(en);  // no area holds it: the cell's own
}

void expect_plain(const fdm::HeightfieldTerrain& t, const Eigen::Vector2d& en_asked) {
  const fdm::Geodetic where = t.geodetic_from_local(en_asked, 0.0);
  const Eigen::Vector2d en = t.local_from_geodetic(where.latitude_rad, where.longitude_rad);
  const fdm::TerrainSample s = t.at(where);
  const Eigen::Vector2d g = t.gradient_at(en);
  EXPECT_EQ(s.elevation_m, t.height_at(en)) << en.transpose();
  EXPECT_EQ(s.normal_ned, Eigen::Vector3d(-g.y(), -g.x(), -1.0).normalized()) << en.transpose();
  EXPECT_EQ(s.surface, plain_surface(t, en)) << en.transpose();
}

TEST(HeightfieldAt, IsItsPlainFormsOverTheGrid) {
  const double half = field().parameters().half_extent_m * 1.1;  // beyond the edges too
  for (int j = 0; j <= 60; ++j)
    for (int i = 0; i <= 60; ++i) expect_plain(field(), {-half + 2.0 * half * i / 60.0, -half + 2.0 * half * j / 60.0});
}

// Across the airfield, on every paved area, its edges and corners, and between them.
TEST(HeightfieldAt, IsItsPlainFormsOnThePavedAreas) {
  const fdm::Airfield& f = field().parameters().airfield;
  int paved_seen = 0;
  std::vector<fdm::PavedArea> areas = f.taxiways;
  areas.push_back(f.runway);
  for (const fdm::PavedArea& a : areas) {
    const Eigen::Vector2d along = a.length_direction();
    const Eigen::Vector2d across(along.y(), -along.x());
    for (double s : {-0.5001, -0.5, -0.3, 0.0, 0.49999, 0.5, 0.6})
      for (double w : {-0.5001, -0.5, 0.0, 0.2, 0.5, 0.5001}) {
        const Eigen::Vector2d en = a.centre_en_m + s * a.length_m * along + w * a.width_m * across;
        expect_plain(field(), en);
        paved_seen += plain_surface(field(), en) != fdm::Surface::Grass;
      }
  }
  EXPECT_GT(paved_seen, 100);  // the areas were hit, not only the grass around them
}

// The chart's longitude: within half a turn of the reference the difference itself, beyond it
// the nearest equivalent (a point a full turn on is the same place, to the turn's rounding).
TEST(HeightfieldAt, LongitudeWrapsBeyondHalfATurn) {
  const fdm::Geodetic& r = field().parameters().airfield.reference;
  for (double d : {0.001, -0.5, 3.0, -3.1})
    EXPECT_NEAR(field().local_from_geodetic(r.latitude_rad, r.longitude_rad + d + 2.0 * std::numbers::pi).x(),
                field().local_from_geodetic(r.latitude_rad, r.longitude_rad + d).x(), 1e-6);
  EXPECT_LT(field().local_from_geodetic(r.latitude_rad, r.longitude_rad + 3.2).x(), 0.0);  // the short way round
}

}  // namespace
