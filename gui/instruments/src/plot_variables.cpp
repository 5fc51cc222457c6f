#include "flightsim/instruments/plot_variables.h"

#include <array>
#include <cmath>

namespace flightsim::instruments {
namespace {

using S = fdm::rt::Snapshot;
using Q = Quantity;
// Exact by definition: the nautical mile is 1852 m, the international foot 0.3048 m.
constexpr double kKt = 3600.0 / 1852.0;       // per m/s
constexpr double kKmh = 3.6;                  // per m/s
constexpr double kFt = 1.0 / 0.3048;          // per m
constexpr double kFpm = 60.0 / 0.3048;        // ft/min per m/s
constexpr double kInHg = 1.0 / 3386.389;      // per Pa
constexpr double kG = 1.0 / 9.80665;          // g per m/s2

// Captureless lambdas convert to the function pointers of the table.
const std::array kVariables{
    PlotVariable{"indicated airspeed", "m/s", [](const S& s) { return s.instruments.indicated_airspeed_mps; }, Q::Speed},
    PlotVariable{"true airspeed", "m/s", [](const S& s) { return s.instruments.true_airspeed_mps; }, Q::Speed},
    PlotVariable{"ground speed", "m/s", [](const S& s) { return std::hypot(s.sample.vn_mps, s.sample.ve_mps); }, Q::Speed},
    PlotVariable{"mach", "-", [](const S& s) { return s.sample.mach; }},
    PlotVariable{"pressure altitude", "m", [](const S& s) { return s.instruments.pressure_altitude_m; }, Q::Altitude},
    PlotVariable{"geodetic altitude", "m", [](const S& s) { return s.sample.altitude_m; }, Q::Altitude},
    PlotVariable{"vertical speed", "m/s", [](const S& s) { return s.instruments.vertical_speed_mps; }, Q::VerticalSpeed},
    PlotVariable{"alpha", "deg", [](const S& s) { return s.sample.alpha_deg; }},
    PlotVariable{"beta", "deg", [](const S& s) { return s.sample.beta_deg; }},
    PlotVariable{"roll", "deg", [](const S& s) { return s.sample.roll_deg; }},
    PlotVariable{"pitch", "deg", [](const S& s) { return s.sample.pitch_deg; }},
    PlotVariable{"heading", "deg", [](const S& s) { return s.sample.heading_deg; }},
    PlotVariable{"roll rate p", "deg/s", [](const S& s) { return s.sample.p_dps; }},
    PlotVariable{"pitch rate q", "deg/s", [](const S& s) { return s.sample.q_dps; }},
    PlotVariable{"yaw rate r", "deg/s", [](const S& s) { return s.sample.r_dps; }},
    PlotVariable{"turn rate", "deg/s", [](const S& s) { return s.instruments.turn_rate_rps * 57.29577951308232; }},
    PlotVariable{"load factor", "g", [](const S& s) { return s.instruments.load_factor; }},
    PlotVariable{"lateral acceleration", "g", [](const S& s) { return s.instruments.slip_mps2 * kG; }},
    PlotVariable{"dynamic pressure", "Pa", [](const S& s) { return s.sample.dynamic_pressure_Pa; }},
    PlotVariable{"engine rpm", "rpm", [](const S& s) { return s.instruments.engine_rpm; }},
    PlotVariable{"rotor rpm", "rpm", [](const S& s) { return s.instruments.rotor_rpm; }},
    PlotVariable{"manifold pressure", "inHg", [](const S& s) { return s.instruments.manifold_pressure_Pa * kInHg; }},
    PlotVariable{"engine power", "hp", [](const S& s) { return s.instruments.engine_power_W / 745.69987158227022; }},
    PlotVariable{"fuel flow", "kg/h", [](const S& s) { return s.instruments.fuel_flow_kg_s * 3600.0; }},
    PlotVariable{"fuel", "kg", [](const S& s) { return s.instruments.fuel_kg; }},
    PlotVariable{"pitch control", "-1..1", [](const S& s) { return s.controls.pitch; }},
    PlotVariable{"roll control", "-1..1", [](const S& s) { return s.controls.roll; }},
    PlotVariable{"yaw control", "-1..1", [](const S& s) { return s.controls.yaw; }},
    PlotVariable{"throttle", "0..1", [](const S& s) { return s.controls.throttle; }},
    PlotVariable{"collective", "0..1", [](const S& s) { return s.controls.collective; }},
    PlotVariable{"flaps", "0..1", [](const S& s) { return s.controls.flaps; }},
    PlotVariable{"pitch trim", "-1..1", [](const S& s) { return s.controls.pitch_trim; }},
    PlotVariable{"lateness p50", "ms", [](const S& s) { return s.telemetry.lateness_p50_ns * 1e-6; }},
    PlotVariable{"lateness p99", "ms", [](const S& s) { return s.telemetry.lateness_p99_ns * 1e-6; }},
    PlotVariable{"step compute", "us", [](const S& s) { return s.telemetry.step_compute_last_ns * 1e-3; }},
    PlotVariable{"dropped steps", "-", [](const S& s) { return static_cast<double>(s.telemetry.dropped_steps); }},
};

}  // namespace

DisplayUnit display_unit(const PlotVariable& v, PlotUnits units) {
  const bool metric = units == PlotUnits::Metric;
  switch (v.quantity) {
    case Q::Speed: return metric ? DisplayUnit{kKmh, "km/h"} : DisplayUnit{kKt, "kt"};
    case Q::Altitude: return metric ? DisplayUnit{1.0, "m"} : DisplayUnit{kFt, "ft"};
    case Q::VerticalSpeed: return metric ? DisplayUnit{1.0, "m/s"} : DisplayUnit{kFpm, "ft/min"};
    case Q::Other: break;
  }
  return {1.0, v.unit};
}

std::span<const PlotVariable> plot_variables() { return kVariables; }

const PlotVariable* find_plot_variable(std::string_view name) {
  for (const auto& v : kVariables)
    if (v.name == name) return &v;
  return nullptr;
}

}  // namespace flightsim::instruments
