#include "flightsim/input/probe.h"

#include <SDL.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <thread>

#include "flightsim/input/input_thread.h"

namespace flightsim::input {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

void usage(const char* prog) {
  std::printf(
      "usage: %s [--watch] [--seconds S] [--config FILE] [--virtual]\n"
      "  lists the input devices (instance id, GUID, kind, name, inputs, mapping source);\n"
      "  --watch      prints the mapped controls 10 times a second until Ctrl-C (or S seconds)\n"
      "  --config F   the mapping file (default: $XDG_CONFIG_HOME/flightsim/input.xml)\n"
      "  --virtual    attach a virtual flight stick first (to try the probe without hardware)\n",
      prog);
}

const char* kind_text(const DeviceInfo& d) { return d.kind == DeviceKind::Controller ? "controller" : "joystick"; }

void list(const InputStatus& s) {
  if (!s.mapping_error.empty()) std::printf("mapping file: %s\n", s.mapping_error.c_str());
  if (!s.mapping_set_aside.empty()) std::printf("  moved aside to %s; defaults in use\n", s.mapping_set_aside.c_str());
  std::printf("%zu device(s)\n", s.devices.size());
  for (const DeviceView& d : s.devices) {
    std::printf("  [%d] %s %-10s \"%s\": %d axes, %d buttons, %d hats; %s mapping (%zu axes, %zu buttons, %zu hats)\n",
                d.id, d.info.guid.c_str(), kind_text(d.info), d.info.name.c_str(), d.info.axes, d.info.buttons,
                d.info.hats, d.saved ? "saved" : "default", d.mapping.axes.size(), d.mapping.buttons.size(),
                d.mapping.hats.size());
    for (const AxisBinding& b : d.mapping.axes) {
      const int raw = b.axis < int(d.state.axes.size()) ? d.state.axes[std::size_t(b.axis)] : 0;
      std::printf("      axis %d -> %-11s raw %6d\n", b.axis, std::string(name(b.action)).c_str(), raw);
    }
  }
}

void print_controls(const InputStatus& s) {
  const fdm::Controls& c = s.controls;
  std::printf("pitch %+.3f roll %+.3f yaw %+.3f thr %.3f mix %.3f coll %.3f brk %.2f/%.2f flaps %.2f trim %+.3f%s%s%s\n",
              c.pitch, c.roll, c.yaw, c.throttle, c.mixture, c.collective, c.brake_left, c.brake_right, c.flaps,
              c.pitch_trim, c.parking_brake ? " PARK" : "", s.warning.empty() ? "" : "  WARNING: ", s.warning.c_str());
}

}  // namespace

int probe_main(int argc, char** argv) {
  bool watch = false, virt = false;
  double seconds = 0.0;
  InputConfig config;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--watch") watch = true;
    else if (a == "--virtual") virt = true;
    else if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (a == "--config" && i + 1 < argc) config.mapping_file = argv[++i];
    else {
      usage(argc > 0 ? argv[0] : "flightsim-input");
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  try {
    InputThread input(config);
    if (virt) SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 4, 8, 1);
    input.start();
    const auto t0 = std::chrono::steady_clock::now();
    while (input.status().cycles < 2) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    list(input.status());
    if (!watch) return 0;
    g_interrupted = 0;
    const auto previous = std::signal(SIGINT, [](int) { g_interrupted = 1; });
    while (!g_interrupted &&
           (seconds <= 0.0 || std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      while (auto e = input.next_event()) std::printf("event %s %.2f\n", std::string(name(e->action)).c_str(), e->value);
      print_controls(input.status());
      std::fflush(stdout);
    }
    std::signal(SIGINT, previous);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const InputStatus s = input.status();
    std::printf("input thread: %llu polls and %llu steps in %.2f s (%.1f and %.1f per second)\n",
                static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(s.steps), elapsed,
                double(s.cycles) / elapsed, double(s.steps) / elapsed);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flightsim-input: %s\n", e.what());
    return 1;
  }
}

}  // namespace flightsim::input
