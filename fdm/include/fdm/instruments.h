#pragma once
// What the cockpit instruments are driven by, computed from the FDM state: the physical
// quantities at the sensors (pitot-static air data, the ball's specific force). The instruments'
// own behaviour (lag, the altimeter's pressure setting) belongs to the instrument models.
#include <cstdint>

#include "fdm/simulation.h"

namespace fdm {

enum Warning : std::uint32_t {
  kWarningNone = 0,
  kWarningLowRotorRpm = 1u << 0,  // set by rotorcraft (RotorSystem: below 97 % on the R44)
  kWarningStall = 1u << 1,        // set by wings (to come)
};

struct InstrumentData {
  double indicated_airspeed_mps = 0.0;  // calibrated airspeed from the impact pressure
  double true_airspeed_mps = 0.0;
  double pressure_altitude_m = 0.0;     // standard-day altitude of the static pressure
  double static_pressure_Pa = 0.0;
  double vertical_speed_mps = 0.0;      // up positive
  double turn_rate_rps = 0.0;           // rate of change of heading
  double slip_mps2 = 0.0;               // lateral specific force, body y (the ball moves opposite)
  double load_factor = 0.0;             // -specific force along body z, in g
  // From the components (zero where the vehicle has none), see ComponentReadings.
  double engine_rpm = 0.0;
  double rotor_rpm = 0.0;
  double main_rotor_power_W = 0.0;
  double tail_rotor_power_W = 0.0;
  double manifold_pressure_Pa = 0.0;
  double engine_power_W = 0.0;
  double fuel_flow_kg_s = 0.0;
  double fuel_kg = 0.0;                 // in all tanks
  int wheels_on_ground = 0;             // landing-gear legs in contact
  double bottomed_compression_m = 0.0;  // the strut furthest beyond its stroke, and that stroke
  double bottomed_stroke_m = 0.0;       // (0 and 0: none bottomed), see ComponentReadings
  /// Over the terrain under the body origin: the origin's height, and the lowest centre of a
  /// mass element (the structure's clearance; below zero a part of the airframe is in the
  /// ground). +infinity without a terrain.
  double height_above_ground_m = 0.0;
  double structure_clearance_m = 0.0;
  std::uint32_t warnings = kWarningNone;
};

/// Calibrated airspeed from the impact pressure of a pitot tube: the subsonic isentropic
/// relation, and Rayleigh's pitot formula above Mach 1 (NACA TR-1135 eqs. 48 and 100).
double calibrated_airspeed_mps(double mach, double static_pressure_Pa);
/// The inverse: the true airspeed at which the pitot tube reads a calibrated airspeed in this air.
double true_airspeed_from_calibrated_mps(double cas_mps, const AtmosphereState& air);

/// The lowest centre of the vehicle's mass elements below the body origin [m] (positive down),
/// with the attitude of `c`: how far down the structure reaches.
double structure_depth_m(const Vehicle& v, const FlightConditions& c);

InstrumentData instrument_data(const Simulation& sim);
/// The same with other inputs than those of the last step (a trimmed state before it is flown).
InstrumentData instrument_data(const Simulation& sim, const Controls& controls);

}  // namespace fdm
