// The main rotor's energy balance: the shaft power is the induced power, the profile power and
// the work the rotor's force does on the moving hub, term by term, for both directions of
// rotation. Paying for the profile drag's H force twice (once in the torque's 1 + 3 mu^2 and once
// through the thrust tilt that overcomes the H force applied on the hub) breaks it by
// sigma delta mu^2 / 4: 6.5 hp, 4 % of the power, at the R44's 110 kt.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "fdm/blade_element.h"
#include "fdm/main_rotor.h"
#include "r44_main_rotor.h"

namespace fdm {
namespace {

class RotorPower : public ::testing::TestWithParam<rotor::Rotation> {};

TEST_P(RotorPower, ShaftPowerIsInducedProfileAndPropulsive) {
  const MainRotor rotor(test_vehicles::r44_main_rotor(GetParam()));
  const rotor::BladeParameters b = rotor::blade_parameters(rotor.parameters().blades, GetParam());
  const double omega = 42.73, rho = 1.225;  // 102 %
  for (double speed : {20.0, 40.0, 56.6, 67.0}) {
    FlightConditions c;
    c.air.density_kg_m3 = rho;
    c.vel_air_body_mps = Eigen::Vector3d(speed * std::cos(0.07), 0.0, speed * std::sin(0.07));  // nose 4 deg down
    c.omega_air_body_rps.setZero();
    c.omega_inertial_body_rps.setZero();
    c.controls.collective = 0.55;
    c.controls.pitch = -0.6;  // cyclic forward
    c.controls.roll = -0.2;
    const MainRotorOutput o = rotor.evaluate(c, omega);
    const double tip = omega * 5.029, scale = rho * rotor.disc_area_m2() * tip * tip * tip;
    const double induced = 1.15 * o.lambda_0 * o.thrust_coefficient * scale;
    const double profile = b.solidity * rotor::profile_drag(b, o.thrust_coefficient) / 8.0 * (1.0 + 3.0 * o.mu * o.mu) * scale;
    const double propulsive = o.loads.force_body_N.dot(c.vel_air_body_mps);
    // The torque's tilt term is the small-angle form of the thrust's work T (n . V): with the
    // disc's normal n not normalized it is larger by 1 / |n| - 1 <= (beta_1c^2 + beta_1s^2) / 2
    // of that work (about |propulsive| here, the H force's part being a few percent of it).
    const double tilt2 = o.flapping.beta_1c * o.flapping.beta_1c + o.flapping.beta_1s * o.flapping.beta_1s;
    const double tolerance = 0.6 * tilt2 * 1.2 * std::abs(propulsive) + 1.0;
    EXPECT_NEAR(o.power_W, induced + profile + propulsive, tolerance) << speed << " m/s";
    // The bound stays well below the double count it guards against.
    const double h_power = 0.25 * b.solidity * rotor::profile_drag(b, o.thrust_coefficient) * o.mu * o.mu * scale;
    EXPECT_LT(tolerance, 0.5 * h_power) << speed << " m/s";
    RecordProperty("error_W_at_" + std::to_string(static_cast<int>(speed)), std::to_string(o.power_W - induced - profile - propulsive));
  }
}

INSTANTIATE_TEST_SUITE_P(Rotor, RotorPower,
                         ::testing::Values(rotor::Rotation::CounterClockwise, rotor::Rotation::Clockwise));

}  // namespace
}  // namespace fdm
