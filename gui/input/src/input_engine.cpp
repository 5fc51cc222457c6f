#include "flightsim/input/input_engine.h"

namespace flightsim::input {

std::vector<DeviceChange> InputEngine::poll() {
  std::vector<DeviceChange> changes = sdl_.poll();
  for (const DeviceChange& c : changes) {
    if (c.kind == DeviceChange::Kind::Added) mixer_.connect(c.id, mappings_.mapping_for(c.info));
    else mixer_.disconnect(c.id);
  }
  for (const OpenDevice& d : sdl_.devices()) mixer_.update(d.id, d.state);
  return changes;
}

void InputEngine::apply_mapping(const std::string& guid) {
  for (const OpenDevice& d : sdl_.devices())
    if (d.info.guid == guid) {
      mixer_.remap(mappings_.mapping_for(d.info));
      return;
    }
}

void InputEngine::set_mapping(const DeviceMapping& m) {
  mappings_.set(m);
  apply_mapping(m.guid);
}

void InputEngine::reset_mapping(const std::string& guid) {
  mappings_.reset(guid);
  apply_mapping(guid);
}

std::vector<DeviceView> InputEngine::devices() const {
  std::vector<DeviceView> out;
  for (const OpenDevice& d : sdl_.devices()) {
    const DeviceMapping* m = mixer_.mapping(d.id);
    const DeviceMapping* saved = mappings_.find(d.info.guid);
    out.push_back({d.id, d.info, d.state, m ? *m : DeviceMapping{}, saved && saved->kind == d.info.kind});
  }
  return out;
}

}  // namespace flightsim::input
