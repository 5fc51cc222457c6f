#pragma once
// An SDL virtual joystick for the tests (SDL 2.26: no display and no /dev/input needed). It is
// found again by its instance id, since device indices shift when another device goes away.
#include <SDL.h>

#include <stdexcept>
#include <string>

namespace flightsim::test {

/// Keeps SDL's joystick subsystems up for the test's lifetime (they are reference-counted).
class SdlJoysticks {
 public:
  SdlJoysticks() {
    if (SDL_InitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER) != 0) throw std::runtime_error(SDL_GetError());
  }
  ~SdlJoysticks() { SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER); }
};

class VirtualDevice {
 public:
  VirtualDevice(SDL_JoystickType type, int axes, int buttons, int hats, const char* name, Uint16 product = 0x1234) {
    SDL_VirtualJoystickDesc d{};
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = Uint16(type);
    d.naxes = Uint16(axes);
    d.nbuttons = Uint16(buttons);
    d.nhats = Uint16(hats);
    d.vendor_id = 0x0f5a;
    d.product_id = product;
    d.name = name;
    const int index = SDL_JoystickAttachVirtualEx(&d);
    if (index < 0) throw std::runtime_error(SDL_GetError());
    id_ = SDL_JoystickGetDeviceInstanceID(index);
    js_ = SDL_JoystickOpen(index);
    if (!js_) throw std::runtime_error(SDL_GetError());
  }
  ~VirtualDevice() { unplug(); }
  VirtualDevice(const VirtualDevice&) = delete;
  VirtualDevice& operator=(const VirtualDevice&) = delete;

  SDL_JoystickID id() const { return id_; }
  std::string guid() const {
    char buf[33] = {};
    SDL_JoystickGetGUIDString(SDL_JoystickGetGUID(js_), buf, sizeof buf);
    return buf;
  }
  void axis(int i, Sint16 v) { SDL_JoystickSetVirtualAxis(js_, i, v); }
  void button(int i, bool down) { SDL_JoystickSetVirtualButton(js_, i, down ? 1 : 0); }
  void hat(int i, Uint8 v) { SDL_JoystickSetVirtualHat(js_, i, v); }

  void unplug() {
    if (!js_) return;
    for (int i = 0, n = SDL_NumJoysticks(); i < n; ++i)
      if (SDL_JoystickGetDeviceInstanceID(i) == id_) SDL_JoystickDetachVirtual(i);
    SDL_JoystickClose(js_);
    js_ = nullptr;
  }

 private:
  SDL_JoystickID id_ = -1;
  SDL_Joystick* js_ = nullptr;
};

}  // namespace flightsim::test
