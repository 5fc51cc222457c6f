#include "fdm/rotor_system.h"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "fdm/units.h"

namespace fdm {

RotorSystem::RotorSystem(MainRotor main, TailRotor tail, RotorDrive drive, double initial_omega, bool running)
    : main_(std::move(main)), tail_(std::move(tail)), drive_(std::move(drive)), initial_omega_(initial_omega),
      initially_running_(running) {}

RotorDriveState RotorSystem::drive_state(std::span<const double> x, std::span<const double> d) {
  return {x[kRotorOmega], x[kClutchSlip], x[kGovernor], d[kRunning] > 0.5};
}

void RotorSystem::initialize(std::span<double> x, std::span<double> d) const {
  x[kRotorOmega] = initial_omega_;
  x[kClutchSlip] = 0.0;
  x[kGovernor] = 0.0;
  d[kRunning] = initially_running_ ? 1.0 : 0.0;
  std::fill(d.begin() + kSwashplateKept, d.end(), 0.0);  // none kept
}

void RotorSystem::initialize_in_flight(std::span<double> x, std::span<double> d) const {
  x[kRotorOmega] = drive_.governed_omega_rad_s();
  x[kClutchSlip] = 0.0;
  x[kGovernor] = 0.0;
  d[kRunning] = 1.0;
  std::fill(d.begin() + kSwashplateKept, d.end(), 0.0);
}

MainRotor::Swashplate RotorSystem::swashplate(const Controls& c, std::span<const double> d) const {
  MainRotor::Swashplate s;
  main_.tilts(c, s.back_rad, s.right_rad);
  const auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  if (!(d[kSwashplateKept] > 0.5 && same(d[kTiltBack], s.back_rad) && same(d[kTiltRight], s.right_rad)))
    return main_.swashplate(c);
  s.trig = {d[kCosBack], d[kSinBack], d[kCosRight], d[kSinRight]};
  return s;
}

RotorSystem::Output RotorSystem::rotors(const FlightConditions& c, double omega, std::span<const double> d) const {
  const MainRotor::Solution m = main_.solution_inputs(c, omega, swashplate(c.controls, d));
  const TailRotor::Solution t = tail_.solution_inputs(c, omega);
  if (!(m.loaded && t.loaded)) return {main_.evaluate(c, omega), tail_.evaluate(c, omega), {}, {}};
  // The two inflows at once: their serial chains overlap (the same numbers as one by one).
  const auto [main_ti, tail_ti] = rotor::solve_thrust_and_inflow(m.blade, m.in, tail_.blade(), t.in);
  return {main_.output(c, omega, m, main_ti), tail_.output(c, t, tail_ti), {}, {}};
}

RotorSystem::Output RotorSystem::evaluate(const FlightConditions& c, std::span<const double> x,
                                          std::span<const double> d) const {
  const RotorDriveState s = drive_state(x, d);
  Output o = rotors(c, s.rotor_omega_rad_s, d);
  const double load = o.main.torque_Nm + o.tail.torque_Nm * tail_.parameters().gear_ratio;
  o.drive = drive_.evaluate(c.controls, c.air, s, load);

  const double j_r = drive_.parameters().rotor_inertia_kgm2;
  // The main rotor shaft's torque: the clutch's less what the tail rotor takes (both referred to
  // the main rotor); in steady running it equals the main rotor's aerodynamic torque.
  const double main_shaft = o.drive.rotor_shaft_torque_Nm - o.tail.torque_Nm * tail_.parameters().gear_ratio;
  const Eigen::Vector3d& axis = o.main.spin_axis_body;
  o.loads = o.main.loads;
  o.loads += o.tail.loads;
  o.loads.moment_body_Nm += -main_shaft * axis - c.omega_inertial_body_rps.cross(j_r * s.rotor_omega_rad_s * axis);
  return o;
}

ForcesMoments RotorSystem::compute_with_state(const FlightConditions& c, std::span<const double> x,
                                              std::span<const double> d, std::span<double> x_dot) const {
  const Output o = evaluate(c, x, d);
  x_dot[kRotorOmega] = o.drive.rotor_omega_dot;
  x_dot[kClutchSlip] = o.drive.slip_dot;
  x_dot[kGovernor] = o.drive.governor_dot;
  return o.loads;
}

void RotorSystem::update(const FlightConditions& c, std::span<const double> x, std::span<double> d, double) const {
  d[kRunning] = drive_.running_after(c.controls, c.air, drive_state(x, d)) ? 1.0 : 0.0;
  // The swashplate of this step's controls, kept for the next step: while the cyclic holds still
  // the next step's four evaluations take its trig from here instead of two sincos each.
  const MainRotor::Swashplate s = main_.swashplate(c.controls);
  d[kSwashplateKept] = 1.0;
  d[kTiltBack] = s.back_rad, d[kTiltRight] = s.right_rad;
  d[kCosBack] = s.trig.cos_back, d[kSinBack] = s.trig.sin_back;
  d[kCosRight] = s.trig.cos_right, d[kSinRight] = s.trig.sin_right;
}

double RotorSystem::fuel_flow_kg_s(const FlightConditions& c, std::span<const double> x,
                                   std::span<const double> d) const {
  return drive_.fuel_flow_kg_s(c.controls, c.air, drive_state(x, d));
}

void RotorSystem::read(const FlightConditions& c, std::span<const double> x, std::span<const double> d,
                       ComponentReadings& r) const {
  const Output o = evaluate(c, x, d);
  if (r.engine_rpm == 0.0) r.engine_rpm = o.drive.engine_omega_rad_s / units::rpm_rad_s;
  r.engine_power_W += o.drive.engine.net_power_W;
  r.manifold_pressure_Pa = std::max(r.manifold_pressure_Pa, o.drive.engine.manifold_pressure_Pa);
  r.fuel_flow_kg_s += o.drive.engine.fuel_flow_kg_s;
  r.engines_running += d[kRunning] > 0.5 ? 1 : 0;
  r.rotor_rpm = x[kRotorOmega] / units::rpm_rad_s;
  r.main_rotor_power_W += o.main.power_W;
  r.tail_rotor_power_W += o.tail.power_W;
  r.main_rotor_thrust_N += o.main.thrust_N;
  r.collective_pitch_rad = main_.root_pitch_rad(c.controls.collective) + 0.75 * main_.parameters().blades.twist_rad;
  r.low_rotor_rpm = r.low_rotor_rpm ||
                    x[kRotorOmega] < drive_.parameters().low_rpm_warning_fraction * drive_.parameters().nominal_rotor_omega_rad_s;
}

}  // namespace fdm
