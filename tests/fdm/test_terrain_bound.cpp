// The terrain's upper bound (Terrain::highest_elevation_m) and the early exits it allows: a wheel
// or a half-wing's ground effect above the highest ground does not ask the terrain, and the
// forces are bit for bit those of asking it.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "fdm/heightfield_terrain.h"
#include "fdm/simulation.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

const fdm::HeightfieldTerrain& field() {
  static const fdm::HeightfieldTerrain f(fdm::default_heightfield());
  return f;
}

// The same ground without a bound: every query goes to the heightfield.
class Unbounded final : public fdm::Terrain {
 public:
  fdm::TerrainSample at(const fdm::Geodetic& where) const override { return field().at(where); }
};

TEST(TerrainBound, NoAnswerOfTheHeightfieldIsAboveItsBound) {
  const fdm::HeightfieldTerrain& f = field();
  double highest_node = -1e300;
  for (int j = 0; j < f.nodes_per_side(); ++j)
    for (int i = 0; i < f.nodes_per_side(); ++i) highest_node = std::max(highest_node, f.node_height(i, j));
  EXPECT_EQ(f.highest_elevation_m(), highest_node);
  // Queries everywhere on the grid and beyond its edges (which hold).
  const double half = f.parameters().half_extent_m * 1.2;
  double highest_seen = -1e300;
  for (int j = 0; j <= 300; ++j)
    for (int i = 0; i <= 300; ++i) {
      const Eigen::Vector2d en(-half + 2.0 * half * i / 300.0, -half + 2.0 * half * j / 300.0);
      highest_seen = std::max(highest_seen, f.at(f.geodetic_from_local(en, 0.0)).elevation_m);
    }
  EXPECT_LE(highest_seen, f.highest_elevation_m());
  EXPECT_GT(highest_seen, f.highest_elevation_m() - 50.0);  // the bound is tight, not a large margin
  EXPECT_EQ(fdm::FlatTerrain(123.0).highest_elevation_m(), 123.0);
}

// The C172 over the hills, at heights where the gear and the ground effect are skipped (high),
// where the wings are in ground effect and the wheels are not (low), and on the runway: the
// derivative is identical with and without the bound.
TEST(TerrainBound, SkippingTheQueryAboveTheBoundChangesNothing) {
  const auto c172 = fdm::load_vehicle(flightsim::test::data_dir() / "aircraft/c172/aircraft.xml");
  const fdm::Geodetic over_field = field().geodetic_from_local({300.0, 0.0}, 0.0);
  const double ground_m = field().at(over_field).elevation_m;
  for (const double height_above_ground_m : {1.2, 4.0, 30.0, 2.0 * (field().highest_elevation_m() - ground_m) + 100.0}) {
    fdm::InitialConditions ic;
    ic.position = over_field;
    ic.position.height_m = ground_m + height_above_ground_m;
    ic.vel_ned_mps = Eigen::Vector3d(0.0, 30.0, 0.5);
    ic.attitude.pitch_rad = 0.05;
    ic.attitude.roll_rad = 0.1;
    ic.in_flight = true;
    fdm::Environment bounded, unbounded;
    bounded.terrain = std::shared_ptr<const fdm::Terrain>(&field(), [](const fdm::Terrain*) {});
    unbounded.terrain = std::make_shared<Unbounded>();
    const fdm::Simulation a(c172, bounded, ic, 0.005), b(c172, unbounded, ic, 0.005);
    fdm::Controls c;
    c.throttle = 0.6;
    const fdm::RigidBodyDerivative da = a.derivative(a.state(), c), db = b.derivative(b.state(), c);
    EXPECT_EQ(da.vel_body_dot, db.vel_body_dot) << height_above_ground_m << " m";
    EXPECT_EQ(da.omega_body_dot, db.omega_body_dot) << height_above_ground_m << " m";
  }
}

}  // namespace
