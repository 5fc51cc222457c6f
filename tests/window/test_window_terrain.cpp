// The ground the window draws is the ground the flight is flown over: a scenario over a user's
// elevation file (a 16-bit PNG, read through the scene's OSG decoder) is drawn on that file's
// terrain, its replay too, and a flight from the new-flight dialog goes back to the generated one.
#include <filesystem>

#include "flightsim/window/flight_setup.h"
#include "flightsim/window/scene_view.h"
#include "window_fixture.h"

namespace flightsim::test {
namespace {

const std::filesystem::path kRidge = std::filesystem::path(FLIGHTSIM_SOURCE_DIR) / "tests/data/elevation/ridge_runway_png.xml";

// The drawn terrain's height equals the flown one's (the same generator on the same grid: bit for
// bit) at points across the region, the ridge's included.
void expect_drawn_is_flown(const fdm::HeightfieldTerrain& drawn, const fdm::HeightfieldTerrain& flown) {
  for (double e = -15000.0; e <= 15000.0; e += 2500.0)
    for (double n = -15000.0; n <= 15000.0; n += 2500.0) {
      const Eigen::Vector2d p(e, n);
      ASSERT_EQ(drawn.height_at(p), flown.height_at(p)) << "at east " << e << " m, north " << n << " m";
    }
}

TEST_F(WindowTest, AUserElevationFileIsTheGroundDrawnLiveAndInTheReplay) {
  window::WindowOptions o;
  o.scenario = kRidge;
  window::MainWindow& w = open(o);
  ASSERT_NE(w.session(), nullptr) << "the PNG scenario did not load";
  const auto flown = w.session()->scenario().heightfield;  // a copy: the replay ends the session
  ASSERT_TRUE(flown && flown->parameters().elevation);
  const fdm::HeightfieldTerrain& drawn = w.scene_view()->scene().terrain();
  ASSERT_TRUE(drawn.parameters().elevation);
  expect_drawn_is_flown(drawn, *flown);

  // Its replay is drawn over the same ground (the recording's scenario, decoded again).
  ASSERT_TRUE(wait_until([&] { return w.session()->runtime().snapshot().time_s > 1.0; }, 10000));
  const std::filesystem::path file = w.session()->recording_file();
  w.action("action_record")->trigger();  // stop: the file is closed
  ASSERT_TRUE(w.open_replay(file));
  ASSERT_TRUE(w.scene_view()->scene().terrain().parameters().elevation);
  expect_drawn_is_flown(w.scene_view()->scene().terrain(), *flown);

  // A flight from the dialog's setup is over the generated field again.
  ASSERT_TRUE(w.fly(window::FlightSetup{}));
  EXPECT_FALSE(w.scene_view()->scene().terrain().parameters().elevation);
  expect_drawn_is_flown(w.scene_view()->scene().terrain(), *w.session()->scenario().heightfield);
}

}  // namespace
}  // namespace flightsim::test
