#pragma once
// One live flight: a scenario's simulation on the FDM thread (fdm::rt::Runtime), the input
// thread feeding it (the start's controls handed over to the pilot, the starter), and the
// recorder writing it (every flight, from its start, by default). The GUI only sends commands
// and reads snapshots; none of these calls blocks the FDM thread.
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "fdm/record/recorder.h"
#include "fdm/rt/moment.h"
#include "fdm/rt/runtime.h"
#include "fdm/scenario.h"
#include "flightsim/input/input_thread.h"
#include "flightsim/window/control_handover.h"

namespace flightsim::window {

struct SessionOptions {
  std::filesystem::path recordings_dir;   // empty: the flight is not recorded
  std::filesystem::path mapping_file = input::default_mapping_path();
  bool input = true;                      // false: no input thread (the start's controls hold)
  /// Taking control from a replay: the flight starts at this moment of the scenario's flight
  /// (rt::Command::restore, before the first step) with its controls, instead of at the start.
  std::optional<fdm::rt::Moment> from;
};

class FlightSession {
 public:
  /// Reads the scenario (fdm::FileError on a bad file) and starts the FDM, input and recorder.
  FlightSession(const std::filesystem::path& scenario_file, SessionOptions options);
  ~FlightSession();
  FlightSession(const FlightSession&) = delete;
  FlightSession& operator=(const FlightSession&) = delete;

  fdm::rt::Runtime& runtime() { return *runtime_; }
  const fdm::Scenario& scenario() const { return scenario_; }
  const std::filesystem::path& scenario_file() const { return scenario_file_; }
  const fdm::Vehicle& vehicle() const { return *vehicle_; }
  /// A helicopter (the vehicle has a rotor: fdm::is_rotorcraft).
  bool rotorcraft() const { return rotorcraft_; }
  input::InputThread* input() { return input_.get(); }
  /// Why there is no input thread (SDL could not start), or empty.
  const std::string& input_error() const { return input_error_; }
  /// "keyboard", or the first device's name, with an unplugged device's warning.
  std::string device_text() const;
  /// The FDM thread's line about its scheduling (SCHED_FIFO or not).
  std::string scheduling() const;

  void toggle_pause();
  void reset();
  void reposition(const fdm::InitialConditions& ic, const fdm::Controls& start_controls);
  /// 0.25 to 16 (the runtime rejects the rest).
  void set_time_acceleration(double factor);
  void set_starter(bool on) { starter_.store(on, std::memory_order_relaxed); }
  /// For tests: the next few input cycles carry an absurd elevator command, so the FDM's state
  /// diverges and it faults.
  void inject_fault() { fault_cycles_.store(4, std::memory_order_relaxed); }

  bool recording() const;
  /// Starts a recording of the flight from now (the flight's start when called first).
  void start_recording();
  void stop_recording();
  const std::filesystem::path& recording_file() const { return recording_file_; }
  /// Empty, or why the recording stopped (disk full, unwritable folder).
  std::string recording_error() const;

  /// From the GUI timer: keeps the record stream empty while nothing records it, and publishes
  /// the inputs when there is no input thread.
  void tick();

 private:
  void publish(const fdm::Controls& pilot);
  /// The keys start from these, and the devices hand over from them (ControlHandover).
  void restart_controls(const fdm::Controls& start);
  void start_input(const SessionOptions& o, const fdm::Controls& start);

  std::filesystem::path scenario_file_;
  fdm::Scenario scenario_;
  std::shared_ptr<const fdm::Vehicle> vehicle_;
  bool rotorcraft_;
  SessionOptions options_;
  ControlHandover handover_;
  std::atomic<bool> starter_{false};
  std::atomic<int> fault_cycles_{0};
  mutable std::mutex log_mutex_;
  std::string scheduling_;
  std::unique_ptr<fdm::rt::Runtime> runtime_;
  std::unique_ptr<input::InputThread> input_;
  std::string input_error_;
  std::unique_ptr<fdm::record::Recorder> recorder_;
  std::filesystem::path recording_file_;
  bool started_recording_ = false;
};

}  // namespace flightsim::window
