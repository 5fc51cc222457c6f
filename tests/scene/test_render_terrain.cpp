// The terrain that is drawn is the terrain the FDM feels: at 400 points over the whole region,
// a segment along the ellipsoid normal through the drawn OSG geometry meets it at the height
// fdm::HeightfieldTerrain::at() answers.
#include <gtest/gtest.h>

#include <cmath>

#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include "render_fixture.h"

namespace flightsim::test {
namespace {

TEST(RenderTerrain, DrawnMeshAndFdmTerrainAgreeEverywhere) {
  scene::Scene& s = default_scene();
  const fdm::HeightfieldTerrain& t = s.terrain();
  const double half = t.parameters().half_extent_m - 1.0;
  double worst = 0.0;
  int hits = 0;
  for (int k = 0; k < 400; ++k) {
    // A low-discrepancy (golden-ratio) sequence over the whole square.
    const double u = std::fmod(0.5 + k * 0.6180339887498949, 1.0), v = (k + 0.5) / 400.0;
    const Eigen::Vector2d en((2.0 * u - 1.0) * half, (2.0 * v - 1.0) * half);
    const fdm::Geodetic g = t.geodetic_from_local(en, 0.0);
    const double fdm_h = t.at(g).elevation_m;
    fdm::Geodetic above = g, below = g;
    above.height_m = fdm_h + 200.0;
    below.height_m = fdm_h - 200.0;
    osg::ref_ptr<osgUtil::LineSegmentIntersector> hit =
        new osgUtil::LineSegmentIntersector(s.frame().from_geodetic(above), s.frame().from_geodetic(below));
    osgUtil::IntersectionVisitor iv(hit.get());
    s.terrain_node()->accept(iv);
    ASSERT_TRUE(hit->containsIntersections()) << "no drawn terrain under " << en.transpose();
    const osg::Vec3d p = hit->getFirstIntersection().getWorldIntersectPoint();
    const double drawn_h = s.frame().to_geodetic(p).height_m;
    worst = std::max(worst, std::abs(drawn_h - fdm_h));
    ++hits;
  }
  // Float vertices 16 km out are good to ~1 mm, the chord of one 100 m cell sags 0.2 mm below the
  // ellipsoid: 1 cm would flag any mismatch of triangles (a wrong diagonal errs by metres in the hills).
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(hits, 400);
}

TEST(RenderTerrain, RunwayPaintLiesOnTheGroundTheGearTouches) {
  scene::Scene& s = default_scene();
  const fdm::HeightfieldTerrain& t = s.terrain();
  const fdm::PavedArea& rw = t.parameters().airfield.runway;
  const fdm::Geodetic g = t.geodetic_from_local(rw.centre_en_m, 0.0);
  EXPECT_EQ(t.at(g).surface, fdm::Surface::Concrete);
  EXPECT_DOUBLE_EQ(t.at(g).elevation_m, t.parameters().airfield.reference.height_m);
}

}  // namespace
}  // namespace flightsim::test
