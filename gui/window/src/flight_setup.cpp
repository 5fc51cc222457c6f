#include "flightsim/window/flight_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <system_error>

#include "fdm/file_error.h"
#include "fdm/ground_start.h"
#include "fdm/record/crc32.h"

namespace flightsim::window {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string start_xml(const FlightSetup& s, const fdm::HeightfieldTerrain& airfield) {
  std::ostringstream x;
  if (s.start == FlightSetup::Start::Runway) {
    x << "  <ground_start>\n    <runway end=\"" << s.runway << "\"/>\n"
      << "    <distance_from_threshold unit=\"m\">" << number(s.distance_m) << "</distance_from_threshold>\n"
      << "  </ground_start>\n";
    return x.str();
  }
  // On the extended centre line, `distance_m` before the threshold, flying towards it.
  const auto p = fdm::runway_position(airfield, s.runway, -s.distance_m);
  if (!p) throw std::invalid_argument("no runway end '" + s.runway + "' at the default airfield");
  const double field_m = airfield.parameters().airfield.reference.height_m;
  x << "  <trimmed_start>\n"
    << "    <latitude unit=\"deg\">" << number(p->position.latitude_rad * kDeg) << "</latitude>\n"
    << "    <longitude unit=\"deg\">" << number(p->position.longitude_rad * kDeg) << "</longitude>\n"
    << "    <altitude unit=\"m\">" << number(field_m + s.height_m) << "</altitude>\n"
    << "    <heading unit=\"deg\">" << number(std::fmod(p->heading_rad * kDeg + 360.0, 360.0)) << "</heading>\n"
    << "    <calibrated_airspeed unit=\"m/s\">" << number(s.airspeed_cas_mps) << "</calibrated_airspeed>\n"
    << "    <climb_rate unit=\"m/s\">0</climb_rate>\n"
    << "  </trimmed_start>\n";
  return x.str();
}

// The <loading> element: stations and fuel by name (the scenario reader checks them against the
// aircraft's limits), then the total mass; nothing when the file's own loading is kept.
std::string loading_xml(const FlightSetup& s) {
  const fdm::Loading& l = s.loading;
  if (l.station_mass_kg.empty() && l.fuel_mass_kg.empty() && !s.total_mass_kg) return {};
  std::ostringstream x;
  x << "  <loading>\n";
  for (const auto& [name, kg] : l.station_mass_kg)
    x << "    <station name=\"" << name << "\" unit=\"kg\">" << number(kg) << "</station>\n";
  for (const auto& [tank, kg] : l.fuel_mass_kg)
    x << "    <fuel tank=\"" << tank << "\" unit=\"kg\">" << number(kg) << "</fuel>\n";
  if (s.total_mass_kg) x << "    <total_mass unit=\"kg\">" << number(*s.total_mass_kg) << "</total_mass>\n";
  x << "  </loading>\n";
  return x.str();
}

}  // namespace

FlightSetup final_approach(std::string aircraft, std::string runway) {
  FlightSetup s;
  s.aircraft = std::move(aircraft);
  s.runway = std::move(runway);
  s.start = FlightSetup::Start::Air;
  s.distance_m = 5000.0;
  s.height_m = 1000.0 * 0.3048;
  s.airspeed_cas_mps = 90.0 * 0.514444;
  return s;
}

std::string scenario_xml(const FlightSetup& s, const std::filesystem::path& vehicle, const fdm::HeightfieldTerrain& airfield) {
  std::ostringstream x;
  const char* where = s.start == FlightSetup::Start::Runway ? "on runway " : "on final for runway ";
  x << "<?xml version=\"1.0\"?>\n<!-- Written by the flightsim window's new-flight dialog. -->\n"
    << "<scenario name=\"" << s.aircraft << ' ' << where << s.runway << "\">\n"
    << "  <vehicle file=\"" << vehicle.string() << "\"/>\n"
    << "  <earth model=\"wgs84_rotating\"/>\n"
    << "  <environment>\n    <terrain model=\"default_airfield\"/>\n  </environment>\n"
    << start_xml(s, airfield);
  x << loading_xml(s);
  x << "  <run>\n    <duration unit=\"s\">86400</duration>\n"
    << "    <step unit=\"s\">" << number(s.step_s) << "</step>\n"
    << "    <output_interval unit=\"s\">" << number(s.step_s * 50) << "</output_interval>\n"
    << "  </run>\n</scenario>\n";
  return x.str();
}

std::filesystem::path vehicle_file(const std::filesystem::path& data_dir, const std::string& aircraft) {
  return std::filesystem::absolute(data_dir / "aircraft" / aircraft / "aircraft.xml");
}

std::filesystem::path write_scenario(const FlightSetup& s, const std::filesystem::path& data_dir,
                                     const fdm::HeightfieldTerrain& airfield, const std::filesystem::path& dir) {
  const std::string text = scenario_xml(s, vehicle_file(data_dir, s.aircraft), airfield);
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
  char name[40];
  std::snprintf(name, sizeof name, "flight-%08x.xml", fdm::record::crc32({bytes, text.size()}));
  const std::filesystem::path file = dir / name;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw fdm::FileError(file, 0, "scenario", "a writable file", "an error writing it");
  return file;
}

std::vector<std::string> flyable_aircraft(const std::filesystem::path& data_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(data_dir / "aircraft", ec))
    if (std::filesystem::exists(e.path() / "aircraft.xml") && std::filesystem::exists(e.path() / "panel.xml"))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace flightsim::window
