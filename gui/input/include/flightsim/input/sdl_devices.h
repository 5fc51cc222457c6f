#pragma once
// The SDL2 device layer: joysticks and game controllers, no video. Devices are tracked by SDL
// instance id (indices shift when a device goes away). Each poll() updates SDL, opens devices
// that appeared, closes those that went away and reads every open device's raw state.
// SDL's joystick events are switched off: the state is polled, so no event queue can fill up.
// One object per thread that polls; SDL's subsystems are reference-counted, so several may exist.
#include <memory>
#include <vector>

#include "flightsim/input/default_mappings.h"
#include "flightsim/input/device_state.h"

namespace flightsim::input {

struct DeviceChange {
  enum class Kind { Added, Removed } kind = Kind::Added;
  DeviceId id = -1;
  DeviceInfo info;
};

struct OpenDevice {
  DeviceId id = -1;
  DeviceInfo info;
  DeviceState state;
};

class SdlDevices {
 public:
  /// Initializes SDL's joystick and game-controller subsystems; throws std::runtime_error with
  /// SDL's message if that fails.
  SdlDevices();
  ~SdlDevices();
  SdlDevices(const SdlDevices&) = delete;
  SdlDevices& operator=(const SdlDevices&) = delete;

  /// Returns the devices that were added or removed since the last poll, in that order.
  std::vector<DeviceChange> poll();
  const std::vector<OpenDevice>& devices() const { return devices_; }

 private:
  struct Handles;
  void open(int index, std::vector<DeviceChange>& changes);
  void read(std::size_t i);

  std::vector<OpenDevice> devices_;
  std::unique_ptr<Handles> handles_;  // SDL handles, parallel to devices_
};

}  // namespace flightsim::input
