// The runway's lights: lit at night where an edge light stands, off by day.
#include <gtest/gtest.h>

#include <cmath>

#include "render_fixture.h"
#include "scene/terrain_mesh.h"

namespace flightsim::test {
namespace {

// The brightest pixel sum within 1 px of the picture of a point of the local frame (a light is
// drawn 4 px across; the runway's white side stripe, 3 m away, is 3 px away 240 m out).
int brightest_near(const osg::Image& img, const scene::FrameCamera& fc, const osg::Vec3d& local) {
  const osg::Vec3d ndc = local * fc.view * fc.projection;
  const int cx = static_cast<int>((ndc.x() + 1.0) * 0.5 * kWidth), cy = static_cast<int>((1.0 - ndc.y()) * 0.5 * kHeight);
  int best = 0;
  for (int y = cy - 1; y <= cy + 1; ++y)
    for (int x = cx - 1; x <= cx + 1; ++x) {
      if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue;
      const Rgb p = pixel(img, x, y);
      best = std::max(best, p.r + p.g + p.b);
    }
  return best;
}

TEST(RenderLights, TheRunwayEdgeLightsShineAtNightAndAreOffByDay) {
  scene::Scene& s = flat_scene();
  const fdm::rt::Snapshot snap = on_threshold(s);
  scene::FrameRequest r;
  r.view = scene::View::Chase;
  r.aspect = static_cast<double>(kWidth) / kHeight;
  r.show_aircraft = false;
  // The right edge light 240 m down the runway (every 60 m, 3 m outside the edge, 0.35 m up).
  const fdm::PavedArea& rw = s.terrain().parameters().airfield.runway;
  const Eigen::Vector2d along(std::sin(rw.heading_rad), std::cos(rw.heading_rad)), right(along.y(), -along.x());
  const Eigen::Vector2d en = rw.centre_en_m + (240.0 - 0.5 * rw.length_m) * along + (0.5 * rw.width_m + 3.0) * right;
  const osg::Vec3d light = scene::ground_point(s.terrain(), s.frame(), en.x(), en.y()) + osg::Vec3d(0, 0, 0.35);
  r.local_time_h = 23.0;
  const osg::ref_ptr<osg::Image> night = renderer().render(s, snap, r);
  const int lit = brightest_near(*night, s.update(snap, r), light);
  r.local_time_h = 12.0;
  const osg::ref_ptr<osg::Image> day = renderer().render(s, snap, r);
  // At night the grass around is below 60 (sum of channels) and a light is near white; by day the
  // sunlit grass is 200-400 and nothing there is white.
  EXPECT_GT(lit, 600) << "an edge light at night";
  EXPECT_LT(brightest_near(*day, s.update(snap, r), light), 500) << "no light by day";
}

}  // namespace
}  // namespace flightsim::test
