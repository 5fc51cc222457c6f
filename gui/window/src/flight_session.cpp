#include "flightsim/window/flight_session.h"

#include <cctype>
#include <cmath>
#include <ctime>
#include <limits>

#include "fdm/geodesy.h"
#include "fdm/record/session.h"
#include "fdm/record/sink.h"
#include "fdm/trim.h"
#include "scene/elevation_image.h"

namespace flightsim::window {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

fdm::rt::RuntimeConfig runtime_config(std::function<void(std::string_view)> log) {
  fdm::rt::RuntimeConfig c;
  c.frame_s = 0.01;            // 100 wake-ups a second, several steps each
  c.record_capacity = 16384;   // half a minute at 500 Hz: the recorder drains it every 50 ms
  c.log = std::move(log);
  return c;
}

std::string stamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  return buf;
}

// A vehicle's name as part of a file name: letters, digits and '-', at most 24 characters.
std::string file_safe(const std::string& name) {
  std::string out;
  for (char ch : name.substr(0, 24)) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '-';
  return out;
}

// A helicopter's twist grip starts open: its keys move the collective, not the grip, and with the
// grip open the engine runs the rotor up and the governor holds it at 102 % (fdm/rotor_drive.h),
// as an R44 pilot flies it. A throttle axis on a joystick takes the grip over when it moves.
fdm::Controls start_controls(bool rotorcraft, fdm::Controls c) {
  if (rotorcraft) c.throttle = 1.0;
  return c;
}

// The current state as initial conditions (a recording started in the middle of a flight).
fdm::InitialConditions initial_from(const fdm::rt::Snapshot& s) {
  fdm::InitialConditions ic;
  const auto& p = s.pos_ecef_m;
  ic.position = fdm::Ellipsoid::wgs84().to_geodetic({p[0], p[1], p[2]});
  ic.vel_ned_mps = {s.sample.vn_mps, s.sample.ve_mps, s.sample.vd_mps};
  ic.attitude = {s.sample.roll_deg * kDeg, s.sample.pitch_deg * kDeg, s.sample.heading_deg * kDeg};
  ic.omega_body_rps = {s.omega_body_rps[0], s.omega_body_rps[1], s.omega_body_rps[2]};
  ic.in_flight = s.instruments.engine_rpm > 0.0 || s.instruments.rotor_rpm > 0.0;
  return ic;
}

}  // namespace

FlightSession::FlightSession(const std::filesystem::path& scenario_file, SessionOptions options)
    : scenario_file_(scenario_file), scenario_(fdm::load_scenario(scenario_file, scene::scenario_options_with_images())),
      vehicle_(fdm::load_scenario_vehicle(scenario_)),
      rotorcraft_(fdm::is_rotorcraft(*vehicle_, scenario_.environment())), options_(std::move(options)) {
  auto log = [this](std::string_view line) {
    std::lock_guard lock(log_mutex_);
    scheduling_ = line;
  };
  runtime_ = std::make_unique<fdm::rt::Runtime>(
      fdm::Simulation(vehicle_, scenario_.environment(), scenario_.initial, scenario_.step_s), runtime_config(log));
  scenario_.controls = start_controls(rotorcraft_, scenario_.controls);
  // From a replayed moment: its controls are where the pilot takes over (a reset still goes back
  // to the scenario's start).
  const fdm::Controls start = options_.from ? options_.from->controls : scenario_.controls;
  handover_.start(start);
  runtime_->set_inputs(start);  // before any thread: the first steps fly the start's
  if (options_.from) runtime_->send(fdm::rt::Command::restore(*options_.from));  // applied before the first step
  if (!options_.recordings_dir.empty()) start_recording();
  runtime_->start();
  if (options_.input) start_input(options_, start);
}

FlightSession::~FlightSession() {
  if (input_) input_->stop();   // it publishes into the runtime
  runtime_->stop();
  if (recorder_) recorder_->stop();  // after the runtime: it gets every step
}

void FlightSession::start_input(const SessionOptions& o, const fdm::Controls& start) {
  input::InputConfig c;
  c.mapping_file = o.mapping_file;
  c.levers = rotorcraft_ ? input::LeverKeys::Collective : input::LeverKeys::Throttle;
  c.publish = [this](const fdm::Controls& pilot) { publish(pilot); };
  try {
    input_ = std::make_unique<input::InputThread>(std::move(c));
    input_->set_values(start);  // the keys carry on from the start's settings
    input_->start();
  } catch (const std::exception& e) {
    input_.reset();
    input_error_ = e.what();
  }
}

// On the input thread (or the GUI's without one): the only writer of the runtime's input slot.
void FlightSession::publish(const fdm::Controls& pilot) {
  fdm::Controls c = handover_.mix(pilot);
  c.starter = c.starter || starter_.load(std::memory_order_relaxed);
  if (fault_cycles_.load(std::memory_order_relaxed) > 0) {
    fault_cycles_.fetch_sub(1, std::memory_order_relaxed);
    c.pitch = std::numeric_limits<double>::quiet_NaN();  // a broken input: the state becomes NaN, a fault
  }
  runtime_->set_inputs(c);
}

void FlightSession::tick() {
  if (!recording())
    while (runtime_->next_record()) {
    }
  if (!input_) publish(scenario_.controls);
}

std::string FlightSession::device_text() const {
  if (!input_) return "no input (" + input_error_ + ")";
  const input::InputStatus s = input_->status();
  std::string text = s.devices.empty() ? "keyboard" : s.devices.front().info.name;
  if (s.devices.size() > 1) text += " +" + std::to_string(s.devices.size() - 1);
  if (!s.warning.empty()) text += " · " + s.warning;
  return text;
}

std::string FlightSession::scheduling() const {
  std::lock_guard lock(log_mutex_);
  return scheduling_;
}

void FlightSession::toggle_pause() {
  const bool paused = runtime_->snapshot().run_state == fdm::rt::RunState::Paused;
  runtime_->send(paused ? fdm::rt::Command::resume() : fdm::rt::Command::pause());
}

void FlightSession::restart_controls(const fdm::Controls& start) {
  if (input_) input_->set_values(start);
  handover_.start(start);
}

void FlightSession::reset() {
  restart_controls(scenario_.controls);
  runtime_->send(fdm::rt::Command::reset());
}

void FlightSession::reposition(const fdm::InitialConditions& ic, const fdm::Controls& controls) {
  restart_controls(start_controls(rotorcraft_, controls));
  runtime_->send(fdm::rt::Command::reposition(ic));
}

void FlightSession::set_time_acceleration(double factor) {
  runtime_->send(fdm::rt::Command::time_acceleration(factor));
}

bool FlightSession::recording() const {
  return recorder_ && recorder_->status() == fdm::record::Recorder::Status::Recording;
}

void FlightSession::start_recording() {
  if (recording() || options_.recordings_dir.empty()) return;
  if (recorder_) recorder_->stop();
  fdm::Scenario sc = scenario_;
  if (started_recording_) sc.initial = initial_from(runtime_->snapshot());  // from now on
  while (runtime_->next_record()) {
  }
  std::error_code ec;
  std::filesystem::create_directories(options_.recordings_dir, ec);
  recording_file_ = options_.recordings_dir / (stamp() + "-" + file_safe(vehicle_->name()) + ".flrec");
  const auto header = fdm::record::header_for(sc, scenario_file_, *vehicle_, runtime_->config());
  fdm::record::RecorderOptions ro;
  ro.log = [](std::string_view) {};  // the window shows recording_error()
  recorder_ = std::make_unique<fdm::record::Recorder>(*runtime_, header,
                                                      std::make_unique<fdm::record::FileSink>(recording_file_), ro);
  recorder_->start();
  started_recording_ = true;
}

void FlightSession::stop_recording() {
  if (recorder_) recorder_->stop();
}

std::string FlightSession::recording_error() const { return recorder_ ? recorder_->error() : std::string(); }

}  // namespace flightsim::window
