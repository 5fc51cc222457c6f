#include "render/replay_state.h"

#include <memory>
#include <sstream>
#include <stdexcept>

#include "fdm/record/player.h"
#include "fdm/record/recording.h"
#include "fdm/record/session.h"

namespace flightsim::render {

ReplayFrame replay_frame_at(const std::filesystem::path& recording, double time_s, std::ostream& warnings) {
  auto rec = std::make_shared<const fdm::record::Recording>(fdm::record::open_recording(recording));
  for (const std::string& w : rec->warnings) warnings << w << "\n";
  if (rec->frame_count() == 0) throw std::out_of_range(recording.string() + ": the recording has no frames to render");
  if (time_s > rec->duration_s()) {
    std::ostringstream m;
    m << recording.string() << ": --time " << time_s << " s is past the end of the recording (" << rec->duration_s()
      << " s)";
    throw std::out_of_range(m.str());
  }
  ReplayFrame out;
  out.aircraft_dir = fdm::record::aircraft_folder(rec->header, recording);
  if (!out.aircraft_dir)
    warnings << recording.string() << ": the aircraft folder of " << rec->header.aircraft << " (vehicle file "
             << rec->header.vehicle_file << ") cannot be found: drawn as the default aircraft\n";
  fdm::Simulation sim = fdm::record::load_simulation(fdm::record::located(rec->header, recording));
  out.heightfield = std::dynamic_pointer_cast<const fdm::HeightfieldTerrain>(sim.environment().terrain);
  const fdm::record::Player player(rec, std::move(sim));
  out.snapshot = player.snapshot_at(time_s);
  return out;
}

}  // namespace flightsim::render
