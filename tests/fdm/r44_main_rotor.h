#pragma once
// The R44's main and tail rotors as data/aircraft/r44/aircraft.xml gives them, for the tests and
// benchmarks that build a MainRotor or a TailRotor alone (the vehicle does not hand out its
// components).
#include <numbers>

#include <Eigen/Core>

#include "fdm/main_rotor.h"
#include "fdm/tail_rotor.h"

namespace fdm::test_vehicles {

inline MainRotorParameters r44_main_rotor(rotor::Rotation r = rotor::Rotation::CounterClockwise) {
  MainRotorParameters p;
  p.rotation = r;
  p.hub_body_m = Eigen::Vector3d(-0.05, 0.0, -1.75);
  p.blades.radius_m = 5.029;
  p.blades.count = 2;
  p.blades.chord_m = 0.254;
  p.blades.twist_rad = -6.0 * std::numbers::pi / 180.0;
  p.blades.drag_0 = 0.0087, p.blades.drag_1 = -0.0216, p.blades.drag_2 = 0.4;
  p.blades.induced_power_factor = 1.15;
  p.blade_flap_inertia_kgm2 = 228.0;
  p.blade_first_moment_kgm = 68.0;
  p.collective_min_rad = 3.0 * std::numbers::pi / 180.0;
  p.collective_max_rad = 14.0 * std::numbers::pi / 180.0;
  p.cyclic_forward_rad = p.cyclic_aft_rad = p.cyclic_left_rad = p.cyclic_right_rad = 0.12;
  return p;
}

inline TailRotorParameters r44_tail_rotor() {
  TailRotorParameters p;
  p.hub_body_m = Eigen::Vector3d(-5.95, 0.0, -0.6);
  p.thrust_axis_body = Eigen::Vector3d::UnitY();
  p.blades.radius_m = 0.737;
  p.blades.count = 2;
  p.blades.chord_m = 0.13;
  p.blades.twist_rad = 0.0;
  p.blades.drag_0 = 0.0087, p.blades.drag_1 = -0.0216, p.blades.drag_2 = 0.4;
  p.blades.induced_power_factor = 1.15;
  p.gear_ratio = 6.15;
  p.pitch_left_rad = 22.0 * std::numbers::pi / 180.0;
  p.pitch_right_rad = -8.0 * std::numbers::pi / 180.0;
  return p;
}

}  // namespace fdm::test_vehicles
