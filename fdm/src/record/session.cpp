#include "fdm/record/session.h"

#include <chrono>
#include <fstream>
#include <iterator>
#include <vector>

#include "fdm/record/crc32.h"
#include "fdm/vehicle_reader.h"

namespace fdm::record {

std::optional<FileChecksum> checksum_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return std::nullopt;
  return FileChecksum{crc32(bytes), bytes.size()};
}

namespace {
std::string absolute_path(const std::filesystem::path& p) {
  std::error_code ec;
  const std::filesystem::path a = p.empty() ? p : std::filesystem::absolute(p, ec);
  return (ec ? p : a.lexically_normal()).string();
}
}  // namespace

RecordingHeader header_for(const Scenario& sc, const std::filesystem::path& scenario_file, const Vehicle& vehicle,
                           const rt::RuntimeConfig& config) {
  RecordingHeader h;
  h.aircraft = vehicle.name();
  // Absolute, so that the recording replays from any folder on this machine (located() also
  // looks beside the recording, for one moved with its aircraft and scenario files).
  h.vehicle_file = absolute_path(sc.vehicle_file);
  if (const auto sum = checksum_file(sc.vehicle_file)) {
    h.vehicle_crc32 = sum->crc32;
    h.vehicle_bytes = sum->bytes;
  }
  h.scenario = sc.name;
  h.scenario_file = absolute_path(scenario_file);
  if (const auto sum = checksum_file(scenario_file)) {
    h.scenario_crc32 = sum->crc32;
    h.scenario_bytes = sum->bytes;
  }
  h.earth = sc.earth;
  h.isa_offset_K = sc.isa_offset_K;
  h.wind = sc.wind_layers;
  h.initial = rt::to_plain(sc.initial);
  h.step_s = sc.step_s;
  h.frame_s = config.frame_s > 0.0 ? config.frame_s : sc.step_s;
  h.output_interval_s = sc.output_interval_s;
  h.limits = {config.max_speed_mps, config.max_rate_rps};
  h.start_unix_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch()).count();
  return h;
}

VehicleFileStatus check_file(const std::filesystem::path& file, const FileChecksum& recorded) {
  const auto sum = checksum_file(file);
  if (!sum) return VehicleFileStatus::Missing;
  return sum->crc32 == recorded.crc32 && sum->bytes == recorded.bytes ? VehicleFileStatus::Matches
                                                                       : VehicleFileStatus::Changed;
}

VehicleFileStatus check_vehicle_file(const RecordingHeader& h) {
  return check_file(h.vehicle_file, {h.vehicle_crc32, h.vehicle_bytes});
}

const char* to_string(VehicleFileStatus s) {
  switch (s) {
    case VehicleFileStatus::Matches: return "unchanged";
    case VehicleFileStatus::Changed: return "CHANGED since the recording";
    case VehicleFileStatus::Missing: return "MISSING";
  }
  return "?";
}

namespace {
// A path the recorder wrote, as written, else (when relative) from the recording's folder.
std::optional<std::filesystem::path> find_recorded(const std::filesystem::path& recorded,
                                                   const std::filesystem::path& recording_file) {
  if (recorded.empty()) return std::nullopt;
  std::vector<std::filesystem::path> candidates{recorded};
  if (recorded.is_relative()) candidates.push_back(recording_file.parent_path() / recorded);
  for (const auto& c : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(c, ec)) return c;
  }
  return std::nullopt;
}
}  // namespace

std::optional<std::filesystem::path> aircraft_folder(const RecordingHeader& h, const std::filesystem::path& recording_file) {
  const auto vehicle = find_recorded(h.vehicle_file, recording_file);
  if (!vehicle) return std::nullopt;
  return vehicle->parent_path().empty() ? "." : vehicle->parent_path().lexically_normal();
}

RecordingHeader located(RecordingHeader h, const std::filesystem::path& recording_file) {
  if (const auto v = find_recorded(h.vehicle_file, recording_file)) h.vehicle_file = v->string();
  if (const auto s = find_recorded(h.scenario_file, recording_file)) h.scenario_file = s->string();
  return h;
}

namespace {
// The terrain (a heightfield) is the scenario file's; the rest is in the header.
Environment environment_of(const RecordingHeader& h, Scenario sc) {
  sc.earth = h.earth;
  sc.isa_offset_K = h.isa_offset_K;
  sc.wind_layers = h.wind;
  return sc.environment();
}
}  // namespace

Environment environment_of(const RecordingHeader& h, const ScenarioOptions& options) {
  return environment_of(h, h.scenario_file.empty() ? Scenario{} : load_scenario(h.scenario_file, options));
}

Simulation simulation_of(const RecordingHeader& h, std::shared_ptr<const Vehicle> vehicle) {
  return Simulation(std::move(vehicle), environment_of(h), rt::from_plain(h.initial), h.step_s);
}

// With a scenario file (checked by CRC), the vehicle is loaded as the scenario loads it (its
// <loading>); the initial conditions, trimmed shaft speeds included, are the header's.
Simulation load_simulation(const RecordingHeader& h, const ScenarioOptions& options) {
  if (h.scenario_file.empty()) return simulation_of(h, load_vehicle(h.vehicle_file));
  const Scenario sc = load_scenario(h.scenario_file, options);  // read once: its loading and its terrain
  return Simulation(load_scenario_vehicle(sc), environment_of(h, sc), rt::from_plain(h.initial), h.step_s);
}

}  // namespace fdm::record
