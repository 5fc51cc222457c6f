#include "flightsim/instruments/panel_dynamics.h"

#include <numbers>

namespace flightsim::instruments {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

PanelDynamics::PanelDynamics(const DynamicsSpec& spec)
    : airspeed_(spec.airspeed_lag_s),
      vsi_(spec.vsi_lag_s),
      fuel_(spec.fuel_lag_s),
      altimeter_(spec.altimeter_lag_s),
      ball_(spec.ball_frequency_rps, spec.ball_damping, spec.ball_stop_rad),
      turn_(spec.turn_cant_rad, spec.turn_lag_s),
      gyro_(spec.gyro_drift_rps) {}

void PanelDynamics::read_direct(const fdm::rt::Snapshot& s) {
  const auto& in = s.instruments;
  out_.pitch_rad = s.sample.pitch_deg * kDeg;
  out_.roll_rad = s.sample.roll_deg * kDeg;
  out_.heading_rad = gyro_.reading_rad(s.sample.heading_deg * kDeg);
  out_.engine_rpm = in.engine_rpm;
  out_.rotor_rpm = in.rotor_rpm;
  out_.manifold_pressure_Pa = in.manifold_pressure_Pa;
  out_.flaps = s.surfaces.flaps;  // the flaps' position indicator, not the lever
  out_.pitch_trim = s.surfaces.pitch_trim;
  out_.warnings = in.warnings;
  out_.airspeed_mps = airspeed_.value();
  out_.vertical_speed_mps = vsi_.value();
  out_.fuel_kg = fuel_.value();
  out_.altitude_m = altimeter_.indicated_m();
  out_.setting_Pa = altimeter_.setting_Pa();
  out_.turn_rate_rps = turn_.turn_rate_rps();
  out_.ball_rad = ball_.angle_rad();
}

void PanelDynamics::reset(const fdm::rt::Snapshot& s) {
  const auto& in = s.instruments;
  airspeed_.reset(in.indicated_airspeed_mps);
  vsi_.reset(in.vertical_speed_mps);
  fuel_.reset(in.fuel_kg);
  altimeter_.reset(in.static_pressure_Pa);
  ball_.reset(in.slip_mps2, in.load_factor);
  turn_.reset(in.turn_rate_rps);
  gyro_.reset();
  read_direct(s);
}

void PanelDynamics::advance(const fdm::rt::Snapshot& s, double dt_s) {
  const auto& in = s.instruments;
  airspeed_.advance(in.indicated_airspeed_mps, dt_s);
  vsi_.advance(in.vertical_speed_mps, dt_s);
  fuel_.advance(in.fuel_kg, dt_s);
  altimeter_.advance(in.static_pressure_Pa, dt_s);
  ball_.advance(in.slip_mps2, in.load_factor, dt_s);
  turn_.advance(in.turn_rate_rps, s.sample.p_dps * kDeg, dt_s);
  gyro_.advance(dt_s);
  read_direct(s);
}

}  // namespace flightsim::instruments
