// Starts at rest on the landing gear: on a runway of the default airfield, and the errors.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "fdm/file_error.h"
#include "fdm/ground_start.h"
#include "fdm/scenario.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

const std::string kData = FLIGHTSIM_DATA_DIR;

// The runway scenario: the aircraft stands 10 m past the threshold of 09 on the centreline, on
// concrete, and stays there for the 30 s of the run with the parking brake (the issue's "braked
// ... moves < 1 cm"; the gear's stick-slip anchors hold it to micrometres).
TEST(GroundStart, StandsOnTheRunwayAndStaysThere) {
  const fdm::Scenario sc = fdm::load_scenario(kData + "/scenarios/c172/runway.xml");
  ASSERT_TRUE(sc.heightfield);
  EXPECT_TRUE(sc.controls.parking_brake);
  const fdm::HeightfieldTerrain& field = *sc.heightfield;
  const fdm::PavedArea& rwy = field.parameters().airfield.runway;
  const Eigen::Vector2d en = field.local_from_geodetic(sc.initial.position.latitude_rad, sc.initial.position.longitude_rad);
  const Eigen::Vector2d along(std::sin(rwy.heading_rad), std::cos(rwy.heading_rad));
  const Eigen::Vector2d from_centre = en - rwy.centre_en_m;
  // The reference point (the empty CG) is placed 10 m past the threshold on the centreline; while
  // it settles, the struts compress and the nose pitches about the braked main wheels, which
  // moves the point a few centimetres (6 cm along, 2 mm across here): 0.1 m and 0.01 m.
  EXPECT_NEAR(from_centre.dot(along), 10.0 - 0.5 * rwy.length_m, 0.1);
  EXPECT_NEAR(from_centre.x() * along.y() - from_centre.y() * along.x(), 0.0, 0.01);
  EXPECT_NEAR(sc.initial.attitude.heading_rad, rwy.heading_rad, 1e-3);
  EXPECT_EQ(field.surface_at(en), fdm::Surface::Concrete);

  std::vector<fdm::TrajectoryPoint> points;
  fdm::run_scenario(sc, fdm::load_vehicle(sc.vehicle_file), [&](const fdm::TrajectoryPoint& p) { points.push_back(p); });
  const fdm::TrajectoryPoint &a = points.front(), &b = points.back();
  const double moved_m = std::hypot(b.x_ecef_m - a.x_ecef_m, b.y_ecef_m - a.y_ecef_m, b.z_ecef_m - a.z_ecef_m);
  EXPECT_LT(moved_m, 0.01);
  EXPECT_EQ(b.on_ground, 1.0);
  EXPECT_EQ(b.engine_rpm, 0.0);  // not started
  EXPECT_LT(std::abs(b.vn_mps) + std::abs(b.ve_mps) + std::abs(b.vd_mps), 1e-3);
  // Wings nearly level, nose slightly up: the 172 sits on its nose wheel 2-3 deg nose up.
  EXPECT_LT(std::abs(b.roll_deg), 0.5);
  EXPECT_GT(b.pitch_deg, 1.0);
  EXPECT_LT(b.pitch_deg, 4.0);
}

std::string ground_scenario(const std::string& start) {
  return "<scenario name=\"g\"><vehicle file=\"" + kData +
         "/aircraft/c172/aircraft.xml\"/><earth model=\"wgs84_rotating\"/>"
         "<environment><terrain model=\"default_airfield\"/></environment><ground_start>" +
         start + "</ground_start><run><duration>1</duration><step>0.002</step><output_interval>1</output_interval></run></scenario>";
}

TEST(GroundStart, BadStartsAreNamed) {
  try {
    fdm::parse_scenario(ground_scenario("<runway end=\"18\"/>"), "rwy.xml");
    FAIL() << "accepted a runway the airfield does not have";
  } catch (const fdm::FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rwy.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("end=\"18\""), std::string::npos) << what;
  }
  // A vehicle without gear cannot stand.
  const std::string sphere = "<scenario name=\"g\"><vehicle file=\"" + kData +
                             "/aircraft/nasa_sphere/aircraft.xml\"/><earth model=\"wgs84_rotating\"/><ground_start>"
                             "<latitude>0</latitude><longitude>0</longitude></ground_start><run><duration>1</duration>"
                             "<step>0.01</step><output_interval>1</output_interval></run></scenario>";
  try {
    fdm::parse_scenario(sphere, "sphere.xml");
    FAIL() << "a sphere stood on no gear";
  } catch (const fdm::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("does not carry it"), std::string::npos) << e.what();
  }
}

// Both ends of the runway: the threshold of 27 faces the other way, 1200 m east of that of 09.
TEST(GroundStart, RunwayEnds) {
  const fdm::HeightfieldTerrain field(fdm::default_heightfield());
  const auto r09 = fdm::runway_position(field, "09", 0.0), r27 = fdm::runway_position(field, "27", 0.0);
  ASSERT_TRUE(r09 && r27);
  EXPECT_FALSE(fdm::runway_position(field, "18", 0.0));
  const Eigen::Vector2d a = field.local_from_geodetic(r09->position.latitude_rad, r09->position.longitude_rad);
  const Eigen::Vector2d b = field.local_from_geodetic(r27->position.latitude_rad, r27->position.longitude_rad);
  EXPECT_NEAR((b - a).norm(), field.parameters().airfield.runway.length_m, 1e-6);
  EXPECT_NEAR(std::remainder(r27->heading_rad - r09->heading_rad, 2 * M_PI), M_PI, 1e-12);
}

}  // namespace
