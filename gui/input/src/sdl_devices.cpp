#include "flightsim/input/sdl_devices.h"

#include <SDL.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

#include "flightsim/input/mapping.h"

namespace flightsim::input {

static_assert(SDL_CONTROLLER_AXIS_MAX == kControllerAxisCount, "controller axis names out of step with SDL");
static_assert(SDL_CONTROLLER_BUTTON_MAX == kControllerButtonCount, "controller button names out of step with SDL");
static_assert(SDL_HAT_UP == unsigned(HatDirection::Up) && SDL_HAT_RIGHT == unsigned(HatDirection::Right) &&
              SDL_HAT_DOWN == unsigned(HatDirection::Down) && SDL_HAT_LEFT == unsigned(HatDirection::Left));

namespace {

constexpr Uint32 kSubsystems = SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER;

JoystickType type_of(SDL_Joystick* js) {
  switch (SDL_JoystickGetType(js)) {
    case SDL_JOYSTICK_TYPE_FLIGHT_STICK: return JoystickType::FlightStick;
    case SDL_JOYSTICK_TYPE_THROTTLE: return JoystickType::Throttle;
    case SDL_JOYSTICK_TYPE_GAMECONTROLLER: return JoystickType::GameController;
    case SDL_JOYSTICK_TYPE_UNKNOWN: return JoystickType::Unknown;
    default: return JoystickType::Other;
  }
}

std::string guid_of(SDL_Joystick* js) {
  char buf[33] = {};
  SDL_JoystickGetGUIDString(SDL_JoystickGetGUID(js), buf, sizeof buf);
  std::string s(buf);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

struct SdlDevices::Handles {
  struct Pair {
    SDL_Joystick* js = nullptr;
    SDL_GameController* gc = nullptr;  // set for a game controller (it owns js)
  };
  std::vector<Pair> open;
  static void close(Pair& p) {
    if (p.gc) SDL_GameControllerClose(p.gc);
    else if (p.js) SDL_JoystickClose(p.js);
  }
};

SdlDevices::SdlDevices() : handles_(std::make_unique<Handles>()) {
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");                   // Ctrl-C stays the program's
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");     // the Qt window has the focus, not SDL
  if (SDL_InitSubSystem(kSubsystems) != 0) throw std::runtime_error(std::string("SDL input: ") + SDL_GetError());
  SDL_JoystickEventState(SDL_IGNORE);
  SDL_GameControllerEventState(SDL_IGNORE);
}

SdlDevices::~SdlDevices() {
  for (auto& p : handles_->open) Handles::close(p);
  SDL_QuitSubSystem(kSubsystems);
}

void SdlDevices::open(int index, std::vector<DeviceChange>& changes) {
  Handles::Pair p;
  OpenDevice d;
  if (SDL_IsGameController(index)) {
    p.gc = SDL_GameControllerOpen(index);
    p.js = p.gc ? SDL_GameControllerGetJoystick(p.gc) : nullptr;
    d.info.kind = DeviceKind::Controller;
  } else {
    p.js = SDL_JoystickOpen(index);
  }
  if (!p.js) return;  // gone again, or not ours to open: tried again next poll
  d.id = SDL_JoystickInstanceID(p.js);
  d.info.guid = guid_of(p.js);
  const char* n = p.gc ? SDL_GameControllerName(p.gc) : SDL_JoystickName(p.js);
  d.info.name = n ? n : "";
  d.info.type = type_of(p.js);
  d.info.axes = SDL_JoystickNumAxes(p.js);
  d.info.buttons = SDL_JoystickNumButtons(p.js);
  d.info.hats = SDL_JoystickNumHats(p.js);
  devices_.push_back(d);
  handles_->open.push_back(p);
  read(devices_.size() - 1);
  changes.push_back({DeviceChange::Kind::Added, d.id, d.info});
}

void SdlDevices::read(std::size_t i) {
  const Handles::Pair& p = handles_->open[i];
  DeviceState& s = devices_[i].state;
  if (p.gc) {
    s.axes.resize(kControllerAxisCount);
    s.buttons.resize(kControllerButtonCount);
    s.hats.clear();
    for (int k = 0; k < kControllerAxisCount; ++k) s.axes[k] = SDL_GameControllerGetAxis(p.gc, SDL_GameControllerAxis(k));
    for (int k = 0; k < kControllerButtonCount; ++k)
      s.buttons[k] = SDL_GameControllerGetButton(p.gc, SDL_GameControllerButton(k));
    return;
  }
  const DeviceInfo& info = devices_[i].info;
  s.axes.resize(std::max(info.axes, 0));
  s.buttons.resize(std::max(info.buttons, 0));
  s.hats.resize(std::max(info.hats, 0));
  for (std::size_t k = 0; k < s.axes.size(); ++k) s.axes[k] = SDL_JoystickGetAxis(p.js, int(k));
  for (std::size_t k = 0; k < s.buttons.size(); ++k) s.buttons[k] = SDL_JoystickGetButton(p.js, int(k));
  for (std::size_t k = 0; k < s.hats.size(); ++k) s.hats[k] = SDL_JoystickGetHat(p.js, int(k));
}

std::vector<DeviceChange> SdlDevices::poll() {
  std::vector<DeviceChange> changes;
  SDL_JoystickUpdate();  // events are off: this reads the devices and detects hot-plug
  for (std::size_t i = 0; i < devices_.size();) {
    auto& p = handles_->open[i];
    if (SDL_JoystickGetAttached(p.js)) {
      ++i;
      continue;
    }
    changes.push_back({DeviceChange::Kind::Removed, devices_[i].id, devices_[i].info});
    Handles::close(p);
    handles_->open.erase(handles_->open.begin() + std::ptrdiff_t(i));
    devices_.erase(devices_.begin() + std::ptrdiff_t(i));
  }
  const int n = SDL_NumJoysticks();
  for (int index = 0; index < n; ++index) {
    const DeviceId id = SDL_JoystickGetDeviceInstanceID(index);
    const bool known = std::any_of(devices_.begin(), devices_.end(), [id](const OpenDevice& d) { return d.id == id; });
    if (!known && id >= 0) open(index, changes);
  }
  for (std::size_t i = 0; i < devices_.size(); ++i) read(i);
  return changes;
}

}  // namespace flightsim::input
