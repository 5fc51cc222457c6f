// The aircraft's model comes from its folder: data/aircraft/r44/visual.xml draws the R44, whose
// turning rotor is a translucent disc; a malformed visual.xml is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "fdm/file_error.h"
#include "render/scenario_state.h"
#include "render_fixture.h"

namespace flightsim::test {
namespace {

const std::filesystem::path kAircraft = std::filesystem::path(FLIGHTSIM_DATA_DIR) / "aircraft";

// 20 m over the field north of the runway, heading 092, seen in the orbit view (from the right,
// behind, 12 deg above): the rotor disc is an ellipse over the ground and the sky.
struct Shot {
  scene::Scene& scene = flat_scene();
  fdm::rt::Snapshot snapshot;
  scene::FrameRequest request;
  Shot() {
    snapshot = render::placed_snapshot(scene.terrain(), Eigen::Vector2d(0.0, 200.0), 20.0, 92.0);
    snapshot.time_s = 1.0;
    request.view = scene::View::Orbit;
  }
  osg::ref_ptr<osg::Image> render(const std::string& aircraft, double rotor_rpm, bool with_aircraft = true) {
    scene.set_aircraft(kAircraft / aircraft);
    snapshot.instruments.rotor_rpm = rotor_rpm;
    request.show_aircraft = with_aircraft;
    return renderer().render(scene, snapshot, request);
  }
  // Pixel (column, row from the top) of a point in body axes.
  std::pair<int, int> project(const osg::Vec3d& body) {
    const scene::FrameCamera fc = scene.update(snapshot, request);
    const osg::Vec3d ndc = body * scene::LocalFrame::model_matrix(scene.frame().pose(snapshot)) * fc.view * fc.projection;
    return {static_cast<int>((ndc.x() + 1.0) * 0.5 * kWidth), static_cast<int>((1.0 - ndc.y()) * 0.5 * kHeight)};
  }
  ~Shot() { scene.set_aircraft(kAircraft / "c172"); }  // the shared scene's default
};

int difference(const Rgb& a, const Rgb& b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); }

TEST(RenderRotorcraft, TheTurningRotorIsADiscWhereTheC172HasNone) {
  Shot shot;
  shot.request.aspect = static_cast<double>(kWidth) / kHeight;
  const osg::ref_ptr<osg::Image> c172 = shot.render("c172", 0.0);
  const osg::ref_ptr<osg::Image> stopped = shot.render("r44", 0.0);
  const osg::ref_ptr<osg::Image> turning = shot.render("r44", 408.0);
  // Points of the disc (visual.xml: hub -0.05 0 -1.75, radius 5.029 m) abeam the mast, from half
  // to nine tenths of the radius, where the stopped blades (fore and aft at t = 1 s, 0 rpm) are not.
  int inside = 0, changed_from_c172 = 0, changed_from_stopped = 0;
  for (double side : {-1.0, 1.0})
    for (double f = 0.5; f <= 0.9; f += 0.1) {
      const auto [x, y] = shot.project(osg::Vec3d(-0.05, side * f * 5.029, -1.75));
      if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue;
      ++inside;
      // A quarter-opaque grey disc over sky or grass moves a channel by 20 levels or more; 12
      // in the sum of three is well above the renderer's noise (it is deterministic).
      changed_from_c172 += difference(pixel(*turning, x, y), pixel(*c172, x, y)) > 12;
      changed_from_stopped += difference(pixel(*turning, x, y), pixel(*stopped, x, y)) > 12;
    }
  ASSERT_GE(inside, 8) << "the disc is not in the picture: the camera geometry changed";
  EXPECT_GE(changed_from_c172, inside - 1);
  EXPECT_GE(changed_from_stopped, inside - 1);
}

TEST(RenderRotorcraft, TheTailBoomIsDrawnInItsPaint) {
  Shot shot;
  shot.request.aspect = static_cast<double>(kWidth) / kHeight;
  const osg::ref_ptr<osg::Image> r44 = shot.render("r44", 408.0);
  const osg::ref_ptr<osg::Image> empty = shot.render("r44", 408.0, false);
  // Along the boom's axis (from (-2.0, 0, -0.30) to (-6.25, 0, -0.60), 0.2 to 0.1 m thick): white
  // paint in sunlight (every channel above 150), where the world alone shows grass or sky.
  for (double x : {-2.6, -3.2, -3.8}) {
    const double z = -0.30 - 0.30 * (x + 2.0) / -4.25;
    const auto [px, py] = shot.project(osg::Vec3d(x, 0.0, z));
    const Rgb p = pixel(*r44, px, py);
    EXPECT_GT(std::min({p.r, p.g, p.b}), 150) << "at x = " << x << " m: " << p.r << " " << p.g << " " << p.b;
    EXPECT_GT(difference(p, pixel(*empty, px, py)), 60) << "at x = " << x << " m";
  }
}

TEST(RenderRotorcraft, AMalformedVisualFileIsNamedWithItsLine) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "flightsim_visual_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "visual.xml") << "<visual model=\"rotorcraft\">\n<main_rotor>\n<hub>1 2</hub>\n</main_rotor>\n</visual>\n";
  try {
    scene::read_aircraft_visual(dir);
    FAIL() << "no error";
  } catch (const fdm::FileError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.element(), "hub");
    EXPECT_NE(std::string(e.what()).find("visual.xml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(scene::read_aircraft_visual(dir / "no_such_aircraft"), fdm::FileError);
  EXPECT_EQ(scene::read_aircraft_visual(kAircraft / "c172").kind, scene::AircraftVisual::Kind::Airplane);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flightsim::test
