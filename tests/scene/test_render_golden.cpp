// Golden images: the default world at 320x240, compared pixel by pixel with a tolerance.
// FLIGHTSIM_UPDATE_GOLDEN=1 rewrites them (look at the new PNGs before committing them).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include "render_fixture.h"

namespace flightsim::test {
namespace {

void compare_with_golden(const std::string& name, const scene::FrameRequest& r) {
  const osg::ref_ptr<osg::Image> img = renderer().render(default_scene(), on_threshold(default_scene(), 2.1), r);
  const std::string path = std::string(FLIGHTSIM_GOLDEN_DIR) + "/" + name + ".png";
  if (std::getenv("FLIGHTSIM_UPDATE_GOLDEN")) {
    ASSERT_TRUE(osgDB::writeImageFile(*img, path));
    GTEST_SKIP() << "wrote " << path;
  }
  const osg::ref_ptr<osg::Image> golden = osgDB::readRefImageFile(path);
  ASSERT_TRUE(golden) << "cannot read " << path;
  ASSERT_EQ(golden->s(), kWidth);
  ASSERT_EQ(golden->t(), kHeight);
  // This machine's Mesa renders bit-identically run to run (platform notes); the tolerance is
  // for other llvmpipe builds: a channel may differ by 12 levels, and 1 % of the pixels (edges
  // rasterized a pixel over) by more.
  int off = 0, sky = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Rgb a = pixel(*img, x, y), b = pixel(*golden, x, y);
      off += std::abs(a.r - b.r) > 12 || std::abs(a.g - b.g) > 12 || std::abs(a.b - b.b) > 12;
      sky += is_sky(a);
    }
  EXPECT_LT(off, kWidth * kHeight / 100) << name << ": " << off << " pixels differ";
  // And the golden itself is a picture: sky and ground both present (a black golden fails).
  EXPECT_GT(sky, kWidth * kHeight / 5);
  EXPECT_LT(sky, kWidth * kHeight * 4 / 5);
}

TEST(RenderGolden, ChaseAtNoon) {
  scene::FrameRequest r;
  r.view = scene::View::Chase;
  compare_with_golden("chase_noon", r);
}

TEST(RenderGolden, OrbitInTheEvening) {
  scene::FrameRequest r;
  r.view = scene::View::Orbit;
  r.local_time_h = 19.5;
  compare_with_golden("orbit_evening", r);
}

}  // namespace
}  // namespace flightsim::test
