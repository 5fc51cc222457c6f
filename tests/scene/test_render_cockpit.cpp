// The cockpit's instruments show the snapshot: renders of one gauge face-on (the eye 0.22 m in
// front of its centre, along its normal, on the 320x240 renderer), where the needle's angle and
// the attitude indicator's horizon are measured in the image and compared with what the value
// says; the head turns with the pan API.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include <osgDB/WriteFile>

#include "render/render_options.h"
#include "render/scenario_state.h"
#include "render_fixture.h"

namespace flightsim::test {
namespace {

using instruments::InstrumentKind;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKt = 1852.0 / 3600.0;
const std::filesystem::path kAircraft = std::filesystem::path(FLIGHTSIM_DATA_DIR) / "aircraft";

// A picture of one gauge of an aircraft's panel, face-on.
struct GaugeShot {
  scene::Scene& scene = flat_scene();
  fdm::rt::Snapshot snapshot;
  scene::FrameRequest request;
  const scene::CockpitPanel::Gauge* gauge = nullptr;
  GaugeShot(const std::string& aircraft, InstrumentKind kind) {
    scene.set_aircraft(kAircraft / aircraft);
    for (const scene::CockpitPanel::Gauge& g : scene.panel().gauges())
      if (g.spec.kind == kind) gauge = &g;
    snapshot = render::placed_snapshot(scene.terrain(), Eigen::Vector2d(0.0, 200.0), 1.0, 92.0);
    snapshot.time_s = 1.0;
    request.view = scene::View::Cockpit;
    request.aspect = static_cast<double>(kWidth) / kHeight;
    if (!gauge) return;
    // Looking along -normal from 0.22 m: yaw and pitch of that direction in body axes.
    const osg::Vec3d look = -normal();
    scene::CockpitVisual seat;
    seat.eye_body_m = centre() + normal() * 0.22;
    seat.head_pitch_deg = -std::asin(look.z()) / kDeg;  // z down: a look downwards is a negative pitch
    request.view_parameters.seat = seat;
    request.view_parameters.cockpit_yaw_deg = std::atan2(look.y(), look.x()) / kDeg;
  }
  ~GaugeShot() { scene.set_aircraft(kAircraft / "c172"); }  // the shared scene's default

  // The dial's centre and its normal (towards the pilot) in body axes.
  osg::Vec3d centre() const { return osg::Vec3d(0, 0, 0) * gauge->face_to_body; }
  osg::Vec3d normal() const {
    osg::Vec3d n = osg::Matrixd::transform3x3(osg::Vec3d(0, 0, 1), gauge->face_to_body);
    n.normalize();
    return n;
  }
  osg::ref_ptr<osg::Image> render() {
    osg::ref_ptr<osg::Image> img = renderer().render(scene, snapshot, request);
    if (const char* dir = std::getenv("FLIGHTSIM_TEST_IMAGES"))  // to look at what was measured
      osgDB::writeImageFile(*img, std::string(dir) + "/" + instruments::kind_name(gauge->spec.kind).data() + ".png");
    return img;
  }
  // Pixel (column, row from the top) of a point of the dial's plane (u right, v up) [m].
  osg::Vec2d project(double u, double v) {
    const scene::FrameCamera fc = scene.update(snapshot, request);
    const osg::Vec3d ndc = osg::Vec3d(u, v, 0) * gauge->face_to_body *
                           scene::LocalFrame::model_matrix(scene.frame().pose(snapshot)) * fc.view * fc.projection;
    return {(ndc.x() + 1.0) * 0.5 * kWidth, (1.0 - ndc.y()) * 0.5 * kHeight};
  }
};

int brightness(const Rgb& p) { return p.r + p.g + p.b; }

// The needle's angle (deg clockwise from 12 o'clock) from the bright pixels on the annulus from
// 0.17 to 0.36 face radii: inside the numbers (three digits centred 0.58 radii out reach in to
// 0.39) and the ticks (from 0.78), outside the hub (0.07). Pixel-weighted circular mean; -999
// when no pixel is bright. With `near_deg`, only the pixels within 50 deg of it (one of two needles).
double needle_angle_deg(const osg::Image& img, const osg::Vec2d& c, double R_px, double near_deg = -999.0) {
  double sx = 0.0, sy = 0.0;
  for (int y = static_cast<int>(c.y() - R_px); y <= static_cast<int>(c.y() + R_px); ++y)
    for (int x = static_cast<int>(c.x() - R_px); x <= static_cast<int>(c.x() + R_px); ++x) {
      const double dx = x + 0.5 - c.x(), dy = y + 0.5 - c.y(), r = std::hypot(dx, dy);
      if (r < 0.17 * R_px || r > 0.36 * R_px || brightness(pixel(img, x, y)) < 360) continue;
      const double a = std::atan2(dx, -dy);
      if (near_deg > -999.0 && std::abs(std::remainder(a / kDeg - near_deg, 360.0)) > 50.0) continue;
      sx += std::sin(a);
      sy += std::cos(a);
    }
  return sx == 0.0 && sy == 0.0 ? -999.0 : std::atan2(sx, sy) / kDeg;
}

double angle_diff_deg(double a, double b) { return std::remainder(a - b, 360.0); }

// The gauge's dial radius in the picture's pixels.
double dial_radius_px(GaugeShot& shot) {
  return (shot.project(shot.gauge->radius_m, 0) - shot.project(0, 0)).length();
}

TEST(RenderCockpit, TheAirspeedNeedlePointsAtTheSnapshotsAirspeed) {
  GaugeShot shot("c172", InstrumentKind::Airspeed);
  ASSERT_NE(shot.gauge, nullptr) << "the C172's panel.xml has an airspeed indicator";
  const osg::Vec2d c = shot.project(0, 0);
  const double R_px = dial_radius_px(shot);
  ASSERT_GT(R_px, 25.0) << "the dial fills the picture";
  osg::ref_ptr<osg::Image> images[2];
  const double speeds_kt[2] = {65.0, 120.0};
  for (int k = 0; k < 2; ++k) {
    shot.snapshot.instruments.indicated_airspeed_mps = speeds_kt[k] * kKt;
    images[k] = shot.render();
    const double expected = shot.gauge->spec.scale.angle_deg(speeds_kt[k] * kKt);
    // The needle is about 2 px wide 7 to 15 px out: its pixels' mean direction is within 3 deg of
    // its axis (half a pixel at 10 px is 3 deg).
    EXPECT_NEAR(angle_diff_deg(needle_angle_deg(*images[k], c, R_px), expected), 0.0, 3.0)
        << speeds_kt[k] << " kt: the scale puts the needle at " << expected << " deg";
  }
  // The two pictures differ on the dial and the dial is not black: its ticks and numbers are bright.
  int differing = 0, bright = 0;
  for (int y = static_cast<int>(c.y() - R_px); y <= static_cast<int>(c.y() + R_px); ++y)
    for (int x = static_cast<int>(c.x() - R_px); x <= static_cast<int>(c.x() + R_px); ++x) {
      const Rgb a = pixel(*images[0], x, y), b = pixel(*images[1], x, y);
      differing += std::abs(brightness(a) - brightness(b)) > 150;
      bright += brightness(a) > 360;
    }
  EXPECT_GT(differing, 30);
  EXPECT_GT(bright, 100);
}

// The C172's flaps indicator has a scale (it had none): a bright mark at every 10 deg of flap on
// the quarter turn from 60 deg (up) to 150 deg (full, 30 deg), the face dark where no mark is
// (the opposite quarter); and the needle at half flaps points half way, at 105 deg.
TEST(RenderCockpit, TheFlapsIndicatorHasAScaleAndItsNeedleShowsTheFlaps) {
  GaugeShot shot("c172", InstrumentKind::FlapsTrim);
  ASSERT_NE(shot.gauge, nullptr) << "the C172's panel.xml has a flaps indicator";
  const osg::Vec2d c = shot.project(0, 0);
  const double R_px = dial_radius_px(shot);
  ASSERT_GT(R_px, 25.0) << "the dial fills the picture";
  shot.snapshot.surfaces.flaps = 0.5;
  osg::ref_ptr<osg::Image> img = shot.render();
  // The major ticks run from 0.78 to 0.97 radii, 0.045 radii wide: sample their middle, 0.87.
  auto at = [&](double angle_deg) {
    const double a = angle_deg * kDeg;
    return brightness(pixel(*img, static_cast<int>(c.x() + 0.87 * R_px * std::sin(a)),
                            static_cast<int>(c.y() - 0.87 * R_px * std::cos(a))));
  };
  for (double mark : {60.0, 90.0, 120.0, 150.0}) EXPECT_GT(at(mark), 360) << "a mark at " << mark << " deg";
  for (double none : {240.0, 270.0, 300.0}) EXPECT_LT(at(none), 200) << "no mark at " << none << " deg";
  // As for the airspeed needle: within 3 deg (half a pixel at 10 px).
  EXPECT_NEAR(angle_diff_deg(needle_angle_deg(*img, c, R_px), 105.0), 0.0, 3.0);
}

// The R44's dual tachometer: the engine and rotor needles at their own percentages.
TEST(RenderCockpit, TheR44sTachometerNeedlesShowEngineAndRotorRpm) {
  GaugeShot shot("r44", InstrumentKind::DualTachometer);
  ASSERT_NE(shot.gauge, nullptr) << "the R44's panel.xml has a dual tachometer";
  const osg::Vec2d c = shot.project(0, 0), edge = shot.project(shot.gauge->radius_m, 0);
  const double R_px = (edge - c).length();
  // Both needles together at 102 % (one direction), then the rotor alone at 80 %.
  const double engine_100 = shot.gauge->spec.full_scale / (2 * std::numbers::pi / 60.0);
  const double rotor_100 = shot.gauge->spec.full_scale_2 / (2 * std::numbers::pi / 60.0);
  shot.snapshot.instruments.engine_rpm = 1.02 * engine_100;
  shot.snapshot.instruments.rotor_rpm = 1.02 * rotor_100;
  EXPECT_NEAR(angle_diff_deg(needle_angle_deg(*shot.render(), c, R_px), shot.gauge->spec.scale.angle_deg(1.02)), 0.0,
              3.0);
  shot.snapshot.instruments.engine_rpm = 0.0;  // engine needle at the scale's stop (50 %)
  shot.snapshot.instruments.rotor_rpm = 0.80 * rotor_100;
  const double rotor_angle = shot.gauge->spec.scale.angle_deg(0.80), engine_angle = shot.gauge->spec.scale.angle_deg(0.0);
  // Two needles 125 deg apart: each measured on its own side.
  const osg::ref_ptr<osg::Image> img = shot.render();
  EXPECT_NEAR(angle_diff_deg(needle_angle_deg(*img, c, R_px, rotor_angle), rotor_angle), 0.0, 3.0);
  EXPECT_NEAR(angle_diff_deg(needle_angle_deg(*img, c, R_px, engine_angle), engine_angle), 0.0, 3.0);
}

// The attitude indicator's horizon, fitted to the sky/ground boundary inside 0.7 face radii:
// tilted by the roll (its right end up in a right bank), offset by the pitch (30 deg per face
// radius: nose up, the horizon goes down).
struct Horizon {
  double angle_deg, offset_px;  // counter-clockwise in the image; below the centre positive
};
Horizon fit_horizon(const osg::Image& img, const osg::Vec2d& c, double R_px) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int x = static_cast<int>(c.x() - 0.5 * R_px); x <= static_cast<int>(c.x() + 0.5 * R_px); ++x) {
    // The boundary: midway between the last sky row and the first ground row below it (the
    // white horizon line lies between them).
    int last_sky = -1;
    for (int y = static_cast<int>(c.y() - 0.7 * R_px); y < static_cast<int>(c.y() + 0.7 * R_px); ++y) {
      const Rgb p = pixel(img, x, y);
      if (p.b > p.r + 40) last_sky = y;
      // Ground: brown (a sum of about 130 in the cabin's light), not the aircraft symbol's orange
      // over it (about 280).
      if (last_sky >= 0 && p.r > p.b + 30 && brightness(p) < 200) {
        const double dx = x + 0.5 - c.x(), dy = 0.5 * (last_sky + 1 + y) - c.y();
        n += 1;
        sx += dx;
        sy += dy;
        sxx += dx * dx;
        sxy += dx * dy;
        break;
      }
    }
  }
  if (n < 10) return {-999, -999};
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), offset = (sy - slope * sx) / n;
  return {-std::atan(slope) / kDeg, offset};
}

TEST(RenderCockpit, TheAttitudeIndicatorsHorizonFollowsPitchAndRoll) {
  GaugeShot shot("c172", InstrumentKind::Attitude);
  ASSERT_NE(shot.gauge, nullptr);
  const osg::Vec2d c = shot.project(0, 0), edge = shot.project(shot.gauge->radius_m, 0);
  const double R_px = (edge - c).length();
  // Roll 20 deg right: the horizon tilts 20 deg counter-clockwise through the centre. The fit
  // over about 35 columns of 1 px steps: within 1.5 deg and 1 px.
  shot.snapshot.sample.roll_deg = 20.0;
  Horizon h = fit_horizon(*shot.render(), c, R_px);
  EXPECT_NEAR(h.angle_deg, 20.0, 1.5);
  EXPECT_NEAR(h.offset_px, 0.0, 1.0);
  // Pitch 8 deg up, wings level: level, 8/30 of the ball's radius (0.97 R) below the centre.
  shot.snapshot.sample.roll_deg = 0.0;
  shot.snapshot.sample.pitch_deg = 8.0;
  h = fit_horizon(*shot.render(), c, R_px);
  EXPECT_NEAR(h.angle_deg, 0.0, 1.5);
  EXPECT_NEAR(h.offset_px, 8.0 / 30.0 * 0.97 * R_px, 1.0);
}

// The pan API turns the head within its reach, and the hat at its rate.
TEST(CameraRig, TheHeadPansWithinItsReach) {
  scene::ViewParameters p;
  scene::pan_head(p, 30.0, -10.0);
  EXPECT_DOUBLE_EQ(p.cockpit_yaw_deg, 30.0);
  EXPECT_DOUBLE_EQ(p.cockpit_pitch_deg, -10.0);
  scene::pan_head(p, 500.0, 500.0);
  EXPECT_DOUBLE_EQ(p.cockpit_yaw_deg, scene::kHeadYawLimitDeg);
  EXPECT_DOUBLE_EQ(p.cockpit_pitch_deg, scene::kHeadPitchLimitDeg);
  scene::centre_head(p);
  scene::hat_pan(p, -1, 1, 0.5);  // held left and up for half a second
  EXPECT_DOUBLE_EQ(p.cockpit_yaw_deg, -0.5 * scene::kHatRateDegPerS);
  EXPECT_DOUBLE_EQ(p.cockpit_pitch_deg, 0.5 * scene::kHatRateDegPerS);
}

// A head turned 90 deg right looks along the right wing: the camera's view direction is the
// body's y axis.
TEST(CameraRig, AHeadTurnedRightLooksAlongTheRightWing) {
  scene::Pose pose;
  pose.enu_from_body = Eigen::Matrix3d::Identity();
  scene::ViewParameters p;
  p.seat = scene::CockpitVisual{};
  p.seat->head_pitch_deg = 0.0;
  scene::pan_head(p, 90.0, 0.0);
  const scene::CameraSetup cam = scene::camera_for(scene::View::Cockpit, pose, p);
  // The eye looks along -z of its own frame: that direction in the world.
  const osg::Vec3d look = osg::Matrixd::transform3x3(cam.view, osg::Vec3d(0, 0, -1));
  EXPECT_NEAR(look.x(), 0.0, 1e-9);
  EXPECT_NEAR(look.y(), 1.0, 1e-9);
  EXPECT_NEAR(look.z(), 0.0, 1e-9);
}

// flightsim-render --look-deg YAW,PITCH: the head's turn, and a clear refusal beyond its reach.
TEST(RenderOptions, LookDegIsTheHeadsTurn) {
  const std::vector<std::string> base = {"s.xml", "-o", "x.png", "--look-deg"};
  auto with = [&](const std::string& v) {
    std::vector<std::string> a = base;
    a.push_back(v);
    return render::parse_render_options(a);
  };
  const render::RenderOptions o = with("-45,10.5");
  EXPECT_DOUBLE_EQ(o.look_yaw_deg, -45.0);
  EXPECT_DOUBLE_EQ(o.look_pitch_deg, 10.5);
  EXPECT_THROW(with("45"), render::UsageError);
  EXPECT_THROW(with("200,0"), render::UsageError);
  EXPECT_THROW(with("0,x"), render::UsageError);
}

}  // namespace
}  // namespace flightsim::test
