// Landing-gear legs (spec 2.6): contact of the strut with the terrain plane (2.206-2.207), the
// strut's spring and damper (2.208), and the tyre's friction (2.209) with a stick-slip anchor, on
// a tricycle of C172 geometry resting on flat ground and on a 2 % slope.
//
// The Earth is WGS-84 without rotation, and the aircraft stands on the equator: there the
// gravitation is normal to the ellipsoid (elsewhere, without the centrifugal term, it leans by up
// to ~0.2 deg from the ellipsoid's normal and a free aircraft would roll on "level" ground), and
// "at rest" means zero body rates without the Earth's rate. One test repeats the braked stand at
// 45 deg N on the rotating Earth.
//
// Integration step: 2 ms. The stiffest modes are the strut dampers (c / m_share ~ 65 1/s for a
// main leg) and the tyre bristles (~28 rad/s, damping ~40 1/s), well inside RK4's stability
// region. Measured: at rest it is stable up to 40 ms (50 ms is not); a touchdown at 25 m/s and
// 1.5 m/s sink followed by a braked stop comes to rest alike at 1 to 20 ms (30 ms does not
// settle). StepSizes checks 1 to 10 ms; the gear needs no step smaller than the rest of the FDM.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "fdm/instruments.h"
#include "fdm/landing_gear.h"
#include "fdm/simulation.h"

namespace {

using Eigen::Vector3d;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kLbfPerFt = 4.4482216152605 / 0.3048;  // N/m
constexpr double kIn = 0.0254;
constexpr double kSlugFt2 = 14.593902937 * 0.3048 * 0.3048;  // kg m^2
constexpr double kMass = 1000.0;
constexpr double kStep = 0.002;

// A plane rising northward with `slope` (rise per metre), through `elevation0` at latitude 0.
class SlopedPlaneTerrain final : public fdm::Terrain {
 public:
  SlopedPlaneTerrain(double slope, double elevation0) : slope_(slope), elevation0_(elevation0) {}
  fdm::TerrainSample at(const fdm::Geodetic& where) const override {
    fdm::TerrainSample s;
    s.elevation_m = elevation0_ + slope_ * where.latitude_rad * kMeridianRadius;
    s.normal_ned = Vector3d(-slope_, 0.0, -1.0).normalized();  // leans downhill (south)
    return s;
  }

 private:
  static constexpr double kMeridianRadius = 6335439.327;  // WGS-84 at the equator, a (1 - e^2)
  double slope_, elevation0_;
};

// The C172p gear of the reference data (JSBSim structural frame, x aft, z up, inches) in body
// axes from the centre of mass (41, 0, 36.5) in; the struts are taken vertical, 0.5 m long.
struct Aircraft {
  std::shared_ptr<const fdm::Vehicle> vehicle;
  std::vector<const fdm::LandingGearLeg*> legs;  // nose, left main, right main
};

Vector3d from_structural(double x_in, double y_in, double z_in) {
  return Vector3d(-(x_in - 41.0), y_in - 0.0, -(z_in - 36.5)) * kIn;
}

fdm::LandingGearParams leg(const Vector3d& contact, double spring_lbf_ft, double damping_lbf_ft_s) {
  fdm::LandingGearParams p;
  p.contact_body_m = contact;
  p.attachment_body_m = contact - Vector3d(0, 0, 0.5);
  p.spring_N_per_m = spring_lbf_ft * kLbfPerFt;
  p.damping_N_s_per_m = damping_lbf_ft_s * kLbfPerFt;
  return p;
}

// Nose, left main, right main.
std::vector<fdm::LandingGearParams> tricycle_legs() {
  fdm::LandingGearParams nose = leg(from_structural(-6.8, 0, -19.5), 1800, 600);
  nose.max_steer_rad = 10.0 * kDeg;
  fdm::LandingGearParams left = leg(from_structural(58.2, -43, -15.5), 5400, 1600);
  left.brake = fdm::BrakeGroup::Left;
  fdm::LandingGearParams right = leg(from_structural(58.2, 43, -15.5), 5400, 1600);
  right.brake = fdm::BrakeGroup::Right;
  return {nose, left, right};
}

// `stroke_m`: every leg's, if set.
Aircraft tricycle(std::optional<double> stroke_m = std::nullopt) {
  Aircraft a;
  std::vector<std::unique_ptr<fdm::ForceModel>> models;
  for (auto p : tricycle_legs()) {
    p.stroke_m = stroke_m;
    auto l = std::make_unique<fdm::LandingGearLeg>(p);
    a.legs.push_back(l.get());
    models.push_back(std::move(l));
  }
  fdm::MassElement e;
  e.name = "airframe";
  e.mass_kg = kMass;
  e.inertia_cm_kgm2 = fdm::inertia_tensor(948 * kSlugFt2, 1346 * kSlugFt2, 1967 * kSlugFt2, 0, 0, 0);
  a.vehicle = std::make_shared<const fdm::Vehicle>("tricycle", std::vector<fdm::MassElement>{e}, std::move(models));
  return a;
}

fdm::Environment environment(std::shared_ptr<const fdm::Terrain> terrain) {
  fdm::Environment env;
  env.earth = fdm::EarthModel::make(fdm::EarthKind::Wgs84NonRotating);
  env.terrain = std::move(terrain);
  return env;
}

// Near its resting attitude, a few centimetres high.
fdm::InitialConditions standing(double ground_elevation, double slope) {
  fdm::InitialConditions ic;
  ic.position = {0.0, 0.0, ground_elevation + 1.29};
  ic.attitude.pitch_rad = std::atan(slope) + 0.037;
  return ic;
}

std::vector<fdm::GearContact> contacts(const fdm::Simulation& sim, const Aircraft& a) {
  const fdm::FlightConditions c = sim.conditions();
  std::vector<fdm::GearContact> out;
  const std::span<const double> d(sim.discrete_states());
  for (std::size_t i = 0; i < a.legs.size(); ++i)
    out.push_back(a.legs[i]->evaluate(c, d.subspan(i * fdm::LandingGearLeg::kDiscreteCount,
                                                   fdm::LandingGearLeg::kDiscreteCount)));
  return out;
}

double weight(const fdm::Simulation& sim) {
  return kMass * sim.environment().earth.gravitation_ecef(sim.state().pos_ecef_m).norm();
}

void run(fdm::Simulation& sim, double seconds, const fdm::Controls& controls = {}) {
  const auto n = static_cast<int>(std::lround(seconds / sim.step_s()));
  for (int i = 0; i < n; ++i) sim.step(controls);
}

TEST(LandingGear, TricycleSettlesAtRestOnFlatGround) {
  const Aircraft a = tricycle();
  fdm::Simulation sim(a.vehicle, environment(std::make_shared<fdm::FlatTerrain>(100.0)), standing(100.0, 0.0), kStep);
  run(sim, 10.0);
  double sum = 0.0;
  for (const auto& g : contacts(sim, a)) {
    EXPECT_TRUE(g.in_contact);
    sum += g.normal_force_N;
  }
  EXPECT_NEAR(sum, weight(sim), 0.005 * weight(sim));
  EXPECT_LT(sim.state().vel_body_mps.norm(), 1e-4);
  EXPECT_LT(sim.state().omega_body_rps.norm(), 1e-4);
  // Static shares of a tricycle: the nose carries W x_main / (x_nose - x_main), with the
  // horizontal distances of the contact points from the centre of mass (the aircraft sits
  // ~2 deg nose up, which moves them ~5 cm aft relative to it).
  const auto g = contacts(sim, a);
  const Eigen::Matrix3d T_ned_from_body = sim.conditions().T_body_from_ned.transpose();
  const double x_nose = (T_ned_from_body * g[0].contact_body_m).x(), x_main = (T_ned_from_body * g[1].contact_body_m).x();
  EXPECT_NEAR(g[0].normal_force_N, weight(sim) * -x_main / (x_nose - x_main), 0.002 * weight(sim));
  EXPECT_NEAR(g[1].normal_force_N, g[2].normal_force_N, 1e-6 * weight(sim));
}

TEST(LandingGear, AtRestOnTheGearTheGMeterReadsOne) {
  // The instruments see the gear's reaction: standing still, the specific force is the weight
  // carried by the struts, load factor 1 (to the 0.5 % the struts' sum is held to above).
  const Aircraft a = tricycle();
  fdm::Simulation sim(a.vehicle, environment(std::make_shared<fdm::FlatTerrain>(100.0)), standing(100.0, 0.0), kStep);
  run(sim, 10.0);
  const fdm::InstrumentData d = fdm::instrument_data(sim);
  EXPECT_NEAR(d.load_factor * 9.80665 * sim.vehicle().mass().mass_kg / weight(sim), 1.0, 0.005);
  EXPECT_NEAR(d.slip_mps2, 0.0, 1e-3);
}

TEST(LandingGear, StepSizes) {
  // The resting aircraft settles alike from 1 to 10 ms.
  std::vector<double> heights;
  for (double h : {0.001, 0.002, 0.005, 0.010}) {
    const Aircraft a = tricycle();
    fdm::Simulation sim(a.vehicle, environment(std::make_shared<fdm::FlatTerrain>(0.0)), standing(0.0, 0.0), h);
    run(sim, 5.0);
    EXPECT_LT(sim.state().vel_body_mps.norm(), 1e-3) << h;
    heights.push_back(sim.conditions().position.height_m);
  }
  for (double z : heights) EXPECT_NEAR(z, heights[0], 1e-4);
}

TEST(LandingGear, ParkingBrakeHoldsOnATwoPercentSlopeWithoutCreepOrChatter) {
  const Aircraft a = tricycle();
  const double slope = 0.02;
  fdm::Simulation sim(a.vehicle, environment(std::make_shared<SlopedPlaneTerrain>(slope, 50.0)),
                      standing(50.0, slope), kStep);
  fdm::Controls brakes;
  brakes.parking_brake = true;
  const Vector3d start = sim.state().pos_ecef_m;
  run(sim, 5.0, brakes);
  const Vector3d settled = sim.state().pos_ecef_m;
  run(sim, 45.0, brakes);
  std::vector<double> friction;  // of the left main wheel, over the last 10 s
  for (int i = 0; i < 5000; ++i) {
    sim.step(brakes);
    friction.push_back(contacts(sim, a)[1].friction_ned_N.norm());
  }
  // Settling compresses the struts (the origin sinks ~5 cm along the slope's normal); after
  // that the aircraft must not move at all.
  const Vector3d up = sim.environment().earth.ellipsoid.to_ecef({0, 0, 1}) - sim.environment().earth.ellipsoid.to_ecef({0, 0, 0});
  const Vector3d moved = sim.state().pos_ecef_m - start;
  EXPECT_LT((moved - moved.dot(up) * up).norm(), 0.01);
  EXPECT_LT((sim.state().pos_ecef_m - settled).norm(), 1e-4);
  EXPECT_LT(sim.state().vel_body_mps.norm(), 1e-6);
  const auto [lo, hi] = std::minmax_element(friction.begin(), friction.end());
  EXPECT_GT(*lo, 100.0);          // the brakes hold the aircraft ...
  EXPECT_LT(*hi - *lo, 1e-3);     // ... steadily: no stick-slip chatter
  for (const auto& g : contacts(sim, a)) EXPECT_FALSE(g.slipping);
  // Along the slope the friction balances the weight's component (2 %).
  double along = 0.0;
  for (const auto& g : contacts(sim, a)) along += g.friction_ned_N.x();
  EXPECT_NEAR(along, weight(sim) * slope / std::sqrt(1 + slope * slope), 0.01 * weight(sim) * slope);
}

TEST(LandingGear, UnbrakedRollsDownTheSlope) {
  const Aircraft a = tricycle();
  const double slope = 0.02;
  fdm::Simulation sim(a.vehicle, environment(std::make_shared<SlopedPlaneTerrain>(slope, 50.0)),
                      standing(50.0, slope), kStep);
  run(sim, 20.0);
  const fdm::FlightConditions c = sim.conditions();
  // Southward (downhill), at g (sin - mu_rolling cos) of the slope's angle.
  EXPECT_LT(c.vel_ned_mps.x(), -0.5);
  const double theta = std::atan(slope), mu_r = fdm::surface_friction(fdm::Surface::Concrete, false).mu_rolling;
  const double a_expected = 9.78 * (std::sin(theta) - mu_r * std::cos(theta));
  EXPECT_NEAR(c.vel_ned_mps.x(), -a_expected * 20.0, 0.1 * a_expected * 20.0);
  EXPECT_LT(std::abs(c.vel_ned_mps.y()), 1e-3);  // straight
}

TEST(LandingGear, BrakedAtRestOnTheRotatingEarth) {
  // At 45 deg N on the rotating Earth (at rest = turning with it): the gear carries the weight
  // that gravitation and the centrifugal term leave, and the brakes hold.
  const Aircraft a = tricycle();
  fdm::Environment env = environment(std::make_shared<fdm::FlatTerrain>(0.0));
  env.earth = fdm::EarthModel::make(fdm::EarthKind::Wgs84Rotating);
  fdm::InitialConditions ic = standing(0.0, 0.0);
  ic.position.latitude_rad = 45 * kDeg;
  const fdm::RigidBodyState s0 = fdm::initial_state(ic, env);
  ic.omega_body_rps = s0.att_ecef.toRotationMatrix().transpose() * env.earth.omega_ecef_rps();
  fdm::Simulation sim(a.vehicle, env, ic, kStep);
  fdm::Controls brakes;
  brakes.parking_brake = true;
  run(sim, 5.0, brakes);
  const Vector3d settled = sim.state().pos_ecef_m;
  run(sim, 20.0, brakes);
  EXPECT_LT((sim.state().pos_ecef_m - settled).norm(), 1e-4);
  EXPECT_LT(sim.state().vel_body_mps.norm(), 1e-5);
  const Vector3d r = sim.state().pos_ecef_m, w = env.earth.omega_ecef_rps();
  const double g_eff = (env.earth.gravitation_ecef(r) - w.cross(w.cross(r))).norm();
  double sum = 0.0;
  for (const auto& g : contacts(sim, a)) sum += g.normal_force_N;
  EXPECT_NEAR(sum, kMass * g_eff, 0.005 * kMass * g_eff);
}

TEST(LandingGear, TouchdownRollAndBrakedStop) {
  // 25 m/s, sinking 1.5 m/s from 30 cm, a little drift: it lands, rolls for 3 s with little loss
  // (rolling friction), then both brakes stop it and it stays at rest.
  const Aircraft a = tricycle();
  fdm::InitialConditions ic = standing(0.0, 0.0);
  ic.position.height_m = 1.6;
  ic.vel_ned_mps = {25, 0.5, 1.5};
  fdm::Simulation sim(a.vehicle, environment(std::make_shared<fdm::FlatTerrain>(0.0)), ic, kStep);
  run(sim, 3.0);
  EXPECT_NEAR(sim.conditions().vel_ned_mps.x(), 24.6, 0.3);
  for (const auto& g : contacts(sim, a)) EXPECT_TRUE(g.in_contact);
  fdm::Controls brakes;
  brakes.brake_left = brakes.brake_right = 1.0;
  run(sim, 1.0, brakes);
  const double v1 = sim.conditions().vel_ned_mps.x();
  EXPECT_LT(v1, 24.6 - 2.5);  // braking, ~3 m/s^2 (the mains carry ~70 % at mu_kinetic 0.75)
  EXPECT_TRUE(contacts(sim, a)[1].slipping);
  run(sim, 15.0, brakes);
  EXPECT_LT(sim.state().vel_body_mps.norm(), 1e-5);
  EXPECT_LT(sim.state().omega_body_rps.norm(), 1e-5);
  for (const auto& g : contacts(sim, a)) EXPECT_FALSE(g.slipping);
}

// One leg on a body at the equator over flat ground at 0 m, its wheel `height` above it.
struct OneLeg {
  fdm::LandingGearLeg leg;
  fdm::Environment env = environment(std::make_shared<fdm::FlatTerrain>(0.0));
  explicit OneLeg(fdm::LandingGearParams p) : leg(std::move(p)) {}
  fdm::FlightConditions at(double wheel_height, const Vector3d& vel_ned, const fdm::Controls& controls = {},
                           const fdm::EulerAngles& att = {}, const Vector3d& omega = Vector3d::Zero()) const {
    fdm::InitialConditions ic;
    ic.position.height_m = wheel_height + 1.0;
    ic.vel_ned_mps = vel_ned;
    ic.attitude = att;
    ic.omega_body_rps = omega;
    return fdm::flight_conditions(fdm::initial_state(ic, env), env, controls);
  }
};

fdm::LandingGearParams test_leg() {
  fdm::LandingGearParams p;
  p.attachment_body_m = {0, 0, 0.5};
  p.contact_body_m = {0, 0, 1.0};
  p.spring_N_per_m = 50000;
  p.damping_N_s_per_m = 5000;
  p.rebound_damping_N_s_per_m = 8000;
  p.brake = fdm::BrakeGroup::Left;
  p.max_steer_rad = 10 * kDeg;
  return p;
}

std::vector<double> no_anchor() { return std::vector<double>(fdm::LandingGearLeg::kDiscreteCount, 0.0); }

TEST(LandingGear, NoForceAboveTheGround) {
  const OneLeg l(test_leg());
  for (double h : {0.001, 0.5, 10.0, 1000.0}) {
    std::vector<double> d = no_anchor();
    const fdm::FlightConditions c = l.at(h, {20, 0, 3});
    const fdm::GearContact g = l.leg.evaluate(c, d);
    EXPECT_FALSE(g.in_contact);
    EXPECT_EQ(g.forces.force_body_N, Vector3d::Zero());
    EXPECT_EQ(g.forces.moment_body_Nm, Vector3d::Zero());
    l.leg.update(c, {}, d, kStep);
    EXPECT_EQ(d, no_anchor());
  }
  // Nor without a terrain.
  fdm::FlightConditions c = l.at(-0.1, {0, 0, 0});
  c.terrain = nullptr;
  EXPECT_FALSE(l.leg.evaluate(c, no_anchor()).in_contact);
}

TEST(LandingGear, NormalForceIsTheStrutsSpringAndDamper) {
  const OneLeg l(test_leg());
  const auto d = no_anchor();
  fdm::GearContact g = l.leg.evaluate(l.at(-0.05, {0, 0, 0}), d);
  ASSERT_TRUE(g.in_contact);
  EXPECT_NEAR(g.compression_m, 0.05, 1e-6);
  EXPECT_NEAR(g.normal_force_N, 50000 * 0.05, 0.1);
  EXPECT_NEAR(g.forces.force_body_N.z(), -2500.0, 0.1);  // up
  g = l.leg.evaluate(l.at(-0.05, {0, 0, 0.2}), d);     // sinking: compressing
  EXPECT_NEAR(g.normal_force_N, 2500 + 5000 * 0.2, 0.1);
  g = l.leg.evaluate(l.at(-0.05, {0, 0, -0.1}), d);    // rising: rebound damping
  EXPECT_NEAR(g.normal_force_N, 2500 - 8000 * 0.1, 0.1);
  g = l.leg.evaluate(l.at(-0.05, {0, 0, -1.0}), d);    // never pulls
  EXPECT_EQ(g.normal_force_N, 0.0);
  // Tilted 30 deg in roll: the strut is longer to the ground, x = penetration / cos.
  fdm::EulerAngles roll;
  roll.roll_rad = 30 * kDeg;
  g = l.leg.evaluate(l.at(-1.0 + std::cos(30 * kDeg) - 0.05, {0, 0, 0}, {}, roll), d);
  EXPECT_NEAR(g.compression_m, 0.05 / std::cos(30 * kDeg), 1e-6);
}

TEST(LandingGear, FrictionOpposesSliding) {
  const OneLeg l(test_leg());
  const auto d = no_anchor();
  const fdm::TyreFriction mu = fdm::surface_friction(fdm::Surface::Concrete, false);
  fdm::Controls parked;
  parked.parking_brake = true;
  // A locked wheel sliding in any direction: kinetic friction against the sliding velocity.
  for (const Vector3d& v : {Vector3d(3, 1, 0), Vector3d(-1, 2, 0), Vector3d(0, -0.5, 0)}) {
    const fdm::GearContact g = l.leg.evaluate(l.at(-0.05, v, parked), d);
    EXPECT_TRUE(g.locked);
    EXPECT_NEAR(g.friction_ned_N.norm(), mu.mu_kinetic * g.normal_force_N, 1e-6);
    EXPECT_GT(-g.friction_ned_N.normalized().dot(v.normalized()), 0.9999) << v.transpose();
  }
  // A free wheel rolling forwards or backwards: rolling friction only, against the motion.
  for (double u : {10.0, -3.0}) {
    const fdm::GearContact g = l.leg.evaluate(l.at(-0.05, {u, 0, 0}), d);
    EXPECT_FALSE(g.locked);
    EXPECT_NEAR(g.friction_ned_N.x(), -std::copysign(mu.mu_rolling * g.normal_force_N, u), 1e-6);
    EXPECT_NEAR(g.friction_ned_N.y(), 0.0, 1e-9);
  }
  // ... sliding sideways: the tyre's kinetic friction against the side slip.
  fdm::GearContact g = l.leg.evaluate(l.at(-0.05, {0, 1, 0}), d);
  EXPECT_NEAR(g.friction_ned_N.y(), -mu.mu_kinetic * g.normal_force_N, 1e-6);
  // Half brake: rolling friction plus half the tyre's (still gripping: static).
  fdm::Controls half;
  half.brake_left = 0.5;
  g = l.leg.evaluate(l.at(-0.05, {10, 0, 0}, half), d);
  EXPECT_NEAR(g.friction_ned_N.x(), -(mu.mu_rolling + 0.5 * mu.mu_static) * g.normal_force_N, 1e-6);
  half.brake_left = 0.0;
  half.brake_right = 1.0;  // the other group's brake does nothing here
  g = l.leg.evaluate(l.at(-0.05, {10, 0, 0}, half), d);
  EXPECT_NEAR(g.friction_ned_N.x(), -mu.mu_rolling * g.normal_force_N, 1e-6);
  // Right pedal turns the wheel right: rolling straight north, the tyre pushes the leg east.
  fdm::Controls right;
  right.yaw = 1.0;
  g = l.leg.evaluate(l.at(-0.05, {5, 0, 0}, right), d);
  EXPECT_NEAR(g.rolling_ned.y(), std::sin(10 * kDeg), 1e-9);
  EXPECT_GT(g.friction_ned_N.y(), 0.0);
  EXPECT_LT(g.friction_ned_N.x(), 0.0);
}

TEST(LandingGear, StickingTyreIsHeldByItsAnchorAndBreaksAway) {
  const OneLeg l(test_leg());
  const fdm::TyreFriction mu = fdm::surface_friction(fdm::Surface::Concrete, false);
  fdm::Controls parked;
  parked.parking_brake = true;
  std::vector<double> d = no_anchor();
  l.leg.update(l.at(-0.05, {0, 0, 0}, parked), {}, d, kStep);  // anchored here, sticking
  EXPECT_EQ(d[fdm::LandingGearLeg::kAnchorSet], 1.0);
  EXPECT_EQ(d[fdm::LandingGearLeg::kSlipping], 0.0);
  // Pushed 2 mm east (at rest): the bristle pulls back west, mu_s F_N per breakaway distance.
  fdm::InitialConditions ic;
  ic.position = {0, 2e-3 / 6378137.0, 0.95};
  const fdm::FlightConditions c = fdm::flight_conditions(fdm::initial_state(ic, l.env), l.env, parked);
  fdm::GearContact g = l.leg.evaluate(c, d);
  EXPECT_NEAR(g.friction_ned_N.y(), -mu.mu_static / 0.01 * 2e-3 * g.normal_force_N, 1e-3 * g.normal_force_N);
  EXPECT_NEAR(g.friction_ned_N.x(), 0.0, 1e-6 * g.normal_force_N);
  // Pushed 5 cm (beyond the breakaway): it slips, and the anchor trails at the kinetic limit.
  ic.position.longitude_rad = 0.05 / 6378137.0;
  const fdm::FlightConditions far = fdm::flight_conditions(fdm::initial_state(ic, l.env), l.env, parked);
  EXPECT_NEAR(l.leg.evaluate(far, d).friction_ned_N.norm(), mu.mu_static * g.normal_force_N, 1e-6 * g.normal_force_N);
  ic.vel_ned_mps = {0, 1, 0};
  const fdm::FlightConditions sliding = fdm::flight_conditions(fdm::initial_state(ic, l.env), l.env, parked);
  l.leg.update(sliding, {}, d, kStep);
  EXPECT_EQ(d[fdm::LandingGearLeg::kSlipping], 1.0);
  g = l.leg.evaluate(sliding, d);
  EXPECT_NEAR(g.anchor_offset_ned_m.y(), mu.mu_kinetic / mu.mu_static * 0.01, 1e-9);
  EXPECT_NEAR(g.friction_ned_N.y(), -mu.mu_kinetic * g.normal_force_N, 1e-6 * g.normal_force_N);
  // Stopped: it sticks again.
  l.leg.update(far, {}, d, kStep);
  EXPECT_EQ(d[fdm::LandingGearLeg::kSlipping], 0.0);
}

// Level ground of one surface, dry or wet.
class SurfaceTerrain final : public fdm::Terrain {
 public:
  SurfaceTerrain(fdm::Surface surface, bool wet) : surface_(surface), wet_(wet) {}
  fdm::TerrainSample at(const fdm::Geodetic&) const override {
    fdm::TerrainSample s;
    s.surface = surface_;
    s.wet = wet_;
    return s;
  }

 private:
  fdm::Surface surface_;
  bool wet_;
};

// The tyre grips with the surface's coefficients (tables 2-3, 2-4), dry or wet, unless the leg
// has its own: a locked wheel sliding sideways at 1 m/s feels mu_kinetic F_N of the ones in use
// (its bristle asks more: s1 x 1 m/s > mu_k on every surface), and one pushed 2 mm from its anchor
// at rest mu_static / breakaway x 2 mm x F_N (the bristle's stiffness on that surface; 1e-3 F_N:
// the NED frame's turn over 2 mm and the strut's rounding, as in the test above).
TEST(LandingGear, GripIsTheSurfacesOrTheLegsOwn) {
  fdm::Controls parked;
  parked.parking_brake = true;
  for (const fdm::Surface surface : {fdm::Surface::Concrete, fdm::Surface::Tarmac, fdm::Surface::Grass,
                                     fdm::Surface::Snow, fdm::Surface::Ice})
    for (const bool wet : {false, true})
      for (const bool own : {false, true}) {
        fdm::LandingGearParams p = test_leg();
        if (own) p.friction = fdm::TyreFriction{0.8, 0.6, 0.02};
        OneLeg l(p);
        l.env = environment(std::make_shared<SurfaceTerrain>(surface, wet));
        const fdm::TyreFriction mu = own ? *p.friction : fdm::surface_friction(surface, wet);
        const fdm::GearContact sliding = l.leg.evaluate(l.at(-0.05, {0, 1, 0}, parked), no_anchor());
        ASSERT_TRUE(sliding.in_contact);
        EXPECT_NEAR(sliding.friction_ned_N.y(), -mu.mu_kinetic * sliding.normal_force_N, 1e-9 * sliding.normal_force_N);
        std::vector<double> d = no_anchor();
        l.leg.update(l.at(-0.05, {0, 0, 0}, parked), {}, d, kStep);  // anchored here
        fdm::InitialConditions ic;
        ic.position = {0, 2e-3 / 6378137.0, 0.95};
        const fdm::GearContact pushed =
            l.leg.evaluate(fdm::flight_conditions(fdm::initial_state(ic, l.env), l.env, parked), d);
        EXPECT_NEAR(pushed.friction_ned_N.y(), -mu.mu_static / p.breakaway_m * 2e-3 * pushed.normal_force_N,
                    1e-3 * pushed.normal_force_N);
      }
}

TEST(LandingGear, FiniteEverywhereOnAGrid) {
  const OneLeg l(test_leg());
  int contacts_seen = 0;
  for (double h : {-2.0, -0.6, -0.3, 0.0, 1e-9, 0.4, 3.0}) {
    for (double pitch : {-90.0, -45.0, 0.0, 10.0, 89.9, 90.0}) {
      for (double roll : {-180.0, -60.0, 0.0, 90.0}) {
        for (const Vector3d& v : {Vector3d(0, 0, 0), Vector3d(30, 5, -3), Vector3d(-2, 10, 8), Vector3d(1e-12, 0, 0)}) {
          for (int k = 0; k < 4; ++k) {
            fdm::Controls ctl;
            ctl.brake_left = k * 0.4;
            ctl.parking_brake = k == 3;
            ctl.yaw = k - 1.5;
            fdm::EulerAngles att;
            att.pitch_rad = pitch * kDeg;
            att.roll_rad = roll * kDeg;
            const Vector3d omega = Vector3d(0.3, -1.0, 2.0) * (k - 1);
            const fdm::FlightConditions c = l.at(h, v, ctl, att, omega);
            std::vector<double> d = no_anchor();
            for (int i = 0; i < 3; ++i) {
              const fdm::GearContact g = l.leg.evaluate(c, d);
              contacts_seen += g.in_contact;
              EXPECT_TRUE(g.forces.force_body_N.allFinite() && g.forces.moment_body_Nm.allFinite());
              EXPECT_GE(g.normal_force_N, 0.0);
              l.leg.update(c, {}, d, kStep);
              for (double x : d) EXPECT_TRUE(std::isfinite(x));
            }
          }
        }
      }
    }
  }
  EXPECT_GT(contacts_seen, 100);
}

// The force path (compute_with_state) and the record (evaluate) are one computation in body axes
// (landing_gear.cpp): the same forces to the bit, anchored or not, sticking or slipping, steered,
// braked, tilted, turning, on a 2 % slope. And the record's NED directions are the body axes'
// turned back: its force is T_body_from_ned (F_N n + F_f) to rounding (the rotations' few ulp,
// under 1e-12 of the force).
TEST(LandingGear, TheForcePathGivesTheRecordsForces) {
  OneLeg l(test_leg());
  l.env = environment(std::make_shared<SlopedPlaneTerrain>(0.02, 0.0));
  int contacts_seen = 0;
  for (double h : {-0.05, -0.2, 0.3}) {
    for (const Vector3d& v : {Vector3d(0, 0, 0), Vector3d(3, 1, 0.2), Vector3d(-1, 2, -0.1)}) {
      for (int k = 0; k < 3; ++k) {
        fdm::Controls ctl;
        ctl.yaw = k - 1.0;
        ctl.brake_left = 0.5 * k;
        ctl.parking_brake = k == 2;
        fdm::EulerAngles att;
        att.roll_rad = (k - 1) * 10 * kDeg;
        att.pitch_rad = -5 * kDeg;
        att.heading_rad = 30 * kDeg * k;
        const fdm::FlightConditions c = l.at(h, v, ctl, att, Vector3d(0.1, -0.2, 0.3) * k);
        std::vector<double> d = no_anchor();
        for (int i = 0; i < 3; ++i) {  // no anchor, then anchored (and the plane kept) by update()
          const fdm::GearContact g = l.leg.evaluate(c, d);
          const fdm::ForcesMoments f = l.leg.compute_with_state(c, {}, d, {});
          EXPECT_EQ(f.force_body_N, g.forces.force_body_N);
          EXPECT_EQ(f.moment_body_Nm, g.forces.moment_body_Nm);
          if (g.in_contact) {
            ++contacts_seen;
            const Vector3d from_ned = c.T_body_from_ned * (g.normal_force_N * g.normal_ned + g.friction_ned_N);
            EXPECT_LE((from_ned - g.forces.force_body_N).norm(), 1e-12 * g.forces.force_body_N.norm() + 1e-12);
          }
          l.leg.update(c, {}, d, kStep);
        }
      }
    }
  }
  EXPECT_GE(contacts_seen, 2 * 3 * 3 * 3);  // every case of the two heights in the ground
}

TEST(LandingGear, SurfaceTableAndParameterChecks) {
  for (auto s : {fdm::Surface::Concrete, fdm::Surface::Tarmac, fdm::Surface::Dirt, fdm::Surface::Grass,
                 fdm::Surface::Snow, fdm::Surface::Ice}) {
    for (bool wet : {false, true}) {
      const fdm::TyreFriction f = fdm::surface_friction(s, wet);
      EXPECT_GE(f.mu_static, f.mu_kinetic);
      EXPECT_GT(f.mu_kinetic, 0.0);
      EXPECT_GT(f.mu_rolling, 0.0);
    }
  }
  EXPECT_LT(fdm::surface_friction(fdm::Surface::Concrete, true).mu_static,
            fdm::surface_friction(fdm::Surface::Concrete, false).mu_static);
  fdm::LandingGearParams p = test_leg();
  p.contact_body_m = p.attachment_body_m;
  EXPECT_THROW(fdm::LandingGearLeg{p}, std::invalid_argument);
  p = test_leg();
  p.spring_N_per_m = 0.0;
  EXPECT_THROW(fdm::LandingGearLeg{p}, std::invalid_argument);
}

// Bottoming (landing_gear.h): past its stroke s the strut adds k_stop (x - s), k_stop = 10 k.
// The test leg: k = 50 kN/m, c = 5000 N s/m, a 0.5 m strut; its stroke 0.1 m.
fdm::LandingGearParams stroked_leg() {
  fdm::LandingGearParams p = test_leg();
  p.stroke_m = 0.1;
  return p;
}

TEST(LandingGear, BeyondItsStrokeTheStrutBottomsOnAStiffContinuousStop) {
  const OneLeg free_leg(test_leg()), l(stroked_leg());
  const auto d = no_anchor();
  // Within the stroke: the stroke changes nothing, bit for bit.
  const fdm::FlightConditions within = l.at(-0.08, {0, 0, 0.3});
  const fdm::GearContact a = l.leg.evaluate(within, d), b = free_leg.leg.evaluate(within, d);
  EXPECT_FALSE(a.bottomed);
  EXPECT_EQ(a.normal_force_N, b.normal_force_N);
  EXPECT_EQ(a.forces.force_body_N, b.forces.force_body_N);
  // Beyond it: spring, stop and damper, (2.208) plus the stop. The tolerance, 0.1 N, is that of
  // NormalForceIsTheStrutsSpringAndDamper (the compression's rounding at a 6.4e6 m radius).
  const fdm::GearContact g = l.leg.evaluate(l.at(-0.15, {0, 0, 0.2}), d);
  ASSERT_TRUE(g.bottomed);
  EXPECT_NEAR(g.compression_m, 0.15, 1e-6);
  EXPECT_NEAR(g.normal_force_N, 50000 * 0.15 + 10 * 50000 * (0.15 - 0.1) + 5000 * 0.2, 0.1);
  // Continuous at the stroke: across 2 um of compression the force moves by at most the steeper
  // slope, 11 k, times 2 um (11 mN), plus the 0.1 N rounding bound; the stop's own step would be 0.
  const double below = l.leg.evaluate(l.at(-0.1 + 1e-6, {0, 0, 0}), d).normal_force_N;
  const double above = l.leg.evaluate(l.at(-0.1 - 1e-6, {0, 0, 0}), d).normal_force_N;
  EXPECT_NEAR(above - below, 0.0, 11 * 50000 * 2e-6 + 0.1);
  EXPECT_GT(above, below);
  // What the runtime's StrutOverTravel event reads: the compression and the stroke.
  fdm::ComponentReadings r;
  l.leg.read(l.at(-0.15, {0, 0, 0}), {}, d, r);
  EXPECT_NEAR(r.bottomed_compression_m, 0.15, 1e-6);
  EXPECT_EQ(r.bottomed_stroke_m, 0.1);
  fdm::ComponentReadings none;
  l.leg.read(within, {}, d, none);
  EXPECT_EQ(none.bottomed_compression_m, 0.0);
  EXPECT_EQ(none.bottomed_stroke_m, 0.0);
}

// A leg without a stroke is the leg as it was: (2.208) alone however far it is pushed, bit for
// bit, never bottomed, and a whole touchdown flies the same with a stroke the leg never reaches.
TEST(LandingGear, WithoutAStrokeTheStrutIsTheSpringAndDamperBitForBit) {
  const OneLeg l(test_leg());
  const auto d = no_anchor();
  for (double depth : {0.05, 0.3, 0.6}) {
    const fdm::GearContact g = l.leg.evaluate(l.at(-depth, {0, 0, 0.4}), d);
    ASSERT_TRUE(g.in_contact);
    EXPECT_FALSE(g.bottomed);
    EXPECT_EQ(g.normal_force_N, std::max(0.0, 50000 * g.compression_m + 5000 * g.compression_rate_mps));
    fdm::ComponentReadings r;
    l.leg.read(l.at(-depth, {0, 0, 0}), {}, d, r);
    EXPECT_EQ(r.bottomed_compression_m, 0.0);
  }
  const Aircraft plain = tricycle();
  const auto land = [](const Aircraft& a) {
    fdm::InitialConditions ic = standing(0.0, 0.0);
    ic.position.height_m = 1.6;
    ic.vel_ned_mps = {25, 0.5, 1.5};
    fdm::Simulation sim(a.vehicle, environment(std::make_shared<fdm::FlatTerrain>(0.0)), ic, kStep);
    run(sim, 2.0);
    return sim.state();
  };
  const fdm::RigidBodyState s = land(plain);
  EXPECT_GT(s.pos_ecef_m.norm(), 6e6);
  EXPECT_EQ(s.pos_ecef_m, land(tricycle(0.49)).pos_ecef_m);  // 1 cm short of each strut's length
  EXPECT_EQ(s.vel_body_mps, land(tricycle(0.49)).vel_body_mps);
}

}  // namespace

namespace {

// A leg asked always: the same leg without its ground reach, so Vehicle::forces never skips it.
class AlwaysAskedLeg final : public fdm::ForceModel {
 public:
  explicit AlwaysAskedLeg(fdm::LandingGearParams p) : leg_(std::move(p)) {}
  std::size_t discrete_state_count() const override { return leg_.discrete_state_count(); }
  fdm::ForcesMoments compute_with_state(const fdm::FlightConditions& c, std::span<const double> x,
                                        std::span<const double> d, std::span<double> x_dot) const override {
    return leg_.compute_with_state(c, x, d, x_dot);
  }

 private:
  fdm::LandingGearLeg leg_;
};

// A ground contact that gives nothing and counts how often it is asked.
class CountedContact final : public fdm::ForceModel {
 public:
  CountedContact(double reach_m, int& asked) : reach_m_(reach_m), asked_(asked) {}
  std::optional<double> ground_reach_m() const override { return reach_m_; }
  fdm::ForcesMoments compute(const fdm::FlightConditions&) const override {
    ++asked_;
    return {};
  }

 private:
  double reach_m_;
  int& asked_;
};

// Vehicle::forces leaves the wheels out while the body origin is more than their reach above the
// highest ground (ForceModel::ground_reach_m): what they would have given is nothing, so the
// vehicle's forces are those of the same vehicle asking every leg, to the bit, at every height
// from the ground up through the reach and in every attitude (the wheels above, below and beside
// the origin), with the legs' kept planes and anchors as a step on the ground leaves them. A
// counted contact of the legs' deepest reach beside them shows the skip taken above that reach
// and not below it.
TEST(LandingGear, TheVehicleSkipsTheWheelsOnlyWhereTheyGiveNothing) {
  double deepest_m = 0.0;
  for (const auto& p : tricycle_legs()) deepest_m = std::max(deepest_m, fdm::LandingGearLeg(p).ground_reach_m().value());
  ASSERT_GT(deepest_m, 1.0);
  int asked = 0;
  std::vector<std::unique_ptr<fdm::ForceModel>> skipping, asking;
  for (const auto& p : tricycle_legs()) {
    skipping.push_back(std::make_unique<fdm::LandingGearLeg>(p));
    asking.push_back(std::make_unique<AlwaysAskedLeg>(p));
  }
  skipping.push_back(std::make_unique<CountedContact>(deepest_m, asked));
  const std::vector<fdm::MassElement> mass = tricycle().vehicle->mass_elements();
  const fdm::Vehicle vehicle("tricycle", mass, std::move(skipping));
  const fdm::Vehicle reference("tricycle", mass, std::move(asking));

  const fdm::Environment env = environment(std::make_shared<fdm::FlatTerrain>(0.0));
  int touching = 0, above = 0;
  for (double h = 0.5; h < 4.0; h += 0.0625) {
    for (double pitch_deg = -180.0; pitch_deg < 180.0; pitch_deg += 30.0) {
      for (double roll_deg = -180.0; roll_deg < 180.0; roll_deg += 45.0) {
        fdm::InitialConditions ic;
        ic.position.height_m = h;
        ic.vel_ned_mps = {3.0, 0.5, 0.2};
        ic.attitude = {roll_deg * kDeg, pitch_deg * kDeg, 0.3};
        ic.omega_body_rps = {0.1, -0.05, 0.02};
        fdm::RigidBodyState s = fdm::initial_state(ic, env);
        std::vector<double> d(vehicle.discrete_state_count(), 0.0);
        const fdm::FlightConditions c = fdm::flight_conditions(s, env, {});
        vehicle.update(c, s.components, d, kStep);  // the planes kept, the anchors set where touching
        fdm::ComponentStates dot_a, dot_b;
        const int asked_before = asked;
        const fdm::ForcesMoments fa = vehicle.forces(c, s.components, d, dot_a);
        const fdm::ForcesMoments fb = reference.forces(c, s.components, d, dot_b);
        ASSERT_EQ(fa.force_body_N, fb.force_body_N) << "h " << h << " pitch " << pitch_deg << " roll " << roll_deg;
        ASSERT_EQ(fa.moment_body_Nm, fb.moment_body_Nm);
        // The origin's height above the flat ground is h to well under a millimetre here.
        if (h > deepest_m + 1e-3) {
          ASSERT_EQ(asked, asked_before) << "asked at h " << h;
        }
        if (h < deepest_m - 1e-3) {
          ASSERT_EQ(asked, asked_before + 1) << "skipped at h " << h;
        }
        if (h > deepest_m + 1e-3) ++above;
        if (fb.force_body_N.norm() > 0.0) ++touching;
      }
    }
  }
  EXPECT_GT(above, 0);     // heights where the skip had to be taken were flown
  EXPECT_GT(touching, 0);  // and some attitudes below the reach touched the ground
}

}  // namespace
