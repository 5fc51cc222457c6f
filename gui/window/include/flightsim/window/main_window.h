#pragma once
// The main window: the 3-D view, the instrument panel and live plots in docks, menus, the replay
// bar, the status bar. It flies a FlightSession or replays a recording (fdm::record::Player);
// both are SnapshotSources, read by a QTimer at display rate, so the GUI may stall and the FDM
// thread never waits for it. Faults and crashes open a message offering reset and reposition.
#include <filesystem>
#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QImage>
#include <QMainWindow>

#include "fdm/record/player.h"
#include "flightsim/window/flight_session.h"
#include "flightsim/window/flight_setup.h"
#include "flightsim/window/units.h"
#include "flightsim/window/window_options.h"

class QAction;
class QDockWidget;
class QLabel;
class QMessageBox;
class QTimer;

namespace flightsim::window {

class PanelHost;
class ReplayBar;
class SceneView;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(const WindowOptions& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// A new flight from a setup (written as a scenario file) or from a scenario file. False, with
  /// the error shown, when it cannot start (the current flight then goes on).
  bool fly(const FlightSetup& setup);
  /// `from`: a replayed moment of that scenario's flight to fly on from (take_control()).
  bool fly_scenario(const std::filesystem::path& scenario_file, const FlightSetup& setup,
                    const std::optional<fdm::rt::Moment>& from = std::nullopt);
  /// Replays a recording instead of flying; false, with the error shown, if it cannot be read.
  bool open_replay(const std::filesystem::path& recording);
  /// In a replay: flies on live from the replayed moment (the frame at or before the replay's
  /// time), with the recording's scenario and vehicle. False, with the reason shown, if the
  /// moment or the scenario file cannot be had (the replay then goes on).
  bool take_control();

  // What tests and the benchmark look at.
  SceneView* scene_view() const { return view_; }
  FlightSession* session() const { return session_.get(); }
  fdm::record::Player* player() const { return player_.get(); }
  ReplayBar* replay_bar() const { return replay_bar_; }
  QWidget* panel() const;
  QMessageBox* fault_box() const { return fault_box_; }
  /// The menu action of this object name (e.g. "action_reset"), or null.
  QAction* action(const char* name) const;
  /// The window as it is on the screen: its widgets with the view's frame drawn in (QWidget::grab
  /// leaves the view's native window out).
  QImage screenshot();
  /// Frames drawn per second of wall time, over the last status update (4 a second).
  double frame_rate() const { return fps_; }
  /// View > Units: the status bar's air data and the HUD (saved with the settings).
  void set_units(Units u);
  Units units() const { return units_; }

 protected:
  void closeEvent(QCloseEvent* e) override;
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  void build_menus();  // main_window_menus.cpp
  void build_flight_menu();
  void build_view_menu();
  void build_units_menu(QMenu* view);
  void build_other_menus();
  QAction* add_action(QMenu* menu, const char* name, const QString& text, const QKeySequence& keys,
                      std::function<void()> f);
  void tick();
  void show_aircraft(const std::filesystem::path& aircraft_dir);
  void show_frame();
  void handle_input_events();
  void check_fault(const fdm::rt::Snapshot& s);
  void update_status(const fdm::rt::Snapshot& s);
  void offer_reset(const QString& text);
  void tell(const QString& title, const QString& text);
  void reset_flight();
  void reposition(const FlightSetup& where);
  void toggle_recording();
  void open_replay_dialog();
  void new_flight_dialog();
  void controls_dialog();
  void finish_benchmark();
  bool restore_settings();  // false when there is no saved layout
  void save_settings();
  const fdm::rt::SnapshotSource* source() const;

  WindowOptions options_;
  std::filesystem::path data_dir_;
  FlightSetup setup_;
  SceneView* view_;
  std::unique_ptr<PanelHost> panels_;
  std::unique_ptr<FlightSession> session_;
  std::shared_ptr<const fdm::record::Recording> recording_;
  std::unique_ptr<fdm::record::Player> player_;
  ReplayBar* replay_bar_ = nullptr;
  QDockWidget* replay_dock_ = nullptr;
  QMessageBox* fault_box_;
  QLabel *time_label_, *air_label_, *fdm_label_, *fps_label_, *device_label_, *record_label_;
  QTimer* timer_;
  QElapsedTimer created_, wall_, status_clock_;
  double first_frame_s_ = -1.0;  // wall time from construction to the first frame drawn
  double last_tick_s_ = 0.0;
  std::uint64_t last_version_ = 0, last_events_ = 0, last_fault_step_ = ~0ull;
  std::uint64_t status_step_ = 0, status_frames_ = 0;
  double fps_ = 0.0, fdm_rate_ = 0.0;
  Units units_ = Units::Aviation;
  bool autostart_ = false, manual_starter_ = false;
  double autostart_until_s_ = 0.0;
  // Benchmark: frames and time after the warm-up.
  std::uint64_t bench_frames0_ = 0;
  double bench_t0_ = 0.0, bench_cpu0_s_ = 0.0;  // process CPU (all threads) at the warm-up's end
};

}  // namespace flightsim::window
