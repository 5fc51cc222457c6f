#pragma once
// The recording commands of `flightsim`: verify, info, export, and the recorded run behind
// `flightsim run SCENARIO --record FILE`. Each returns the process exit code: 0 success, 1 an
// error or a mismatch (verify), 2 a usage error.
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

#include "fdm/rt/snapshot.h"
#include "fdm/scenario.h"
#include "fdm/simulation.h"

namespace flightsim {

/// Lines for the usage text of `flightsim --help`.
extern const char* const kRecordUsage;

/// `verify FILE`: re-simulates the recording and reports the first divergence.
int verify_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
/// `info FILE`: aircraft, duration, size, events, checksum status.
int info_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
/// `export FILE --format csv|acmi|kml -o OUT [--interval S]`.
int export_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// Dispatch: the exit code of `cmd` if it is one of verify, info, export; nullopt otherwise.
std::optional<int> record_command(std::string_view cmd, std::span<const std::string_view> args, std::ostream& out,
                                  std::ostream& err);

/// What a recorded run leaves: the final simulation, and how the recording went.
struct RecordedRun {
  fdm::Simulation sim;
  bool recorded = false;          // false: it stopped on an error (said on `err`), the flight went on
  std::uint64_t bytes = 0;
  fdm::rt::Telemetry telemetry;   // of the FDM thread (realtime runs)
};

/// Runs scenario `sc` (read from `scenario_file`) as `flightsim run` does, offline or paced on the
/// FDM thread, recording every step to `record_file`; calls `samples` at t = 0 and at every
/// output interval. Throws what the run throws (a fault of the FDM: std::runtime_error).
RecordedRun run_recorded(const fdm::Scenario& sc, const std::filesystem::path& scenario_file,
                         std::shared_ptr<const fdm::Vehicle> vehicle, const std::filesystem::path& record_file,
                         bool realtime, const fdm::SampleSink& samples, std::ostream& out, std::ostream& err);

}  // namespace flightsim
