#pragma once
// Between a recording and the simulation it came from: the header of a scenario's flight, and
// the simulation a header describes (for re-simulation, replay and exports).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "fdm/record/format.h"
#include "fdm/rt/runtime.h"
#include "fdm/scenario.h"

namespace fdm::record {

struct FileChecksum {
  std::uint32_t crc32 = 0;
  std::uint64_t bytes = 0;
};
/// nullopt if the file cannot be read.
std::optional<FileChecksum> checksum_file(const std::filesystem::path& file);

/// The header of a flight of scenario `sc` (read from `scenario_file`) by `vehicle`.
RecordingHeader header_for(const Scenario& sc, const std::filesystem::path& scenario_file, const Vehicle& vehicle,
                           const rt::RuntimeConfig& config = {});

/// Whether the header's vehicle file is there and unchanged since the recording.
enum class VehicleFileStatus { Matches, Changed, Missing };
VehicleFileStatus check_vehicle_file(const RecordingHeader& h);
VehicleFileStatus check_file(const std::filesystem::path& file, const FileChecksum& recorded);
const char* to_string(VehicleFileStatus s);

/// The aircraft folder of a recording: the folder of its header's vehicle file, which is what
/// the scene draws (scene::Scene::set_aircraft). The recorder wrote the path as the scenario
/// reader gave it, relative to the folder the recording was made in when relative: it is looked
/// for from the current folder, then from the folder of `recording_file`. nullopt when the vehicle
/// file is in neither.
std::optional<std::filesystem::path> aircraft_folder(const RecordingHeader& h, const std::filesystem::path& recording_file);

/// The header with its vehicle and scenario files found as aircraft_folder finds the vehicle file
/// (as written; then from the folder of `recording_file` when relative), so that a recording
/// opened from another folder replays. A file found in neither place keeps its recorded path
/// (loading it then names that path).
RecordingHeader located(RecordingHeader h, const std::filesystem::path& recording_file);

/// The environment and the simulation, at its initial conditions, that the header describes.
/// The terrain comes from the header's scenario file (FileError if it cannot be read), flat
/// without one.
/// `options` decode the scenario's elevation file where the FDM cannot (a 16-bit PNG).
Environment environment_of(const RecordingHeader& h, const ScenarioOptions& options = {});
Simulation simulation_of(const RecordingHeader& h, std::shared_ptr<const Vehicle> vehicle);
/// Loads the header's vehicle file (FileError if it cannot be read) and builds the simulation.
Simulation load_simulation(const RecordingHeader& h, const ScenarioOptions& options = {});

}  // namespace fdm::record
