#include "fdm/scenario.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "fdm/file_error.h"
#include "fdm/ground_start.h"
#include "fdm/instruments.h"
#include "fdm/piston_engine.h"
#include "fdm/trim.h"
#include "fdm/vehicle_reader.h"
#include "scenario_events_reader.h"
#include "xml_document.h"

namespace fdm {
namespace {

// Ratio of two durations that must be a whole number: within 1e-9 of an integer.
std::optional<std::uint64_t> whole_ratio(double num, double den) {
  const double r = num / den;
  const double n = std::round(r);
  if (!(n >= 1.0) || std::abs(r - n) > 1e-9 * n || n > 1e15) return std::nullopt;
  return static_cast<std::uint64_t>(n);
}

// An attribute holding a number and its unit, e.g. size="32 km" (the unit is required).
double attribute_quantity(const XmlDocument& doc, const XmlElement& e, const char* name, Quantity q) {
  const std::string text = doc.attribute(e, name);
  const std::string expected = std::string(name) + "=\"NUMBER UNIT\" (a " + quantity_name(q) + " with its unit)";
  const std::string found = std::string(name) + "=\"" + text + "\"";
  double v = 0.0;
  const char* begin = text.data() + std::min(text.find_first_not_of(' '), text.size());
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
  std::string unit(end, text.data() + text.size());
  unit.erase(0, std::min(unit.find_first_not_of(' '), unit.size()));
  unit.erase(unit.find_last_not_of(' ') + 1);
  const auto conv = ec == std::errc() && std::isfinite(v) && !unit.empty() ? find_unit(q, unit) : std::nullopt;
  if (!conv) doc.fail(e, expected, found);
  const double si = conv->to_si(v);
  if (!std::isfinite(si)) doc.fail(e, expected, found + ", which overflows in SI units");
  return si;
}

// The samples of an elevation file: .r16 read here, any other format by the program's decoder.
ElevationImage read_elevation_image(const XmlDocument& doc, const XmlElement& e, const std::filesystem::path& file,
                                    const ScenarioOptions& options) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".r16" && !options.decode_elevation_image)
    doc.fail(e, "an elevation file this program can read (.r16; a .png needs a program built with image support)",
             file.string() + ": this program was built without image support");
  try {
    return ext == ".r16" ? read_r16(file) : options.decode_elevation_image(file);
  } catch (const std::runtime_error& err) {
    doc.fail(e, "a readable elevation file", err.what());
  }
}

// <elevation file=".." size="32 km" min="300 m" max="1800 m"/>: a square 16-bit grid over a
// square centred on the airfield, sample v at min + v / 65535 (max - min).
std::shared_ptr<const ElevationGrid> read_elevation(const XmlDocument& doc, const XmlElement& e,
                                                    const ScenarioOptions& options) {
  const std::filesystem::path given = doc.attribute(e, "file");
  const std::filesystem::path file = given.is_absolute() ? given : doc.path().parent_path() / given;
  const double size = attribute_quantity(doc, e, "size", Quantity::Length);
  const double lo = attribute_quantity(doc, e, "min", Quantity::Length);
  const double hi = attribute_quantity(doc, e, "max", Quantity::Length);
  if (!(size >= 1000.0 && size <= 1.0e6)) doc.fail(e, "a size from 1 km to 1000 km", format_number(size) + " m");
  if (!(std::abs(lo) <= 1.0e4 && std::abs(hi) <= 1.0e4))
    doc.fail(e, "min and max within +-10 km", format_number(lo) + " m and " + format_number(hi) + " m");
  if (lo > hi) doc.fail(e, "min at or below max", "min " + format_number(lo) + " m > max " + format_number(hi) + " m");
  const ElevationImage img = read_elevation_image(doc, e, file, options);
  if (img.width != img.height || img.width < 2 || img.width > kMaxElevationSide ||
      img.samples.size() != static_cast<std::size_t>(img.width) * img.height)
    doc.fail(e, "a square elevation image of 2 x 2 to " + std::to_string(kMaxElevationSide) + " a side",
             file.string() + ": " + std::to_string(img.width) + " x " + std::to_string(img.height));
  return std::make_shared<const ElevationGrid>(ElevationGrid::from_image(img, size, lo, hi));
}

// <terrain model="flat" elevation="..."/> or <terrain model="default_airfield"> with an optional
// <elevation>.
void read_terrain(const XmlDocument& doc, const XmlElement& t, Scenario& s, const ScenarioOptions& options) {
  const std::string model = doc.attribute(t, "model");
  if (model == "default_airfield") {
    doc.allow_only(t, {"elevation"});
    const XmlElement* e = doc.optional_child(t, "elevation");
    s.heightfield = std::make_shared<const HeightfieldTerrain>(
        e ? default_heightfield_on(read_elevation(doc, *e, options)) : default_heightfield());
    s.terrain = s.heightfield;
  } else if (model == "flat") {
    doc.allow_only(t, {"elevation"});
    const double h = doc.optional_child_number(t, "elevation", Quantity::Length).value_or(0.0);
    if (!(std::abs(h) < 1.0e4)) doc.fail(t, "an elevation within +-10 km", format_number(h) + " m");
    s.terrain = std::make_shared<const FlatTerrain>(h);
  } else {
    doc.fail(t, "model=\"flat\" or model=\"default_airfield\"", "model=\"" + model + "\"");
  }
}

void read_environment(const XmlDocument& doc, const XmlElement& e, Scenario& s, const ScenarioOptions& options) {
  doc.allow_only(e, {"isa_offset", "wind", "terrain"});
  if (const XmlElement* t = doc.optional_child(e, "terrain")) read_terrain(doc, *t, s, options);
  s.isa_offset_K = doc.optional_child_number(e, "isa_offset", Quantity::TemperatureDifference).value_or(0.0);
  if (std::abs(s.isa_offset_K) > 100.0)
    doc.fail(doc.child(e, "isa_offset"), "an ISA offset within +-100 K", format_number(s.isa_offset_K) + " K");
  if (const XmlElement* w = doc.optional_child(e, "wind")) {
    doc.allow_only(*w, {"layer"});
    for (const XmlElement* l : doc.children(*w, "layer")) {
      doc.allow_only(*l, {"altitude", "velocity_ned"});
      const double h = doc.child_number(*l, "altitude", Quantity::Length);
      if (!s.wind_layers.empty() && !(h > s.wind_layers.back().altitude_m))
        doc.fail(*l, "a layer above the previous one", "altitude " + format_number(h) + " m");
      s.wind_layers.push_back({h, doc.vector3(doc.child(*l, "velocity_ned"), Quantity::Velocity)});
    }
    if (s.wind_layers.empty()) doc.fail(*w, "at least one <layer>", "none");
  }
}

void read_initial_state(const XmlDocument& doc, const XmlElement& e, InitialConditions& ic) {
  doc.allow_only(e, {"latitude", "longitude", "altitude", "velocity_ned", "airspeed", "alpha", "beta", "attitude",
                     "body_rates"});
  constexpr double half_pi = 1.5707963267948966;
  ic.position.latitude_rad = doc.child_number(e, "latitude", Quantity::Angle);
  if (std::abs(ic.position.latitude_rad) > half_pi)
    doc.fail(doc.child(e, "latitude"), "a latitude within +-90 deg", format_number(ic.position.latitude_rad) + " rad");
  ic.position.longitude_rad = doc.child_number(e, "longitude", Quantity::Angle);
  ic.position.height_m = doc.child_number(e, "altitude", Quantity::Length);
  if (ic.position.height_m < -1.0e4 || ic.position.height_m > 1.0e6)
    doc.fail(doc.child(e, "altitude"), "an altitude between -10 km and 1000 km", format_number(ic.position.height_m) + " m");

  const XmlElement* ned = doc.optional_child(e, "velocity_ned");
  const XmlElement* tas = doc.optional_child(e, "airspeed");
  if ((ned != nullptr) == (tas != nullptr))
    doc.fail(e, "exactly one of <velocity_ned> and <airspeed>", ned ? "both" : "neither");
  if (ned) {
    ic.vel_ned_mps = doc.vector3(*ned, Quantity::Velocity);
    if (doc.optional_child(e, "alpha") || doc.optional_child(e, "beta"))
      doc.fail(e, "<alpha> and <beta> only with <airspeed>", "them with <velocity_ned>");
  } else {
    ic.airspeed_mps = doc.number(*tas, Quantity::Velocity);
    if (*ic.airspeed_mps < 0.0) doc.fail(*tas, "a non-negative airspeed", "a negative one");
    ic.airspeed_angles.alpha_rad = doc.optional_child_number(e, "alpha", Quantity::Angle).value_or(0.0);
    ic.airspeed_angles.beta_rad = doc.optional_child_number(e, "beta", Quantity::Angle).value_or(0.0);
  }

  const XmlElement& att = doc.child(e, "attitude");
  doc.allow_only(att, {"roll", "pitch", "heading"});
  ic.attitude.roll_rad = doc.child_number(att, "roll", Quantity::Angle);
  ic.attitude.pitch_rad = doc.child_number(att, "pitch", Quantity::Angle);
  ic.attitude.heading_rad = doc.child_number(att, "heading", Quantity::Angle);
  if (std::abs(ic.attitude.pitch_rad) > half_pi)
    doc.fail(doc.child(att, "pitch"), "a pitch angle within +-90 deg", format_number(ic.attitude.pitch_rad) + " rad");
  ic.omega_body_rps = doc.vector3(doc.child(e, "body_rates"), Quantity::AngularRate);
}

// <trimmed_start>: where, and two of airspeed, climb and throttle (trim.h); the state and
// controls are solved when the scenario is read, with the scenario's vehicle and air.
TrimTarget read_trim_target(const XmlDocument& doc, const XmlElement& e, const Environment& env, const Vehicle& v) {
  doc.allow_only(e, {"latitude", "longitude", "altitude", "heading", "airspeed", "calibrated_airspeed", "climb_rate",
                     "throttle", "turn_rate", "flaps", "mixture", "collective"});
  TrimTarget t;
  t.position.latitude_rad = doc.child_number(e, "latitude", Quantity::Angle);
  t.position.longitude_rad = doc.child_number(e, "longitude", Quantity::Angle);
  t.position.height_m = doc.child_number(e, "altitude", Quantity::Length);
  t.heading_rad = doc.optional_child_number(e, "heading", Quantity::Angle).value_or(0.0);
  const AtmosphereState air = env.atmosphere.at_geometric(t.position.height_m);
  t.tas_mps = doc.optional_child_number(e, "airspeed", Quantity::Velocity);
  if (const auto cas = doc.optional_child_number(e, "calibrated_airspeed", Quantity::Velocity)) {
    if (t.tas_mps) doc.fail(e, "one of <airspeed> and <calibrated_airspeed>", "both");
    t.tas_mps = true_airspeed_from_calibrated_mps(*cas, air);
  }
  t.climb_mps = doc.optional_child_number(e, "climb_rate", Quantity::Velocity);
  t.throttle = doc.optional_child_number(e, "throttle", Quantity::Dimensionless);
  if (t.tas_mps.has_value() + t.climb_mps.has_value() + t.throttle.has_value() != 2)
    doc.fail(e, "exactly two of an airspeed, <climb_rate> and <throttle>", "another number of them");
  if (t.throttle && !(*t.throttle >= 0.0 && *t.throttle <= 1.0))
    doc.fail(doc.child(e, "throttle"), "a throttle from 0 to 1", format_number(*t.throttle));
  t.turn_rate_rps = doc.optional_child_number(e, "turn_rate", Quantity::AngularRate).value_or(0.0);
  t.controls.flaps = doc.optional_child_number(e, "flaps", Quantity::Dimensionless).value_or(0.0);
  if (!(t.controls.flaps >= 0.0 && t.controls.flaps <= 1.0))
    doc.fail(doc.child(e, "flaps"), "a flap setting from 0 (up) to 1 (full)", format_number(t.controls.flaps));
  t.controls.mixture = doc.optional_child_number(e, "mixture", Quantity::Dimensionless)
                           .value_or(v.best_power_mixture(air.density_kg_m3));
  if (!(t.controls.mixture >= 0.0 && t.controls.mixture <= 1.0))
    doc.fail(doc.child(e, "mixture"), "a mixture from 0 (cut-off) to 1 (full rich)", format_number(t.controls.mixture));
  // A rotorcraft in steady autorotation (<throttle>0</throttle>) is trimmed at this collective.
  t.controls.collective = doc.optional_child_number(e, "collective", Quantity::Dimensionless).value_or(0.0);
  if (!(t.controls.collective >= 0.0 && t.controls.collective <= 1.0))
    doc.fail(doc.child(e, "collective"), "a collective from 0 (down) to 1 (up)", format_number(t.controls.collective));
  return t;
}

void solve_trimmed_start(const XmlDocument& doc, const XmlElement& e, const Vehicle& vehicle, Scenario& s) {
  const Environment env = s.environment();
  const TrimTarget target = read_trim_target(doc, e, env, vehicle);
  const TrimResult r = trim(vehicle, env, target);
  if (!r.converged) doc.fail(e, "a steady flight that " + vehicle.name() + " can fly", r.failure);
  s.initial = r.initial;
  s.controls = r.controls;
}

// <ground_start>: at rest on the gear, at a latitude, longitude and heading or on a runway of
// the default airfield, with the parking brake set.
void solve_ground_start(const XmlDocument& doc, const XmlElement& e, std::shared_ptr<const Vehicle> vehicle,
                        Scenario& s) {
  doc.allow_only(e, {"latitude", "longitude", "heading", "runway", "distance_from_threshold"});
  GroundStart g;
  if (const XmlElement* rwy = doc.optional_child(e, "runway")) {
    if (!s.heightfield) doc.fail(*rwy, "a runway start with <terrain model=\"default_airfield\"/>", "another terrain");
    const std::string end = doc.attribute(*rwy, "end");
    const double d = doc.optional_child_number(e, "distance_from_threshold", Quantity::Length).value_or(10.0);
    const auto at = runway_position(*s.heightfield, end, d);
    if (!at) doc.fail(*rwy, "end=\"\" naming an end of the airfield's runway", "end=\"" + end + "\"");
    g = *at;
  } else {
    g.position.latitude_rad = doc.child_number(e, "latitude", Quantity::Angle);
    g.position.longitude_rad = doc.child_number(e, "longitude", Quantity::Angle);
    g.heading_rad = doc.optional_child_number(e, "heading", Quantity::Angle).value_or(0.0);
  }
  try {
    s.initial = ground_start(std::move(vehicle), s.environment(), g);
  } catch (const std::runtime_error& err) {
    if (dynamic_cast<const FileError*>(&err)) throw;
    doc.fail(e, "a place where the vehicle can stand on its gear", err.what());
  }
  s.controls.parking_brake = true;
}

void read_run(const XmlDocument& doc, const XmlElement& e, Scenario& s) {
  doc.allow_only(e, {"duration", "step", "output_interval"});
  s.duration_s = doc.child_number(e, "duration", Quantity::Time);
  s.step_s = doc.child_number(e, "step", Quantity::Time);
  s.output_interval_s = doc.child_number(e, "output_interval", Quantity::Time);
  if (!(s.step_s >= 1e-6 && s.step_s <= 1.0))
    doc.fail(doc.child(e, "step"), "an integration step between 1 us and 1 s", format_number(s.step_s) + " s");
  if (!(s.duration_s >= 0.0 && s.duration_s <= 1.0e6))
    doc.fail(doc.child(e, "duration"), "a duration between 0 and 1e6 s", format_number(s.duration_s) + " s");
  if (s.duration_s > 0.0 && !whole_ratio(s.duration_s, s.step_s))
    doc.fail(doc.child(e, "duration"), "a whole number of integration steps", format_number(s.duration_s / s.step_s) + " steps");
  if (!whole_ratio(s.output_interval_s, s.step_s))
    doc.fail(doc.child(e, "output_interval"), "a whole number (1 to 1e15) of integration steps",
             format_number(s.output_interval_s / s.step_s) + " steps");
}

// <loading>: <station name=".."> and <fuel tank=".."> masses, then an optional <total_mass>.
void read_loading(const XmlDocument& doc, const XmlElement& load, Scenario& s) {
  doc.allow_only(load, {"station", "fuel", "total_mass"});
  for (const XmlElement* e : doc.children(load, "station"))
    s.loading.station_mass_kg.emplace_back(doc.attribute(*e, "name"), doc.number(*e, Quantity::Mass));
  for (const XmlElement* e : doc.children(load, "fuel"))
    s.loading.fuel_mass_kg.emplace_back(doc.attribute(*e, "tank"), doc.number(*e, Quantity::Mass));
  if (doc.optional_child(load, "total_mass")) {
    s.total_mass_kg = doc.child_number(load, "total_mass", Quantity::Mass);
    if (!(*s.total_mass_kg > 0.0 && *s.total_mass_kg < 1e9))
      doc.fail(doc.child(load, "total_mass"), "a positive mass below 1e9 kg", format_number(*s.total_mass_kg) + " kg");
  }
}

// The scenario's vehicle, loaded once for what the file needs of it (its loading's limits, a
// trimmed or a ground start); a limit the loading breaks is reported at <loading>.
std::shared_ptr<const Vehicle> loaded_vehicle(const XmlDocument& doc, const XmlElement* load, const Scenario& s) {
  try {
    return load_scenario_vehicle(s);
  } catch (const LoadingError& e) {
    if (!load) throw;  // not reached: only a <loading> can break a limit
    doc.fail(*load, "a loading within the aircraft's limits (" + s.vehicle_file.filename().string() + ")", e.what());
  }
}

Scenario read_scenario(const XmlDocument& doc, const ScenarioOptions& options) {
  const XmlElement& root = doc.root("scenario");
  doc.allow_only(root, {"description", "vehicle", "earth", "environment", "initial_state", "trimmed_start",
                        "ground_start", "events", "loading", "run"});
  Scenario s;
  s.name = doc.attribute(root, "name");
  const std::filesystem::path vehicle = doc.attribute(doc.child(root, "vehicle"), "file");
  s.vehicle_file = vehicle.is_absolute() ? vehicle : doc.path().parent_path() / vehicle;

  const XmlElement& earth = doc.child(root, "earth");
  const std::string model = doc.attribute(earth, "model");
  const auto kind = parse_earth_kind(model);
  if (!kind)
    doc.fail(earth, "model=\"wgs84_rotating\", \"wgs84_nonrotating\", \"round_rotating\" or \"round_nonrotating\"",
             "model=\"" + model + "\"");
  s.earth = *kind;

  if (const XmlElement* env = doc.optional_child(root, "environment")) read_environment(doc, *env, s, options);
  const XmlElement* given = doc.optional_child(root, "initial_state");
  const XmlElement* trimmed = doc.optional_child(root, "trimmed_start");
  const XmlElement* ground = doc.optional_child(root, "ground_start");
  const int starts = (given != nullptr) + (trimmed != nullptr) + (ground != nullptr);
  if (starts != 1)
    doc.fail(root, "exactly one of <initial_state>, <trimmed_start> and <ground_start>", starts ? "several" : "none");
  read_run(doc, doc.child(root, "run"), s);
  const XmlElement* load = doc.optional_child(root, "loading");
  if (load) read_loading(doc, *load, s);
  if (given) read_initial_state(doc, *given, s.initial);
  const bool limits_to_check = !s.loading.station_mass_kg.empty() || !s.loading.fuel_mass_kg.empty();
  std::shared_ptr<const Vehicle> loaded;
  if (limits_to_check || trimmed || ground) loaded = loaded_vehicle(doc, load, s);
  if (trimmed) solve_trimmed_start(doc, *trimmed, *loaded, s);
  if (ground) solve_ground_start(doc, *ground, loaded, s);
  if (const XmlElement* ev = doc.optional_child(root, "events")) s.events = read_events(doc, *ev);
  return s;
}

}  // namespace

std::uint64_t Scenario::step_count() const {
  return duration_s > 0.0 ? whole_ratio(duration_s, step_s).value_or(0) : 0;
}

std::uint64_t Scenario::steps_per_output() const { return whole_ratio(output_interval_s, step_s).value_or(1); }

Environment Scenario::environment() const {
  Environment env;
  env.earth = EarthModel::make(earth);
  env.atmosphere = Atmosphere(isa_offset_K);
  env.wind = WindProfile(wind_layers);
  env.terrain = terrain;
  return env;
}

std::shared_ptr<const Vehicle> load_scenario_vehicle(const Scenario& s) {
  auto v = load_vehicle(s.vehicle_file);
  if (!s.loading.station_mass_kg.empty() || !s.loading.fuel_mass_kg.empty())
    v = std::make_shared<const Vehicle>(v->with_loading(s.loading));
  if (!s.total_mass_kg) return v;
  try {
    return std::make_shared<const Vehicle>(v->with_total_mass(*s.total_mass_kg));
  } catch (const std::invalid_argument& e) {
    throw FileError(s.vehicle_file, 0, "mass_properties",
                    "a loading (" + format_number(*s.total_mass_kg) + " kg) that leaves the mass distribution physical",
                    e.what());
  }
}

Scenario load_scenario(const std::filesystem::path& file, const ScenarioOptions& options) {
  return read_scenario(XmlDocument(file), options);
}

Scenario parse_scenario(std::string_view xml, const std::filesystem::path& name, const ScenarioOptions& options) {
  return read_scenario(XmlDocument(xml, name), options);
}

Simulation run_scenario(const Scenario& s, std::shared_ptr<const Vehicle> vehicle, const SampleSink& out) {
  Simulation sim(std::move(vehicle), s.environment(), s.initial, s.step_s);
  const std::uint64_t n = s.step_count(), every = s.steps_per_output();
  if (out) out(sample(sim));
  ScenarioPilot pilot(s.events, s.controls);
  for (std::uint64_t i = 1; i <= n; ++i) {
    sim.step(s.events.empty() ? s.controls : pilot.next(sim));
    if (out && i % every == 0) out(sample(sim));
  }
  return sim;
}

}  // namespace fdm
