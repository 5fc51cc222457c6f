#pragma once
// The state of a recorded flight at a time, as the snapshot a renderer draws: what the window's
// replay shows at that moment (fdm::record::Player, attitude by slerp between frames), and the
// aircraft to draw it as.
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>

#include "fdm/heightfield_terrain.h"
#include "fdm/rt/snapshot.h"

namespace flightsim::render {

struct ReplayFrame {
  fdm::rt::Snapshot snapshot;
  /// The recording's aircraft folder (fdm::record::aircraft_folder), for scene::Scene::set_aircraft;
  /// nullopt when it cannot be found (then the default aircraft is drawn).
  std::optional<std::filesystem::path> aircraft_dir;
  /// The ground the recording was flown over when it is a heightfield (its scenario's, a user's
  /// elevation file included), for the scene to draw; null over flat ground.
  std::shared_ptr<const fdm::HeightfieldTerrain> heightfield;
};

/// Reads the recording streamed (fdm::FileError when it cannot be read or is not a recording),
/// writes its reader's warnings (skipped chunks, a cut-off end) to `warnings`, and a line when
/// the recording's aircraft folder cannot be found, and returns the snapshot at `time_s` on its
/// timeline. Throws std::out_of_range naming the duration when `time_s` is past the end.
ReplayFrame replay_frame_at(const std::filesystem::path& recording, double time_s, std::ostream& warnings);

}  // namespace flightsim::render
