#include "fdm/instruments.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdm {
namespace {
constexpr double kGamma = 1.4;
constexpr double kG0 = 9.80665;

// Impact pressure q_c over static pressure p at Mach M.
double impact_over_static(double m) {
  if (m <= 1.0) return std::pow(1.0 + 0.5 * (kGamma - 1.0) * m * m, kGamma / (kGamma - 1.0)) - 1.0;
  // Rayleigh pitot formula (normal shock ahead of the probe), TR-1135 eq. 100.
  const double a = std::pow(0.5 * (kGamma + 1.0) * m * m, kGamma / (kGamma - 1.0));
  const double b = std::pow((kGamma + 1.0) / (2.0 * kGamma * m * m - (kGamma - 1.0)), 1.0 / (kGamma - 1.0));
  return a * b - 1.0;
}
}  // namespace

double calibrated_airspeed_mps(double mach, double p) {
  const double qc = impact_over_static(mach) * p;
  // The airspeed that gives the same impact pressure at sea-level standard conditions: explicit
  // below Mach 1, a bounded bisection (60 halvings, 1e-16 relative) above.
  const double ratio = qc / Atmosphere::kSeaLevelPressure_Pa;
  double m0 = std::sqrt(2.0 / (kGamma - 1.0) * (std::pow(ratio + 1.0, (kGamma - 1.0) / kGamma) - 1.0));
  if (m0 > 1.0) {
    double lo = 1.0, hi = 50.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (impact_over_static(mid) < ratio ? lo : hi) = mid;
    }
    m0 = 0.5 * (lo + hi);
  }
  return m0 * Atmosphere::kSeaLevelSpeedOfSound_mps;
}

double true_airspeed_from_calibrated_mps(double cas_mps, const AtmosphereState& air) {
  // calibrated_airspeed_mps rises monotonically with the Mach number: bisect (60 halvings).
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (calibrated_airspeed_mps(mid, air.pressure_Pa) < cas_mps ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) * air.speed_of_sound_mps;
}

double structure_depth_m(const Vehicle& v, const FlightConditions& c) {
  double depth = -std::numeric_limits<double>::infinity();
  for (const MassElement& e : v.mass_elements()) depth = std::max(depth, c.T_body_from_ned.col(2).dot(e.cm_body_m));
  return depth;
}

namespace {
// The terrain is sampled under the body origin only: over the few metres an airframe spans the
// ground is taken as a plane at that elevation (as the gear takes the ellipsoid, landing_gear.h).
void fill_clearances(const Simulation& sim, const FlightConditions& c, InstrumentData& d) {
  const Terrain* t = sim.environment().terrain.get();
  if (!t) {
    d.height_above_ground_m = d.structure_clearance_m = std::numeric_limits<double>::infinity();
    return;
  }
  const Geodetic where = c.position.geodetic();
  d.height_above_ground_m = where.height_m - t->at(where).elevation_m;
  d.structure_clearance_m = d.height_above_ground_m - structure_depth_m(sim.vehicle(), c);
}
}  // namespace

InstrumentData instrument_data(const Simulation& sim) { return instrument_data(sim, sim.controls()); }

InstrumentData instrument_data(const Simulation& sim, const Controls& controls) {
  const FlightConditions c = sim.conditions(controls);
  InstrumentData d;
  d.true_airspeed_mps = c.tas_mps;
  d.static_pressure_Pa = c.air.pressure_Pa;
  d.indicated_airspeed_mps = calibrated_airspeed_mps(c.mach, c.air.pressure_Pa);
  d.pressure_altitude_m = Atmosphere::pressure_altitude_m(c.air.pressure_Pa);
  d.vertical_speed_mps = -c.vel_ned_mps.z();
  // Heading rate from the Earth-relative body rates (spec 2.27, third row).
  const EulerAngles e = euler_from_dcm(c.T_body_from_ned);
  const Eigen::Vector3d& w = c.omega_air_body_rps;
  const double cos_theta = std::cos(e.pitch_rad);
  d.turn_rate_rps = std::abs(cos_theta) > 1e-6
                        ? (w.y() * std::sin(e.roll_rad) + w.z() * std::cos(e.roll_rad)) / cos_theta
                        : 0.0;
  // Specific force: the applied (non-gravitational) force per unit mass, what accelerometers feel.
  ComponentStates unused_dot;
  const Eigen::Vector3d specific =
      sim.vehicle().forces(c, sim.state().components, sim.discrete_states(), unused_dot).force_body_N /
      sim.mass().mass_kg;
  d.slip_mps2 = specific.y();
  d.load_factor = -specific.z() / kG0;
  const ComponentReadings r = sim.vehicle().read(c, sim.state().components, sim.discrete_states());
  d.engine_rpm = r.engine_rpm;
  d.rotor_rpm = r.rotor_rpm;
  d.main_rotor_power_W = r.main_rotor_power_W;
  d.tail_rotor_power_W = r.tail_rotor_power_W;
  if (r.low_rotor_rpm) d.warnings |= kWarningLowRotorRpm;
  d.manifold_pressure_Pa = r.manifold_pressure_Pa;
  d.engine_power_W = r.engine_power_W;
  d.fuel_flow_kg_s = r.fuel_flow_kg_s;
  d.fuel_kg = sim.fuel_total_kg();
  d.wheels_on_ground = r.wheels_on_ground;
  d.bottomed_compression_m = r.bottomed_compression_m;
  d.bottomed_stroke_m = r.bottomed_stroke_m;
  fill_clearances(sim, c, d);
  return d;
}

}  // namespace fdm
