#pragma once
// The input thread: runs an InputEngine at a fixed rate (200 Hz by default) and publishes each
// cycle's fdm::Controls through a callback (publish_to() gives one for the FDM runtime's input
// slot). The GUI talks to it from its own thread:
//   keys in      -> key_down/key_up, applied at the next cycle;
//   start values -> set_values (a new flight's, a reset's), applied at the next cycle;
//   events out   <- next_event(), a lock-free queue of the presses the GUI must act on;
//   head pan out <- head_pan(), the look actions held now (lock-free);
//   status out   <- status(): devices with live raw values and mappings, the controls, the
//                   warning for an unplugged device, any mapping-file error;
//   mappings     -> set_mapping / reset_mapping / forget, and save() to write the file.
// The GUI side and the thread share one mutex, held only to swap a command list and to copy the
// status; the FDM thread never sees it (set_inputs is a seqlock).
// Steps are fixed (1 / rate_hz); a cycle that wakes late runs the steps it missed (up to 10), so
// keyboard ramps keep their rate in wall time.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "fdm/controls.h"
#include "fdm/rt/mpmc_queue.h"
#include "fdm/rt/runtime.h"
#include "flightsim/input/input_engine.h"

namespace flightsim::input {

struct InputConfig {
  double rate_hz = 200.0;  // polls per second, 1 to 10000 (100 or more for smooth flying)
  std::filesystem::path mapping_file = default_mapping_path();
  DigitalRates rates;
  LeverKeys levers = LeverKeys::Throttle;
  std::size_t event_capacity = 256;
  /// Called on the input thread after every cycle.
  std::function<void(const fdm::Controls&)> publish;
};

/// A publish callback that feeds the runtime's input slot (the runtime must outlive the thread).
inline std::function<void(const fdm::Controls&)> publish_to(fdm::rt::Runtime& rt) {
  return [&rt](const fdm::Controls& c) { rt.set_inputs(c); };
}

struct InputStatus {
  std::vector<DeviceView> devices;
  fdm::Controls controls;
  std::string warning;                      // an unplugged device's held controls, or empty
  std::string mapping_error;                // the mapping file could not be read (defaults in use)
  std::filesystem::path mapping_set_aside;  // where the bad file was moved
  std::uint64_t cycles = 0;                 // polls of the devices
  std::uint64_t steps = 0;                  // fixed steps of the mixer (more than cycles after late wake-ups)
  std::uint64_t events_dropped = 0;         // the GUI did not read next_event() fast enough
};

class InputThread {
 public:
  /// Reads the mapping file (a bad one is set aside, see status()) and initializes SDL (throws
  /// std::runtime_error if SDL cannot start, std::invalid_argument for a rate out of range).
  explicit InputThread(InputConfig config);
  ~InputThread();
  InputThread(const InputThread&) = delete;
  InputThread& operator=(const InputThread&) = delete;

  void start();
  void stop();

  void key_down(Key k, Modifiers m = {}) { post(KeyDown{k, m}); }
  void key_up(Key k) { post(KeyUp{k}); }
  void release_keys() { post(ReleaseKeys{}); }
  /// The keys' controls start from these at the next cycle (ControlMixer::set_values).
  void set_values(const fdm::Controls& c) { post(Values{c}); }
  /// What the throttle keys move (the R44's collective, or the throttle).
  LeverKeys levers() const { return config_.levers; }
  void set_mapping(DeviceMapping m) { post(std::move(m)); }
  void reset_mapping(std::string guid) { post(Reset{std::move(guid)}); }
  void forget(std::string guid) { post(Forget{std::move(guid)}); }
  /// Writes the mappings in use (after the commands posted so far) to the file; false and the
  /// reason in `error` if it could not.
  bool save(std::string* error = nullptr);

  std::optional<ActionEvent> next_event() { return events_.pop(); }
  /// The look actions held at the last cycle, for the GUI's cockpit view (lock-free).
  HeadPan head_pan() const { return {look_x_.load(std::memory_order_relaxed), look_y_.load(std::memory_order_relaxed)}; }
  InputStatus status() const;

 private:
  struct KeyDown { Key key; Modifiers mods; };
  struct KeyUp { Key key; };
  struct ReleaseKeys {};
  struct Values { fdm::Controls controls; };
  struct Reset { std::string guid; };
  struct Forget { std::string guid; };
  using Command = std::variant<KeyDown, KeyUp, ReleaseKeys, Values, DeviceMapping, Reset, Forget>;

  void post(Command c);
  void run();
  void cycle(int steps);
  void apply(Command& c);

  InputConfig config_;
  LoadResult loaded_;
  InputEngine engine_;  // touched by the input thread only
  fdm::rt::MpmcQueue<ActionEvent> events_;
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<int> look_x_{0}, look_y_{0};
  mutable std::mutex mutex_;
  std::vector<Command> pending_;  // under mutex_
  MappingSet to_save_;            // under mutex_: the mappings as set by the GUI, for save()
  InputStatus status_;            // under mutex_
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace flightsim::input
