#pragma once
// A scenario: which vehicle, over which Earth, in which air, from which initial state, for how
// long, with which step and output rate (docs/file-formats.md).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "fdm/environment.h"
#include "fdm/heightfield_terrain.h"
#include "fdm/scenario_pilot.h"
#include "fdm/simulation.h"
#include "fdm/trajectory.h"

namespace fdm {

struct Scenario {
  std::string name;
  std::filesystem::path vehicle_file;  // resolved against the scenario file's folder
  EarthKind earth = EarthKind::Wgs84Rotating;
  double isa_offset_K = 0.0;
  std::vector<WindProfile::Layer> wind_layers;
  /// The ground: flat at a height (default 0), or the default airfield's heightfield (generated, or
  /// on the user's elevation file), which the renderer draws (fdm/heightfield_terrain.h).
  std::shared_ptr<const Terrain> terrain = std::make_shared<const FlatTerrain>();
  std::shared_ptr<const HeightfieldTerrain> heightfield;  // the same object when it is one
  InitialConditions initial;   // given, or solved from a <trimmed_start> when the file is read
  Controls controls;           // the cockpit's settings for the run: the trim's, or the defaults
  std::vector<ScenarioEvent> events;  // what the scenario's pilot does (scenario_pilot.h)
  Loading loading;                      // <loading>: stations and fuel, within the aircraft's limits
  std::optional<double> total_mass_kg;  // <loading><total_mass>: then brought to this mass at its CG
  double duration_s = 0.0;
  double step_s = 0.0;
  double output_interval_s = 0.0;

  std::uint64_t step_count() const;       // duration / step
  std::uint64_t steps_per_output() const; // output interval / step
  Environment environment() const;
};

/// What a program that reads scenarios can add to the FDM's own readers.
struct ScenarioOptions {
  /// Decodes the elevation files (<terrain><elevation file=..>) the FDM cannot read itself, such as
  /// 16-bit PNG; empty: only `.r16` files are read.
  ElevationDecoder decode_elevation_image;
};

Scenario load_scenario(const std::filesystem::path& file, const ScenarioOptions& options = {});
/// The scenario's vehicle, loaded as the scenario says (<loading>).
std::shared_ptr<const Vehicle> load_scenario_vehicle(const Scenario& s);
Scenario parse_scenario(std::string_view xml, const std::filesystem::path& name, const ScenarioOptions& options = {});

/// Runs a scenario as fast as possible on the calling thread, calling `out` at t = 0 and then
/// every output interval. Returns the final simulation state.
using SampleSink = std::function<void(const TrajectoryPoint&)>;
Simulation run_scenario(const Scenario& s, std::shared_ptr<const Vehicle> vehicle, const SampleSink& out);

}  // namespace fdm
