// The terrain that is drawn is the terrain the FDM feels: at 400 points over the whole region,
// a segment along the ellipsoid normal through the drawn OSG geometry meets it at the height
// fdm::HeightfieldTerrain::at() answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <osg/Image>
#include <osgDB/WriteFile>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include "fdm/file_error.h"
#include "fdm/scenario.h"
#include "render_fixture.h"
#include "scene/elevation_image.h"

namespace flightsim::test {
namespace {

// The largest difference [m] between the drawn and the felt height at 400 points over the whole
// region: a low-discrepancy (golden-ratio) sequence over the square; each point must hit the mesh.
double worst_disagreement_m(scene::Scene& s) {
  const fdm::HeightfieldTerrain& t = s.terrain();
  const double half = t.parameters().half_extent_m - 1.0;
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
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
    if (!hit->containsIntersections()) {
      ADD_FAILURE() << "no drawn terrain under " << en.transpose();
      return INFINITY;
    }
    const osg::Vec3d p = hit->getFirstIntersection().getWorldIntersectPoint();
    worst = std::max(worst, std::abs(s.frame().to_geodetic(p).height_m - fdm_h));
  }
  return worst;
}

// Float vertices 16 km out are good to ~1 mm, the chord of one 100 m cell sags 0.2 mm below the
// ellipsoid: 1 cm would flag any mismatch of triangles (a wrong diagonal errs by metres in the hills).
constexpr double kDrawnFeltTolerance_m = 0.01;

TEST(RenderTerrain, DrawnMeshAndFdmTerrainAgreeEverywhere) {
  EXPECT_LT(worst_disagreement_m(default_scene()), kDrawnFeltTolerance_m);
}

TEST(RenderTerrain, RunwayPaintLiesOnTheGroundTheGearTouches) {
  scene::Scene& s = default_scene();
  const fdm::HeightfieldTerrain& t = s.terrain();
  const fdm::PavedArea& rw = t.parameters().airfield.runway;
  const fdm::Geodetic g = t.geodetic_from_local(rw.centre_en_m, 0.0);
  EXPECT_EQ(t.at(g).surface, fdm::Surface::Concrete);
  EXPECT_DOUBLE_EQ(t.at(g).elevation_m, t.parameters().airfield.reference.height_m);
}

// The decoder reads a 16-bit PNG that OSG did not write (tests/data/elevation/make_ridge.py) as the
// same samples as the raw file made beside it: byte order and rows (south first) are right.
TEST(RenderTerrain, ASixteenBitPngIsReadAsTheSameSamplesAsItsR16Twin) {
  const std::filesystem::path dir = std::filesystem::path(FLIGHTSIM_DATA_DIR) / "../tests/data/elevation";
  const fdm::ElevationImage png = scene::read_elevation_image(dir / "ridge.png");
  const fdm::ElevationImage r16 = fdm::read_r16(dir / "ridge.r16");
  EXPECT_EQ(png.width, 257);
  EXPECT_EQ(png.height, 257);
  EXPECT_EQ(png.samples, r16.samples);
}

// An 8-bit grey image has too few levels for terrain (6 m steps over 1500 m): refused, by name.
TEST(RenderTerrain, AnEightBitElevationImageIsRefusedByName) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "flightsim_scene_8bit.png";
  osg::ref_ptr<osg::Image> img = new osg::Image;
  img->allocateImage(4, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE);
  std::fill(img->data(), img->data() + 16, 100);
  ASSERT_TRUE(osgDB::writeImageFile(*img, file.string()));
  try {
    scene::read_elevation_image(file);
    ADD_FAILURE() << "an 8-bit image was accepted";
  } catch (const fdm::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("flightsim_scene_8bit.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a 16-bit grey image, found an 8-bit grey image"), std::string::npos)
        << e.what();
  }
}

// A 16-bit PNG written through OSG, named by a scenario and read through the programs' decoder:
// the FDM's terrain is its grid, and the drawn terrain is where the FDM feels it.
TEST(RenderTerrain, AUserPngTerrainIsDrawnWhereItIsFelt) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "flightsim_scene_elevation";
  std::filesystem::create_directories(dir);
  const int side = 129;
  osg::ref_ptr<osg::Image> img = new osg::Image;
  img->allocateImage(side, side, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT);
  const auto sample = [](int c, int r) {  // a ridge running north-east, r = 0 the south row
    return static_cast<std::uint16_t>(32000.0 + 30000.0 * std::sin(0.09 * (c + r)) * std::cos(0.05 * c));
  };
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) reinterpret_cast<std::uint16_t*>(img->data(0, r))[c] = sample(c, r);
  ASSERT_TRUE(osgDB::writeImageFile(*img, (dir / "ridge.png").string()));
  std::ofstream(dir / "scenario.xml") << R"(<scenario name="png terrain">
  <vehicle file="c172.xml"/><earth model="wgs84_rotating"/>
  <environment><terrain model="default_airfield">
    <elevation file="ridge.png" size="32 km" min="200 m" max="2200 m"/></terrain></environment>
  <initial_state><latitude unit="deg">47</latitude><longitude unit="deg">8</longitude><altitude unit="m">3000</altitude>
    <velocity_ned>50 0 0</velocity_ned><attitude><roll>0</roll><pitch>0</pitch><heading>0</heading></attitude>
    <body_rates>0 0 0</body_rates></initial_state>
  <run><duration>0</duration><step>0.01</step><output_interval>1</output_interval></run>
</scenario>)";
  const fdm::Scenario sc = fdm::load_scenario(dir / "scenario.xml", scene::scenario_options_with_images());
  ASSERT_TRUE(sc.heightfield && sc.heightfield->parameters().elevation);
  const fdm::ElevationGrid& g = *sc.heightfield->parameters().elevation;
  ASSERT_EQ(g.side(), side);
  for (int k = 0; k < side * side; k += 97)
    EXPECT_DOUBLE_EQ(g.node_height_m(k % side, k / side), 200.0 + sample(k % side, k / side) / 65535.0 * 2000.0);
  scene::SceneOptions o;
  o.terrain = sc.heightfield->parameters();
  o.trees = false;
  o.buildings = false;
  scene::Scene s(o);
  EXPECT_EQ(s.terrain().node_height(7, 300), sc.heightfield->node_height(7, 300));
  EXPECT_LT(worst_disagreement_m(s), kDrawnFeltTolerance_m);
}

}  // namespace
}  // namespace flightsim::test
