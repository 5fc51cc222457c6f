#pragma once
// One input cycle without a thread: poll the SDL devices, tell the mixer about devices that came
// and went (with their mapping: the saved one or the default), feed it the readings, and step it.
// InputThread runs this at a fixed rate; tests and the CLI can run it directly.
#include <string>
#include <vector>

#include "flightsim/input/control_mixer.h"
#include "flightsim/input/mapping_file.h"
#include "flightsim/input/sdl_devices.h"

namespace flightsim::input {

/// What a dialog shows of one device.
struct DeviceView {
  DeviceId id = -1;
  DeviceInfo info;
  DeviceState state;
  DeviceMapping mapping;  // the one in use
  bool saved = false;     // true if it comes from the mapping file, false for the defaults
};

class InputEngine {
 public:
  explicit InputEngine(MappingSet mappings = {}, DigitalRates rates = {}, LeverKeys levers = LeverKeys::Throttle)
      : mappings_(std::move(mappings)), mixer_(rates, levers) {}

  /// Reads the devices (hot-plug included) and hands their states to the mixer.
  std::vector<DeviceChange> poll();
  /// One fixed step of the mixer.
  void step(double dt_s) { mixer_.step(dt_s); }

  ControlMixer& mixer() { return mixer_; }
  const ControlMixer& mixer() const { return mixer_; }
  const fdm::Controls& controls() const { return mixer_.controls(); }

  /// Uses this mapping for its GUID from now on (saved with the others by save()).
  void set_mapping(const DeviceMapping& m);
  /// Back to the default mapping for this GUID.
  void reset_mapping(const std::string& guid);
  const MappingSet& mappings() const { return mappings_; }

  std::vector<DeviceView> devices() const;

 private:
  void apply_mapping(const std::string& guid);

  SdlDevices sdl_;
  MappingSet mappings_;
  ControlMixer mixer_;
};

}  // namespace flightsim::input
