#pragma once
// A helicopter's drive (spec 2.8.1 and the R44's): a piston engine, a throttle correlator and a
// governor that hold the rotor speed, a freewheeling (sprag) clutch, and the rotor speed as a state
// with the inertia of the rotors.
//
// States (continuous): the main rotor speed Omega [rad/s]; the clutch slip s = N Omega - omega_e
// [rad/s, engine side], zero while the engine drives the rotor and positive when the rotor
// overruns the engine (autorotation); the governor's integral g [percent of throttle travel].
// Discrete: the engine running (the start and stop logic of the airplane's engine).
//
// The clutch is engaged when s <= kEngagedSlip and the torque it would transmit to the rotor is
// not negative; then engine and rotors turn as one shaft,
//   (J_r + N^2 J_e) Omega_dot = N Q_e - Q_load,   s_dot = -s / kSlipRelaxation_s,
// else they turn apart: J_r Omega_dot = -Q_load, J_e omega_e_dot = Q_e. Q_load is the rotors'
// aerodynamic torque at the main rotor shaft (the tail rotor's times its gear ratio).
//
// Throttle (the butterfly): with the governor active, min(twist grip, correlator + governor), with
// the correlator linear in the collective and the governor a PI law on the rotor speed error
// (percent); it is active with the grip above kGripGovernorMin and the rotor above the engage
// speed (the R44's governor works above 80 % rotor speed). The grip rolled to idle overrides the
// governor (the pilot's override of the R44's governor). Below the engage speed the grip alone is
// the throttle: the pilot brings the rotor up to speed by hand. Inactive, the integral washes out (g_dot = -g / tau), so that a steady state
// exists in autorotation.
#include "fdm/atmosphere.h"
#include "fdm/controls.h"
#include "fdm/piston_engine.h"

namespace fdm {

struct RotorDriveParameters {
  double gear_ratio = 1.0;                // engine speed / main rotor speed
  double rotor_inertia_kgm2 = 0.0;        // rotors and transmission, referred to the main rotor shaft
  double engine_inertia_kgm2 = 0.0;       // crankshaft, fan and clutch, on the engine shaft
  double nominal_rotor_omega_rad_s = 0.0; // 100 % rotor speed
  double governed_fraction = 1.02;        // the governor's set point
  double governor_engage_fraction = 0.80;
  double governor_gain_per_percent = 0.0; // throttle per percent of rotor speed error
  double governor_integral_per_percent_s = 0.0;  // integral: percent throttle per second per percent error
  double governor_washout_s = 1.0;
  double correlator_idle = 0.0;           // throttle at collective 0 ...
  double correlator_per_collective = 0.0; // ... plus this times the collective
  double low_rpm_warning_fraction = 0.97;
  double catch_omega_rad_s = 0.0;         // engine speeds of the start and stop logic
  double stall_omega_rad_s = 0.0;
};

struct RotorDriveState {
  double rotor_omega_rad_s = 0.0;
  double slip_rad_s = 0.0;
  double governor_percent = 0.0;
  bool running = false;
};

struct RotorDriveOutput {
  double throttle = 0.0;           // butterfly, 0..1
  double engine_omega_rad_s = 0.0;
  PistonEngineOutput engine;
  bool clutch_engaged = false;
  double rotor_shaft_torque_Nm = 0.0;  // what the clutch gives the rotor system (0 when freewheeling)
  double rotor_omega_dot = 0.0, slip_dot = 0.0, governor_dot = 0.0;
};

class RotorDrive {
 public:
  static constexpr double kEngagedSlip = 1e-3;       // rad/s
  static constexpr double kSlipRelaxation_s = 0.05;  // holds s at 0 against rounding while engaged
  static constexpr double kGripGovernorMin = 0.1;

  RotorDrive(PistonEngine engine, const RotorDriveParameters& p);  // throws std::invalid_argument
  const RotorDriveParameters& parameters() const { return p_; }
  const PistonEngine& engine() const { return engine_; }

  /// The drive at its state, with the rotors' load torque at the main rotor shaft.
  RotorDriveOutput evaluate(const Controls& c, const AtmosphereState& air, const RotorDriveState& s,
                            double load_torque_Nm) const;
  /// The engine's fuel flow at this state [kg/s]: evaluate()'s engine.fuel_flow_kg_s, which the
  /// load does not change.
  double fuel_flow_kg_s(const Controls& c, const AtmosphereState& air, const RotorDriveState& s) const;
  /// Whether the engine runs after this step (the start and stop logic).
  bool running_after(const Controls& c, const AtmosphereState& air, const RotorDriveState& s) const;
  double governed_omega_rad_s() const { return p_.governed_fraction * p_.nominal_rotor_omega_rad_s; }

 private:
  double throttle(const Controls& c, const RotorDriveState& s, bool& governing) const;
  double engine_omega_rad_s(const RotorDriveState& s) const { return p_.gear_ratio * s.rotor_omega_rad_s - s.slip_rad_s; }
  static PistonEngineInputs engine_inputs(const Controls& c, const RotorDriveState& s, double throttle);
  PistonEngine engine_;
  RotorDriveParameters p_;
};

}  // namespace fdm
