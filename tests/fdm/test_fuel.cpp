// Fuel tanks as variable masses (spec 2.7): the fuel burns at the engine's fuel flow, the mass
// and the centre of mass follow, a freeze holds them, dry tanks stop the engine.
#include <fstream>
#include <iterator>
#include <memory>

#include <gtest/gtest.h>

#include "fdm/file_error.h"
#include "fdm/instruments.h"
#include "fdm/piston_engine.h"
#include "fdm/trim.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

std::shared_ptr<const fdm::Vehicle> c172() {
  static const auto v = fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/c172/aircraft.xml");
  return v;
}

// Cruise at 100 KCAS, 3000 ft, trimmed (clear of the ground).
fdm::Simulation cruise(std::shared_ptr<const fdm::Vehicle> v, fdm::Controls& controls) {
  fdm::Environment env;
  env.terrain = nullptr;
  fdm::TrimTarget t;
  t.position.height_m = 914.4;
  t.tas_mps = 55.0;
  t.climb_mps = 0.0;
  t.controls.mixture = v->best_power_mixture(env.atmosphere.at_geometric(914.4).density_kg_m3);
  const fdm::TrimResult r = fdm::trim(*v, env, t);
  EXPECT_TRUE(r.converged) << r.failure;
  controls = r.controls;
  return fdm::Simulation(std::move(v), env, r.initial, 0.01);
}

TEST(Fuel, TanksStartWithTheirLoadingAndAddToTheMass) {
  const auto& v = *c172();
  ASSERT_EQ(v.fuel_tanks().size(), 2u);
  const double dry_kg = v.mass_with_fuel(std::vector<double>{0.0, 0.0}).mass_kg;
  EXPECT_NEAR(v.mass().mass_kg - dry_kg, 200.0 * 0.45359237, 1e-9);  // 100 lb in each tank
}

// Over 60 s the tanks lose the integral of the fuel flow (the flow is steady in cruise: the
// rectangle rule of the per-step burn is exact to the flow's drift, well under 0.1 %), equally
// from both; the mass goes down by the same amount and the centre of mass moves forward, towards
// the empty-aircraft CG, since the tanks sit 15 in aft of the reference.
TEST(Fuel, BurnsAtTheFuelFlowAndMovesTheCentreOfMass) {
  fdm::Controls c;
  fdm::Simulation sim = cruise(c172(), c);
  const double flow_kgps = fdm::instrument_data(sim, c).fuel_flow_kg_s;
  // About 60 % power leaned to best power: 5 US gal/h here (0.0038 kg/s), where the published
  // flows are 6.5-7; the model's leaned flow is low by the margin PistonEngine.FuelFlow explains.
  // The bounds only say the engine runs at cruise power and burns fuel.
  ASSERT_GT(flow_kgps, 0.003);
  ASSERT_LT(flow_kgps, 0.010);
  const double fuel0 = sim.fuel_total_kg(), mass0 = sim.mass().mass_kg;
  const double cg0 = sim.mass().cm_body_m().x();
  for (int i = 0; i < 6000; ++i) sim.step(c);
  const double burnt = fuel0 - sim.fuel_total_kg();
  EXPECT_NEAR(burnt, 60.0 * flow_kgps, 1e-3 * burnt);
  EXPECT_NEAR(sim.fuel_kg()[0], sim.fuel_kg()[1], 1e-12);
  EXPECT_NEAR(mass0 - sim.mass().mass_kg, burnt, 1e-9);
  EXPECT_GT(sim.mass().cm_body_m().x(), cg0);
  EXPECT_NEAR(fdm::instrument_data(sim).fuel_kg, sim.fuel_total_kg(), 1e-12);
}

TEST(Fuel, AFreezeHoldsTheTanks) {
  fdm::Controls c;
  fdm::Simulation sim = cruise(c172(), c);
  sim.set_fuel_frozen(true);
  const double fuel0 = sim.fuel_total_kg();
  for (int i = 0; i < 1000; ++i) sim.step(c);
  EXPECT_EQ(sim.fuel_total_kg(), fuel0);
  sim.set_fuel_frozen(false);
  for (int i = 0; i < 1000; ++i) sim.step(c);
  EXPECT_LT(sim.fuel_total_kg(), fuel0);
}

// A tank with a few seconds of fuel: it runs dry, the engine stops (no fuel reaches it, as at
// mixture cut-off), and the tanks never go negative.
TEST(Fuel, DryTanksStopTheEngine) {
  std::ifstream in(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/c172/aircraft.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string full = "<contents unit=\"lb\">100</contents>";
  for (auto at = xml.find(full); at != std::string::npos; at = xml.find(full)) xml.replace(at, full.size(), "<contents unit=\"lb\">0.02</contents>");
  // Resolved against the data folder, as the vehicle file would be.
  const auto thirsty = fdm::parse_vehicle(xml, std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/c172/thirsty.xml");
  fdm::Controls c;
  fdm::Simulation sim = cruise(thirsty, c);
  ASSERT_GT(fdm::instrument_data(sim, c).engine_rpm, 1500.0);
  for (int i = 0; i < 3000; ++i) sim.step(c);  // 30 s: 18 g of fuel last about 3 s
  EXPECT_EQ(sim.fuel_total_kg(), 0.0);
  EXPECT_GE(sim.fuel_kg()[0], 0.0);
  EXPECT_EQ(fdm::instrument_data(sim).engine_power_W <= 0.0, true);
}

TEST(Fuel, BadTanksAreNamed) {
  const std::string xml =
      "<vehicle name=\"v\"><mass_properties><element name=\"e\"><mass>100</mass><cm>0 0 0</cm>"
      "<inertia><ixx>10</ixx><iyy>10</iyy><izz>10</izz></inertia></element>"
      "<fuel_tank name=\"t\"><cm>0 0 0</cm><capacity>10</capacity><contents>12</contents></fuel_tank>"
      "</mass_properties></vehicle>";
  try {
    fdm::parse_vehicle(xml, "tank.xml");
    FAIL() << "accepted a tank fuller than its capacity";
  } catch (const fdm::FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("tank.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("contents"), std::string::npos) << what;
    EXPECT_NE(what.find("capacity"), std::string::npos) << what;
  }
}

}  // namespace
