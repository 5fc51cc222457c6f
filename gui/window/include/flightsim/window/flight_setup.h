#pragma once
// A flight as the new-flight dialog sets it up: aircraft, where it starts (on a runway of the
// default airfield, or in the air on the extended centre line at an altitude and airspeed),
// loading, date and time. It becomes an ordinary scenario file, so a window flight is read,
// trimmed, recorded and re-simulated exactly like `flightsim run` (docs/window.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fdm/heightfield_terrain.h"
#include "fdm/loading.h"

namespace flightsim::window {

struct FlightSetup {
  enum class Start { Runway, Air };
  std::string aircraft = "c172";    // a folder of data/aircraft
  Start start = Start::Runway;
  std::string runway = "27";        // the runway end (default airfield: 09 or 27)
  double distance_m = 10.0;         // Runway: past the threshold; Air: out on final, before it
  double height_m = 300.0;          // Air: above the field
  double airspeed_cas_mps = 45.0;   // Air: calibrated airspeed, in level flight
  fdm::Loading loading;             // seats, baggage and fuel by name; what it leaves out keeps the file's
  std::optional<double> total_mass_kg;  // then brought to this total (a test weight at the CG)
  int day_of_year = 172;            // the scene's sun
  double local_time_h = 12.0;
  double step_s = 0.002;            // the FDM's fixed step (500 Hz)
};

/// The setup of an in-flight start on final for `runway` (5 km out, 1000 ft up, 90 KCAS).
FlightSetup final_approach(std::string aircraft, std::string runway);

/// The scenario file text of a setup: `vehicle_file` is absolute; the airfield gives the runway.
std::string scenario_xml(const FlightSetup& s, const std::filesystem::path& vehicle_file,
                         const fdm::HeightfieldTerrain& airfield);
/// Writes the scenario into `dir` under a name made of its contents' checksum (a recording names
/// its scenario file by path and checksum, so a file once written never changes) and returns it.
/// Throws fdm::FileError if it cannot be written.
std::filesystem::path write_scenario(const FlightSetup& s, const std::filesystem::path& data_dir,
                                     const fdm::HeightfieldTerrain& airfield, const std::filesystem::path& dir);

/// The aircraft a pilot can fly: folders of `data_dir`/aircraft with an aircraft.xml and a
/// panel.xml, sorted.
std::vector<std::string> flyable_aircraft(const std::filesystem::path& data_dir);
std::filesystem::path vehicle_file(const std::filesystem::path& data_dir, const std::string& aircraft);

}  // namespace flightsim::window
