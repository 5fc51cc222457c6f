// A helicopter is known by its rotor, not by its name (fdm::is_rotorcraft: trim and the window).
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "fdm/trim.h"
#include "fdm/vehicle_reader.h"

namespace {

using fdm::is_rotorcraft;

const std::filesystem::path kData = FLIGHTSIM_DATA_DIR;

fdm::Environment air() { return fdm::Environment{}; }

TEST(VehicleKind, TheR44HasARotorTheC172AndTheBrickHaveNone) {
  EXPECT_TRUE(is_rotorcraft(*fdm::load_vehicle(kData / "aircraft/r44/aircraft.xml"), air()));
  EXPECT_FALSE(is_rotorcraft(*fdm::load_vehicle(kData / "aircraft/c172/aircraft.xml"), air()));
  EXPECT_FALSE(is_rotorcraft(*fdm::load_vehicle(kData / "aircraft/nasa_brick/aircraft.xml"), air()));
}

TEST(VehicleKind, TheNameDoesNotMakeAHelicopter) {
  // Named like the R44, but only a mass: no rotor, so not a rotorcraft (the old test of the name
  // said it was).
  std::vector<fdm::MassElement> mass{fdm::MassElement{}};
  mass.front().mass_kg = 1000.0;
  mass.front().inertia_cm_kgm2 = Eigen::Matrix3d::Identity() * 1000.0;
  const fdm::Vehicle named("Robinson R44 Raven II", mass, {});
  EXPECT_FALSE(is_rotorcraft(named, air()));
}

}  // namespace
