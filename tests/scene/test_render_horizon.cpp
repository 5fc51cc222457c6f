// Camera geometry on 320x240 renders of the level airfield (no hills, no fog, no aircraft drawn):
// the horizon lies where the pinhole camera puts it, moves with pitch, tilts with roll; the sky is
// above it, the ground below; on the threshold the runway is centred ahead.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/scenario_state.h"
#include "render_fixture.h"

namespace flightsim::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

scene::FrameRequest geometry_request() {
  scene::FrameRequest r;
  r.view = scene::View::Cockpit;
  r.view_parameters.seat = scene::CockpitVisual{};
  r.view_parameters.seat->eye_body_m = osg::Vec3d(0.1, 0.0, -0.5);  // on the centreline
  r.view_parameters.seat->head_pitch_deg = 0.0;                     // looking level
  r.visibility_m = 1e7;  // no fog: a sharp horizon
  r.show_aircraft = false;
  return r;
}

struct Shot {
  osg::ref_ptr<osg::Image> image;
  double focal_px;   // (H / 2) / tan(vfov / 2)
  double dip_rad;    // depression of the terrain's far edge: eye height plus the Earth's drop
};

Shot shoot(const fdm::rt::Snapshot& s) {
  Shot shot;
  shot.image = renderer().render(flat_scene(), s, geometry_request());
  // vfov of the cockpit view: read it back from the same rig the renderer used.
  const scene::Pose pose = flat_scene().frame().pose(s);
  const scene::CameraSetup cam = scene::camera_for(scene::View::Cockpit, pose, geometry_request().view_parameters);
  shot.focal_px = 0.5 * kHeight / std::tan(0.5 * cam.vfov_deg * kDeg);
  // The level ground ends at the grid's east edge, 16 km from the origin; beyond it the sky
  // dome's haze. D = 16 km + 600 m from the threshold; drop D^2 / 2R with R = 6.38e6 m.
  const double D = 16600.0, eye_h = 1.33 + 0.5;
  shot.dip_rad = std::atan((eye_h + D * D / (2.0 * 6.38e6)) / D);
  return shot;
}

double mean_horizon_row(const osg::Image& img) {
  double sum = 0.0;
  for (int x = 0; x < kWidth; ++x) sum += horizon_row(img, x);
  return sum / kWidth;
}

TEST(RenderHorizon, LevelOnTheRunwayTheHorizonIsStraightAtThePredictedRow) {
  const Shot shot = shoot(on_threshold(flat_scene()));
  // The first ground row's top edge is the image coordinate of the horizon line.
  const double predicted = 0.5 * kHeight + shot.focal_px * std::tan(shot.dip_rad);
  int lo = kHeight, hi = -1;
  for (int x = 0; x < kWidth; ++x) {
    const int y = horizon_row(*shot.image, x);
    lo = std::min(lo, y);
    hi = std::max(hi, y);
    ASSERT_NEAR(y, predicted, 2.0) << "column " << x;
  }
  EXPECT_LE(hi - lo, 1) << "the horizon is not straight";
}

TEST(RenderHorizon, SkyAboveGroundBelow) {
  const Shot shot = shoot(on_threshold(flat_scene()));
  int sky = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool s = is_sky(pixel(*shot.image, x, y));
      sky += s;
      if (y < 100) {
        ASSERT_TRUE(s) << "not sky at " << x << "," << y;
      }
      if (y > 140) {
        ASSERT_FALSE(s) << "sky below the horizon at " << x << "," << y;
      }
    }
  // About half: the horizon is at the centre row (a black or one-colour image fails here).
  EXPECT_NEAR(static_cast<double>(sky) / (kWidth * kHeight), 0.5, 0.03);
}

TEST(RenderHorizon, PitchUpTenDegreesMovesItDownByTheFocalLengthTimesTheTangent) {
  const Shot level = shoot(on_threshold(flat_scene()));
  const Shot up = shoot(on_threshold(flat_scene(), 10.0));
  const double predicted = level.focal_px * (std::tan(10.0 * kDeg + level.dip_rad) - std::tan(level.dip_rad));
  EXPECT_NEAR(mean_horizon_row(*up.image) - mean_horizon_row(*level.image), predicted, 2.0);
  EXPECT_GT(predicted, 35.0);  // ~41 px: the test can tell a pitch error from noise
}

// The horizon's tilt in the image [deg], positive when it falls to the right: a least-squares
// line through its pixel edge in every column clear of the borders.
double horizon_tilt_deg(const osg::Image& img) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int x = 0; x < kWidth; ++x) {
    const int y = horizon_row(img, x);
    if (y < 3 || y > kHeight - 3) continue;
    const double cx = x + 0.5;
    n += 1;
    sx += cx;
    sy += y;
    sxx += cx * cx;
    sxy += cx * y;
  }
  EXPECT_GT(n, 0.8 * kWidth) << "the horizon is not across the image";
  return std::atan((n * sxy - sx * sy) / (n * sxx - sx * sx)) / kDeg;
}

TEST(RenderHorizon, RollThirtyDegreesTiltsItThirtyDegrees) {
  const Shot shot = shoot(on_threshold(flat_scene(), 0.0, 30.0));
  // Right wing down: the world turns anticlockwise in the image, the horizon rises to the right
  // (rows count downwards, so the slope is negative).
  EXPECT_NEAR(horizon_tilt_deg(*shot.image), -30.0, 1.0);
}

// Over lat 0, lon 0 (the C172's cruise scenario), 5,300 km from the airfield at 47 N 8 E: the
// verticals there and at the airfield, whose ENU the scene is drawn in, are 48 deg apart. The
// horizon (the sky dome's, no terrain is that far) must be the vehicle's, level with its wings
// as the attitude indicator shows them. With the airfield's vertical it was tilted by 48 deg.
fdm::rt::Snapshot over_the_equator(double roll_deg) {
  return render::placed_snapshot(fdm::Geodetic{0.0, 0.0, 914.0}, 90.0, 0.0, roll_deg);
}

TEST(RenderHorizon, FarFromTheAirfieldALevelAircraftSeesItLevelWhereTheSkyEnds) {
  const Shot shot = shoot(over_the_equator(0.0));
  EXPECT_NEAR(horizon_tilt_deg(*shot.image), 0.0, 1.0);
  // The dome's haze blends in over the first 0.06 rad below its level (shaders/common.glsl,
  // withGroundHaze): the sky ends between the centre row and that depression.
  const double row = mean_horizon_row(*shot.image);
  EXPECT_GE(row, 0.5 * kHeight - 1.0);
  EXPECT_LE(row, 0.5 * kHeight + shot.focal_px * std::tan(0.06) + 1.0);
}

TEST(RenderHorizon, FarFromTheAirfieldRollTiltsItByTheRoll) {
  EXPECT_NEAR(horizon_tilt_deg(*shoot(over_the_equator(20.0)).image), -20.0, 1.0);
}

// Where a body point falls in the image of a frame: column and row [px], rows down.
osg::Vec2d image_of(const osg::Vec3d& body_m, const fdm::rt::Snapshot& s, const scene::FrameCamera& fc) {
  const osg::Vec3d ndc = body_m * scene::LocalFrame::model_matrix(flat_scene().frame().pose(s)) * fc.view * fc.projection;
  return {0.5 * (ndc.x() + 1.0) * kWidth, 0.5 * (1.0 - ndc.y()) * kHeight};
}

TEST(RenderHorizon, FarFromTheAirfieldTheChaseViewShowsTheWingsLevelWithTheHorizon) {
  scene::FrameRequest r = geometry_request();
  r.view = scene::View::Chase;
  const fdm::rt::Snapshot s = over_the_equator(0.0);
  const osg::ref_ptr<osg::Image> image = renderer().render(flat_scene(), s, r);
  const scene::FrameCamera fc = flat_scene().update(s, r);
  // The chase camera pitches down onto the aircraft but never rolls: the horizon is level, and
  // so is the line from wing tip to wing tip of the level aircraft seen from behind. With the
  // airfield's vertical the horizon was level too, the aircraft banked 48 deg against it.
  const osg::Vec2d left = image_of({0.0, -5.0, 0.0}, s, fc), right = image_of({0.0, 5.0, 0.0}, s, fc);
  const double wings_deg = std::atan2(right.y() - left.y(), right.x() - left.x()) / kDeg;
  EXPECT_NEAR(horizon_tilt_deg(*image), 0.0, 1.0);
  EXPECT_NEAR(wings_deg, 0.0, 1.0);
}

bool is_grass(const Rgb& p) { return p.g > p.r + 15 && p.g > p.b + 15; }

TEST(RenderHorizon, OnTheThresholdTheRunwayIsCentredAhead) {
  const Shot shot = shoot(on_threshold(flat_scene()));
  const int horizon = horizon_row(*shot.image, kWidth / 2);
  int rows = 0, last_width = 0;
  // Rows 10..16 below the horizon see the runway 42..26 m ahead (short of the first connector,
  // 45 m in), with grass on both sides.
  for (int y = horizon + 10; y <= horizon + 16; ++y) {
    // The paved run around the centre column (the taxiway further left is another run).
    int left = kWidth / 2, right = kWidth / 2;
    ASSERT_FALSE(is_grass(pixel(*shot.image, left, y))) << "grass ahead in row " << y;
    while (left > 0 && !is_grass(pixel(*shot.image, left - 1, y))) --left;
    while (right < kWidth - 1 && !is_grass(pixel(*shot.image, right + 1, y))) ++right;
    ASSERT_GE(left, 1) << "no grass left of the runway in row " << y;
    ASSERT_LE(right, kWidth - 2) << "no grass right of the runway in row " << y;
    EXPECT_NEAR(0.5 * (left + right + 1), 0.5 * kWidth, 2.0) << "row " << y;
    EXPECT_GE(right - left, last_width) << "the runway should widen towards the viewer";
    last_width = right - left;
    ++rows;
  }
  EXPECT_EQ(rows, 7);
  EXPECT_GT(last_width, 200);  // 30 m wide at 26 m: about 260 px
}

}  // namespace
}  // namespace flightsim::test
