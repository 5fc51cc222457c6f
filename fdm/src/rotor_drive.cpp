#include "fdm/rotor_drive.h"

#include <algorithm>
#include <stdexcept>

namespace fdm {

RotorDrive::RotorDrive(PistonEngine engine, const RotorDriveParameters& p) : engine_(std::move(engine)), p_(p) {
  if (!(p_.gear_ratio > 0.0)) throw std::invalid_argument("rotor drive: the gear ratio must be positive");
  if (!(p_.rotor_inertia_kgm2 > 0.0)) throw std::invalid_argument("rotor drive: the rotor inertia must be positive");
  if (!(p_.engine_inertia_kgm2 > 0.0)) throw std::invalid_argument("rotor drive: the engine inertia must be positive");
  if (!(p_.nominal_rotor_omega_rad_s > 0.0)) throw std::invalid_argument("rotor drive: the rotor speed must be positive");
  if (!(p_.governor_washout_s > 0.0)) throw std::invalid_argument("rotor drive: the governor washout must be positive");
}

double RotorDrive::throttle(const Controls& c, const RotorDriveState& s, bool& governing) const {
  const double grip = std::clamp(c.throttle, 0.0, 1.0);
  const double correlator = p_.correlator_idle + p_.correlator_per_collective * std::clamp(c.collective, 0.0, 1.0);
  governing = grip >= kGripGovernorMin &&
              s.rotor_omega_rad_s >= p_.governor_engage_fraction * p_.nominal_rotor_omega_rad_s;
  // Below the governor's engage speed the pilot's hand is the throttle: the start and the run-up
  // to flight rpm are flown on the twist grip (R44 POH, section 4). (With the grip only capping
  // the correlator there, a grounded rotor stayed at the correlator's idle power, about 73 %,
  // short of the governor's 80 %: the R44 could never lift off from a start on the ground.)
  if (!governing) return grip;
  const double error_percent = 100.0 * (governed_omega_rad_s() - s.rotor_omega_rad_s) / p_.nominal_rotor_omega_rad_s;
  const double demand = correlator + p_.governor_gain_per_percent * error_percent + s.governor_percent / 100.0;
  return std::min(grip, std::clamp(demand, 0.0, 1.0));
}

PistonEngineInputs RotorDrive::engine_inputs(const Controls& c, const RotorDriveState& s, double throttle) {
  PistonEngineInputs in;
  in.throttle = throttle;
  in.mixture = c.mixture;
  in.magnetos = c.magnetos <= 0 ? Magnetos::Off : c.magnetos == 1 ? Magnetos::Left
                : c.magnetos == 2 ? Magnetos::Right : Magnetos::Both;
  in.running = s.running;
  in.starter = c.starter;
  return in;
}

double RotorDrive::fuel_flow_kg_s(const Controls& c, const AtmosphereState& air, const RotorDriveState& s) const {
  bool governing = false;
  const double butterfly = throttle(c, s, governing);  // as evaluate()'s: it does not depend on the load
  return engine_.evaluate(engine_inputs(c, s, butterfly), engine_omega_rad_s(s), air).fuel_flow_kg_s;
}

RotorDriveOutput RotorDrive::evaluate(const Controls& c, const AtmosphereState& air, const RotorDriveState& s,
                                      double load) const {
  RotorDriveOutput o;
  bool governing = false;
  o.throttle = throttle(c, s, governing);
  const double error_percent = 100.0 * (governed_omega_rad_s() - s.rotor_omega_rad_s) / p_.nominal_rotor_omega_rad_s;
  o.governor_dot = governing ? p_.governor_integral_per_percent_s * error_percent
                             : -s.governor_percent / p_.governor_washout_s;

  const double N = p_.gear_ratio;
  o.engine_omega_rad_s = engine_omega_rad_s(s);
  o.engine = engine_.evaluate(engine_inputs(c, s, o.throttle), o.engine_omega_rad_s, air);
  const double q_engine = o.engine.shaft_torque_Nm;

  if (s.slip_rad_s <= kEngagedSlip) {  // one shaft, if the clutch would carry a positive torque
    const double omega_dot = (N * q_engine - load) / (p_.rotor_inertia_kgm2 + N * N * p_.engine_inertia_kgm2);
    const double clutch = p_.rotor_inertia_kgm2 * omega_dot + load;
    if (clutch >= 0.0) {
      o.clutch_engaged = true;
      o.rotor_omega_dot = omega_dot;
      o.slip_dot = -s.slip_rad_s / kSlipRelaxation_s;
      o.rotor_shaft_torque_Nm = clutch;
      return o;
    }
  }
  o.rotor_omega_dot = -load / p_.rotor_inertia_kgm2;
  o.slip_dot = N * o.rotor_omega_dot - q_engine / p_.engine_inertia_kgm2;
  return o;
}

bool RotorDrive::running_after(const Controls& c, const AtmosphereState& air, const RotorDriveState& s) const {
  const double omega_e = p_.gear_ratio * s.rotor_omega_rad_s - s.slip_rad_s;
  const bool sparks = c.magnetos > 0;
  const bool burns = engine_.burns(c.mixture, air.density_kg_m3);  // this engine's carburettor
  return sparks && burns && omega_e >= (s.running ? p_.stall_omega_rad_s : p_.catch_omega_rad_s);
}

}  // namespace fdm
