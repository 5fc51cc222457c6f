#pragma once
// Combines the connected devices (through their mappings), the keyboard and the buttons into one
// fdm::Controls, and hands out the presses the GUI must see. Pure logic: the SDL layer feeds it
// connections and raw readings, the GUI feeds it keys, and it is stepped with a fixed dt.
//
// Who drives an axis action: the first connected device that binds it owns it; the keyboard
// (DigitalControls) drives the actions no device owns. When the owner is unplugged the action
// holds its last value ("held"), no other device takes it over, and a device with the same GUID
// resumes it when plugged in. forget() gives a held action up (to other devices, or the keys,
// which start from the held value). Buttons of an unplugged device count as released, so trim or
// throttle never keep running. Brakes are the larger of the toe-brake axes and the brake keys;
// trim, flaps and parking brake come from buttons and keys only.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fdm/controls.h"
#include "flightsim/input/device_state.h"
#include "flightsim/input/digital_controls.h"
#include "flightsim/input/keyboard.h"
#include "flightsim/input/mapping.h"

namespace flightsim::input {

struct AxisOwner {
  std::string guid;       // empty: nobody (the keyboard drives it)
  std::string name;       // the device's name, for messages
  DeviceId device = -1;   // -1 with a guid: held, its device is unplugged
  double value = 0.0;     // the last value
  bool held() const { return !guid.empty() && device < 0; }
};

/// Where the look actions push the cockpit view's head: x +1 right, y +1 up, each -1, 0 or +1
/// (opposite directions held together cancel).
struct HeadPan {
  int x = 0;
  int y = 0;
  friend bool operator==(const HeadPan&, const HeadPan&) = default;
};

class ControlMixer {
 public:
  explicit ControlMixer(DigitalRates rates = {}, LeverKeys levers = LeverKeys::Throttle)
      : digital_(rates), keyboard_(levers) {}

  void connect(DeviceId id, DeviceMapping mapping);
  void disconnect(DeviceId id);
  /// A new mapping for every connected device with its GUID (the dialog's "apply").
  void remap(const DeviceMapping& mapping);
  /// Gives up the actions held for this GUID.
  void forget(const std::string& guid);
  /// The latest raw readings; ignored for an unknown id.
  void update(DeviceId id, const DeviceState& state);

  void key_down(Key k, Modifiers m = {});
  void key_up(Key k) { keyboard_.key_up(k); }
  void release_keys() { keyboard_.release_all(); }
  /// The keys' controls start from these (a trimmed start's throttle, elevator and trim; a ground
  /// start's parking brake), so a key moves a control on from the setting in effect instead of
  /// from where the keys last left it. Roll and yaw stay where they are: their keys are sprung.
  /// Axes a device drives are not affected.
  void set_values(const fdm::Controls& c);
  LeverKeys levers() const { return keyboard_.levers(); }

  /// One fixed step: button edges, held actions, ramps, then the controls.
  void step(double dt_s);
  const fdm::Controls& controls() const { return controls_; }
  /// The look actions held at the last step (by a hat, a button or a key).
  HeadPan head_pan() const;

  /// Presses the GUI must see, since the last call.
  std::vector<ActionEvent> take_events();

  const AxisOwner& owner(AxisAction a) const { return owners_[static_cast<std::size_t>(a)]; }
  bool holding() const;
  /// Empty, or one line for the GUI: which device is unplugged and what is held.
  std::string warning() const;
  const DeviceMapping* mapping(DeviceId id) const;

 private:
  struct Device {
    DeviceId id;
    DeviceMapping mapping;
    DeviceState state;
    std::vector<bool> button_on, hat_on;  // per binding, at the last step
  };

  Device* find(DeviceId id);
  const Device* find(DeviceId id) const;
  void reassign();
  std::optional<double> axis_value(const Device& d, AxisAction a) const;
  void press(ButtonAction a);
  void scan_buttons(Device& d, std::array<bool, kButtonActionCount>& held);

  std::vector<Device> devices_;  // in connection order
  std::array<AxisOwner, kAxisActionCount> owners_;
  DigitalControls digital_;
  Keyboard keyboard_;
  fdm::Controls controls_;
  std::vector<ActionEvent> events_;
};

}  // namespace flightsim::input
