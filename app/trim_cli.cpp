#include "trim_cli.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "cli_support.h"
#include "fdm/atmosphere.h"
#include "fdm/instruments.h"
#include "fdm/piston_engine.h"
#include "fdm/trim.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"

namespace flightsim {
namespace {

constexpr const char* kTrimUsage =
    "usage: flightsim trim --aircraft NAME|FILE (--tas-mps V | --cas-mps V) (--climb-mps C | --throttle T)\n"
    "                      [--altitude-m H] [--delta-isa-k DT] [--flaps-deg F] [--mass-kg M]\n"
    "                      [--turn-rate-dps R] [--heading-deg PSI] [--latitude-deg LAT] [--longitude-deg LON]\n"
    "                      [--mixture M|best-power]\n"
    "Any two of airspeed, climb and throttle: the third is solved for (with --throttle and --climb-mps,\n"
    "the airspeed, searched from 60 m/s: the fast solution). Prints key=value lines; exit 1 if there\n"
    "is no steady flight, saying which equation and which limits stopped it. The mixture is leaned\n"
    "for best power by default (as a pilot leans for maximum rpm); 1 is full rich.\n"
    "A helicopter: give the airspeed (0: hover) and the climb, or the throttle (0: steady autorotation at\n"
    "--collective, default 0, the climb solved); --track-deg is the flight direction from the heading\n"
    "(90: sideward to the right, 180: rearward). It prints collective, cyclic_long, cyclic_lat, pedal,\n"
    "rotor_rpm, main_rotor_power_w and tail_rotor_power_w too.\n";

struct TrimRequest {
  std::string aircraft;
  double altitude_m = 0.0, delta_isa_K = 0.0, flaps_deg = 0.0, turn_rate_dps = 0.0;
  double heading_deg = 0.0, latitude_deg = 0.0, longitude_deg = 0.0, track_deg = 0.0, collective = 0.0;
  std::optional<double> tas_mps, cas_mps, climb_mps, throttle, mass_kg;
  std::optional<double> mixture;  // none: best power
};

std::optional<double> mixture(std::string_view m) {
  if (m == "best-power") return std::nullopt;
  const double v = parse_number(m, "trim --mixture");
  if (!(v >= 0.0 && v <= 1.0)) throw UsageError{"trim: --mixture must be within 0..1 or best-power"};
  return v;
}

TrimRequest parse_trim(const std::vector<std::string_view>& args) {
  TrimRequest q;
  OptionReader r("trim", args);
  while (!r.done()) {
    const std::string_view o = r.next();
    if (o == "--aircraft") q.aircraft = r.value(o);
    else if (o == "--altitude-m") q.altitude_m = r.number(o);
    else if (o == "--delta-isa-k") q.delta_isa_K = r.number(o);
    else if (o == "--tas-mps") q.tas_mps = r.number(o);
    else if (o == "--cas-mps") q.cas_mps = r.number(o);
    else if (o == "--climb-mps") q.climb_mps = r.number(o);
    else if (o == "--throttle") q.throttle = r.number(o);
    else if (o == "--flaps-deg") q.flaps_deg = r.number(o);
    else if (o == "--mass-kg") q.mass_kg = r.number(o);
    else if (o == "--mixture") q.mixture = mixture(r.value(o));
    else if (o == "--turn-rate-dps") q.turn_rate_dps = r.number(o);
    else if (o == "--heading-deg") q.heading_deg = r.number(o);
    else if (o == "--latitude-deg") q.latitude_deg = r.number(o);
    else if (o == "--longitude-deg") q.longitude_deg = r.number(o);
    else if (o == "--track-deg") q.track_deg = r.number(o);
    else if (o == "--collective") q.collective = r.number(o);
    else r.unknown(o);
  }
  if (q.aircraft.empty()) throw UsageError{"trim: --aircraft is required"};
  if (q.tas_mps && q.cas_mps) throw UsageError{"trim: give --tas-mps or --cas-mps, not both"};
  const int given = (q.tas_mps || q.cas_mps) + q.climb_mps.has_value() + q.throttle.has_value();
  if (given != 2) throw UsageError{"trim: give exactly two of an airspeed, --climb-mps and --throttle"};
  if (q.throttle && !(*q.throttle >= 0.0 && *q.throttle <= 1.0))
    throw UsageError{"trim: --throttle must be within 0..1"};
  if (q.mass_kg && !(*q.mass_kg > 0.0)) throw UsageError{"trim: --mass-kg must be positive"};
  if (!(q.collective >= 0.0 && q.collective <= 1.0)) throw UsageError{"trim: --collective must be within 0..1"};
  return q;
}

// Controls::flaps is normalized to the aircraft's full flap travel.
double flap_input(const fdm::Vehicle& v, double flaps_deg) {
  if (flaps_deg == 0.0) return 0.0;
  const double travel_deg = v.flap_travel_rad() / fdm::units::deg_rad;
  if (!(travel_deg > 0.0)) throw UsageError{"trim: --flaps-deg: " + v.name() + " has no flaps"};
  // The travel went through radians: 30 deg comes back as 30 deg plus or minus an ulp or two.
  const double slack_deg = 1e-9 * travel_deg;
  if (!(flaps_deg >= 0.0 && flaps_deg <= travel_deg + slack_deg)) {
    std::ostringstream o;
    o << "trim: --flaps-deg must be within 0.." << travel_deg << " for " << v.name();
    throw UsageError{o.str()};
  }
  return std::min(flaps_deg / travel_deg, 1.0);
}

void print_result(const fdm::TrimResult& t, const fdm::Vehicle& v, const fdm::Environment& env,
                  std::ostream& out) {
  fdm::Simulation sim(std::make_shared<const fdm::Vehicle>(v), env, t.initial, 0.01);
  const fdm::InstrumentData d = fdm::instrument_data(sim, t.controls);
  constexpr double deg = 1.0 / fdm::units::deg_rad;
  out << "converged=" << (t.converged ? "true" : "false") << "\n"
      << "iterations=" << t.iterations << "\n"
      << "max_residual=" << t.max_residual << "\n"
      << "mass_kg=" << v.mass().mass_kg << "\n"
      << "tas_mps=" << t.tas_mps << "\n"
      << "cas_mps=" << d.indicated_airspeed_mps << "\n"
      << "climb_mps=" << t.climb_mps << "\n"
      << "alpha_deg=" << t.angles.alpha_rad * deg << "\n"
      << "beta_deg=" << t.angles.beta_rad * deg << "\n"
      << "pitch_deg=" << t.attitude.pitch_rad * deg << "\n"
      << "roll_deg=" << t.attitude.roll_rad * deg << "\n"
      << "throttle=" << t.controls.throttle << "\n"
      << "pitch_input=" << t.controls.pitch << "\n"
      << "roll_input=" << t.controls.roll << "\n"
      << "yaw_input=" << t.controls.yaw << "\n"
      << "elevator_deg=" << t.deflections.elevator_rad * deg << "\n"
      << "aileron_deg=" << t.deflections.aileron_rad() * deg << "\n"
      << "rudder_deg=" << t.deflections.rudder_rad * deg << "\n"
      << "flaps_deg=" << t.deflections.flap_rad * deg << "\n"
      << "engine_rpm=" << d.engine_rpm << "\n"
      << "engine_power_w=" << d.engine_power_W << "\n"
      << "fuel_flow_kgps=" << d.fuel_flow_kg_s << "\n"
      << "load_factor=" << d.load_factor << "\n";
  if (t.readings.rotor_rpm > 0.0)
    out << "collective=" << t.controls.collective << "\n"
        << "cyclic_long=" << t.controls.pitch << "\n"
        << "cyclic_lat=" << t.controls.roll << "\n"
        << "pedal=" << t.controls.yaw << "\n"
        << "rotor_rpm=" << t.readings.rotor_rpm << "\n"
        << "main_rotor_power_w=" << t.readings.main_rotor_power_W << "\n"
        << "tail_rotor_power_w=" << t.readings.tail_rotor_power_W << "\n";
  if (!t.converged) out << "failure=" << t.failure << "\n";
}

}  // namespace

int cmd_trim(const std::vector<std::string_view>& args, std::ostream& out) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) return out << kTrimUsage, 0;
  const TrimRequest q = parse_trim(args);
  auto vehicle = fdm::load_vehicle(aircraft_file(q.aircraft));
  const fdm::Vehicle v = q.mass_kg ? vehicle->with_total_mass(*q.mass_kg) : *vehicle;
  fdm::Environment env;
  env.atmosphere = fdm::Atmosphere(q.delta_isa_K);
  // No ground: steady flight is about the air, and the handbook's sea-level figures are for
  // flight clear of the ground (the gear would otherwise stand on a runway at altitude 0).
  env.terrain = nullptr;

  fdm::TrimTarget target;
  target.position = {q.latitude_deg * fdm::units::deg_rad, q.longitude_deg * fdm::units::deg_rad, q.altitude_m};
  target.heading_rad = q.heading_deg * fdm::units::deg_rad;
  target.turn_rate_rps = q.turn_rate_dps * fdm::units::deg_rad;
  target.climb_mps = q.climb_mps;
  target.throttle = q.throttle;
  target.tas_mps = q.tas_mps;
  if (q.cas_mps)
    target.tas_mps = fdm::true_airspeed_from_calibrated_mps(*q.cas_mps, env.atmosphere.at_geometric(q.altitude_m));
  target.controls.flaps = flap_input(v, q.flaps_deg);
  target.track_rad = q.track_deg * fdm::units::deg_rad;
  target.controls.collective = q.collective;
  target.controls.mixture =
      q.mixture.value_or(v.best_power_mixture(env.atmosphere.at_geometric(q.altitude_m).density_kg_m3));

  const fdm::TrimResult t = fdm::trim(v, env, target);
  print_result(t, v, env, out);
  return t.converged ? 0 : 1;
}

}  // namespace flightsim
