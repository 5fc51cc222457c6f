#include "flightsim/window/main_window.h"

#include <cstdio>

#include <sys/resource.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDockWidget>
#include <QKeyEvent>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include "fdm/heightfield_terrain.h"
#include "fdm/record/recording.h"
#include "fdm/record/session.h"
#include "flightsim/paths.h"
#include "flightsim/window/replay_bar.h"
#include "flightsim/window/scene_view.h"
#include "flightsim/window/status_text.h"
#include "key_map.h"
#include "panels.h"
#include "scene/elevation_image.h"

namespace flightsim::window {
namespace {

constexpr double kRunningRpm = 600.0;  // an engine above this runs by itself (C172 and R44 idle near 1000)

// The user's own files (XDG: $XDG_DATA_HOME/flightsim/<sub>), never the install tree.
std::filesystem::path app_dir(const char* sub) { return paths::user_data_dir() / sub; }

QLabel* status_label(QStatusBar* bar, const char* name, bool permanent = true) {
  auto* l = new QLabel(bar);
  l->setObjectName(name);
  if (permanent) bar->addPermanentWidget(l);
  else bar->addWidget(l);
  return l;
}

// CPU time of the whole process (GUI, FDM, input and recorder threads, the GL driver's threads).
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto s = [](timeval t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return s(u.ru_utime) + s(u.ru_stime);
}

}  // namespace

MainWindow::MainWindow(const WindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options), data_dir_(paths::find_resources().data_dir()), view_(new SceneView(this)),
      panels_(std::make_unique<PanelHost>(*this)), fault_box_(new QMessageBox(this)), timer_(new QTimer(this)) {
  created_.start();
  setObjectName("main_window");
  setWindowTitle("flightsim");
  setCentralWidget(view_);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks);
  fault_box_->setObjectName("fault_box");
  fault_box_->setIcon(QMessageBox::Warning);
  fault_box_->setWindowModality(Qt::NonModal);
  time_label_ = status_label(statusBar(), "status_time", false);
  air_label_ = status_label(statusBar(), "status_air", false);
  fdm_label_ = status_label(statusBar(), "status_fdm");
  fps_label_ = status_label(statusBar(), "status_fps");
  record_label_ = status_label(statusBar(), "status_record");
  device_label_ = status_label(statusBar(), "status_device");
  build_menus();
  resize(options.width, options.height);
  if (!restore_settings())  // first run: the view gets two thirds of the height, the panel the rest
    QTimer::singleShot(0, this, [this] {
      resizeDocks({panels_->panel_dock()}, {static_cast<int>(height() * 0.34)}, Qt::Vertical);
    });
  if (options.aircraft) setup_.aircraft = *options.aircraft;
  if (options.view)
    if (const auto v = scene::view_from_name(*options.view)) view_->set_view(*v);
  qApp->installEventFilter(this);

  const bool ok = options.replay ? open_replay(*options.replay)
                  : options.scenario ? fly_scenario(*options.scenario, setup_)
                                     : fly(setup_);
  if (!ok && !options.replay) fly(FlightSetup{});  // a broken setting must not keep the window empty
  wall_.start();
  status_clock_.start();
  connect(timer_, &QTimer::timeout, this, [this] { tick(); });
  timer_->start(15);  // ~60 Hz; the view draws as fast as it can below that
  if (options_.screenshot && options_.benchmark_s <= 0.0) options_.benchmark_s = 5.0;
  if (options_.benchmark_s > 0.0) {
    QTimer::singleShot(2000, this, [this] {  // after the warm-up (shaders, first frames)
      bench_frames0_ = view_->frames();
      bench_t0_ = wall_.elapsed() * 1e-3;
      bench_cpu0_s_ = process_cpu_s();
    });
    QTimer::singleShot(static_cast<int>((2.0 + options_.benchmark_s) * 1000), this, [this] { finish_benchmark(); });
  }
}

// A message that does not block: the timer, and with it the view and the panel, go on.
void MainWindow::tell(const QString& title, const QString& text) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Close, this);
  box->setObjectName("message_box");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

MainWindow::~MainWindow() {
  qApp->removeEventFilter(this);
  timer_->stop();
  session_.reset();  // stops input, FDM and recorder threads before the widgets go
}

QWidget* MainWindow::panel() const { return panels_->panel(); }

const fdm::rt::SnapshotSource* MainWindow::source() const {
  if (player_) return player_.get();
  if (session_) return &session_->runtime();
  return nullptr;
}

bool MainWindow::fly(const FlightSetup& setup) {
  try {
    return fly_scenario(write_scenario(setup, data_dir_, view_->scene().terrain(), app_dir("flights")), setup);
  } catch (const std::exception& e) {
    tell("New flight", QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::fly_scenario(const std::filesystem::path& file, const FlightSetup& setup,
                              const std::optional<fdm::rt::Moment>& from) {
  std::unique_ptr<FlightSession> next;
  try {
    SessionOptions so;
    so.from = from;
    so.recordings_dir = app_dir("recordings");
    so.mapping_file = QSettings().value("input/mapping_file", QString::fromStdString(input::default_mapping_path().string()))
                          .toString().toStdString();
    for (QDialog* d : findChildren<QDialog*>("controls_dialog")) delete d;  // it holds the old input thread
    session_.reset();  // one FDM at a time: the old flight ends (its recording is closed)
    next = std::make_unique<FlightSession>(file, so);
  } catch (const std::exception& e) {
    tell("Flight", QString::fromUtf8(e.what()));
    return false;
  }
  player_.reset();
  recording_.reset();
  if (replay_dock_) replay_dock_->hide();
  session_ = std::move(next);
  setup_ = setup;
  view_->set_time_of_day(setup.day_of_year, setup.local_time_h);
  if (const auto& ground = session_->scenario().heightfield) view_->set_terrain(ground->parameters());
  show_aircraft(session_->scenario().vehicle_file.parent_path());
  panels_->clear_plots();
  autostart_ = true;  // ends at once when the engine already runs (a moment taken in flight)
  autostart_until_s_ = (from ? static_cast<double>(from->step) * session_->scenario().step_s : 0.0) + 10.0;
  last_fault_step_ = ~0ull;
  last_events_ = 0;
  fault_box_->hide();
  setWindowTitle(QString::fromStdString("flightsim - " + session_->scenario().name));
  if (!session_->input_error().empty())
    statusBar()->showMessage(QString::fromStdString("No joystick or keyboard input: " + session_->input_error()), 10000);
  return true;
}

bool MainWindow::open_replay(const std::filesystem::path& file) {
  std::shared_ptr<const fdm::HeightfieldTerrain> terrain;  // the ground it was flown over
  try {
    auto rec = std::make_shared<const fdm::record::Recording>(fdm::record::read_recording(file));
    fdm::Simulation sim =
        fdm::record::load_simulation(fdm::record::located(rec->header, file), scene::scenario_options_with_images());
    terrain = std::dynamic_pointer_cast<const fdm::HeightfieldTerrain>(sim.environment().terrain);
    auto player = std::make_unique<fdm::record::Player>(rec, std::move(sim));
    session_.reset();
    recording_ = rec;
    player_ = std::move(player);
    if (!rec->warnings.empty()) statusBar()->showMessage(QString::fromStdString(rec->warnings.front()), 15000);
  } catch (const std::exception& e) {
    tell("Replay", QString::fromStdString(file.string() + ":\n") + QString::fromUtf8(e.what()));
    return false;
  }
  if (replay_dock_) {
    removeDockWidget(replay_dock_);
    delete replay_dock_;
  }
  replay_dock_ = new QDockWidget("Replay", this);
  replay_dock_->setObjectName("replay_dock");
  replay_bar_ = new ReplayBar(*player_, replay_dock_);
  replay_dock_->setWidget(replay_bar_);
  addDockWidget(Qt::BottomDockWidgetArea, replay_dock_);
  connect(replay_bar_, &ReplayBar::moved, this, [this] { panels_->clear_plots(); });
  connect(replay_bar_, &ReplayBar::take_control, this, [this] { take_control(); }, Qt::QueuedConnection);
  // The recording's own aircraft (its header's vehicle file, from here or beside the recording);
  // when it is in neither place, the default aircraft, and the status bar says so.
  const auto folder = fdm::record::aircraft_folder(recording_->header, file);
  if (!folder)
    statusBar()->showMessage(QString::fromStdString("The recording's aircraft (" + recording_->header.vehicle_file +
                                                    ") was not found: the default aircraft is shown"), 15000);
  if (terrain) view_->set_terrain(terrain->parameters());
  show_aircraft(folder ? *folder : data_dir_ / "aircraft" / FlightSetup{}.aircraft);
  panels_->clear_plots();
  fault_box_->hide();
  player_->play();
  player_->advance(0.0);
  setWindowTitle(QString::fromStdString("flightsim - replay of " + file.filename().string()));
  return true;
}

// The aircraft's panel and its model in the view (a bad visual.xml: the status bar says so and
// the view keeps its model).
void MainWindow::show_aircraft(const std::filesystem::path& aircraft_dir) {
  panels_->set_aircraft(aircraft_dir);
  try {
    view_->set_aircraft(aircraft_dir);
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString::fromUtf8(e.what()), 10000);
  }
}

bool MainWindow::take_control() {
  if (!player_) return false;
  player_->pause();
  const fdm::record::MomentAt m = player_->moment();
  const std::filesystem::path scenario = recording_->header.scenario_file;
  if (!m.moment) {
    tell("Take control", QString::fromStdString("No flight can go on from this moment: " + m.error));
    return false;
  }
  if (scenario.empty()) {
    tell("Take control", "The recording names no scenario file to fly on with.");
    return false;
  }
  const double t = player_->time_s();
  if (!fly_scenario(scenario, setup_, m.moment)) return false;  // it said why; the replay goes on
  statusBar()->showMessage(QString::fromStdString("Flying on from the replay at " + sim_time_text(t)), 8000);
  return true;
}

void MainWindow::tick() {
  const double now = wall_.elapsed() * 1e-3;
  const double dt = now - last_tick_s_;
  last_tick_s_ = now;
  if (player_) {
    player_->advance(dt);
    replay_bar_->refresh();
  }
  if (session_) {
    session_->tick();
    handle_input_events();
    if (const input::InputThread* in = session_->input()) {
      const input::HeadPan pan = in->head_pan();
      view_->hat_pan(pan.x, pan.y, dt);
    }
  }
  show_frame();
}

void MainWindow::show_frame() {
  const fdm::rt::SnapshotSource* src = source();
  if (!src) return;
  const std::uint64_t version = src->snapshot_version();
  const bool is_new = version != last_version_;
  last_version_ = version;
  const fdm::rt::Snapshot s = src->snapshot();
  if (first_frame_s_ < 0.0 && view_->frames() > 0) first_frame_s_ = created_.elapsed() * 1e-3;
  view_->show_snapshot(s);
  panels_->show(s, is_new);
  if (session_) {
    if (autostart_) {
      const bool done = s.instruments.engine_rpm > kRunningRpm || s.time_s > autostart_until_s_;
      if (done) autostart_ = false;
      session_->set_starter(!done || manual_starter_);
    }
    check_fault(s);
  }
  if (status_clock_.elapsed() >= 250) update_status(s);
}

void MainWindow::update_status(const fdm::rt::Snapshot& s) {
  const double dt = status_clock_.restart() * 1e-3;
  fps_ = (view_->frames() - status_frames_) / dt;
  status_frames_ = view_->frames();
  fdm_rate_ = s.step >= status_step_ ? (s.step - status_step_) / dt : 0.0;
  status_step_ = s.step;
  time_label_->setText(QString::fromStdString((player_ ? "replay " : "t ") + sim_time_text(s.time_s)));
  air_label_->setText(QString::fromStdString(air_data_text(s, units_)));
  fps_label_->setText(QString("%1 fps").arg(fps_, 0, 'f', 0));
  if (session_) {
    fdm_label_->setText(QString::fromStdString(fdm_status_text(s, fdm_rate_)));
    device_label_->setText(QString::fromStdString(session_->device_text()));
    const std::string err = session_->recording_error();
    record_label_->setText(!err.empty()                ? QString::fromStdString("not recording: " + err)
                           : session_->recording()     ? QString("● REC")
                                                       : QString("not recording"));
  } else {
    fdm_label_->setText(player_ ? QString("x%1").arg(player_->speed()) : QString());
    device_label_->clear();
    record_label_->clear();
  }
}

void MainWindow::check_fault(const fdm::rt::Snapshot& s) {
  if (s.fault.active && s.fault.step != last_fault_step_) {
    last_fault_step_ = s.fault.step;
    offer_reset(QString::fromStdString(fault_text(s.fault)));
  }
  if (!s.fault.active && last_fault_step_ != ~0ull) {  // a reset or a reposition cleared it
    last_fault_step_ = ~0ull;
    fault_box_->hide();
  }
  for (; last_events_ < s.event_count; ++last_events_) {
    if (s.event_count - last_events_ > fdm::rt::kRecentEvents) continue;  // older than the ring holds
    const fdm::rt::Event& e = s.recent_events[last_events_ % fdm::rt::kRecentEvents];
    const QString text = QString::fromStdString(event_text(e));
    if (is_crash(e)) offer_reset(text);
    else statusBar()->showMessage(text, 8000);
  }
}

void MainWindow::offer_reset(const QString& text) {
  fault_box_->setWindowTitle("Flight stopped");
  fault_box_->setText(text);
  if (fault_box_->buttons().isEmpty()) {
    auto* reset = fault_box_->addButton("Reset", QMessageBox::AcceptRole);
    reset->setObjectName("fault_reset");
    auto* runway = fault_box_->addButton("Reposition on the runway", QMessageBox::ActionRole);
    runway->setObjectName("fault_reposition");
    fault_box_->addButton("Close", QMessageBox::RejectRole);
    connect(reset, &QPushButton::clicked, this, [this] { reset_flight(); });
    connect(runway, &QPushButton::clicked, this, [this] {
      FlightSetup s = setup_;
      s.start = FlightSetup::Start::Runway;
      s.distance_m = 10.0;
      reposition(s);
    });
  }
  fault_box_->show();
}

void MainWindow::reset_flight() {
  if (!session_) return;
  session_->reset();
  autostart_ = true;
  autostart_until_s_ = 10.0;
  fault_box_->hide();
}

void MainWindow::reposition(const FlightSetup& where) {
  if (!session_) return;
  try {
    FlightSetup s = where;
    s.aircraft = setup_.aircraft;
    const fdm::Scenario sc = fdm::load_scenario(write_scenario(s, data_dir_, view_->scene().terrain(), app_dir("flights")));
    session_->reposition(sc.initial, sc.controls);
    autostart_ = true;
    autostart_until_s_ = session_->runtime().snapshot().time_s + 10.0;
    fault_box_->hide();
  } catch (const std::exception& e) {
    tell("Reposition", QString::fromUtf8(e.what()));
  }
}

void MainWindow::handle_input_events() {
  input::InputThread* in = session_->input();
  if (!in) return;
  using input::ButtonAction;
  while (const auto e = in->next_event()) {
    switch (e->action) {
      case ButtonAction::ViewNext:
        view_->set_view(static_cast<scene::View>((static_cast<int>(view_->view()) + 1) % 4));
        break;
      case ButtonAction::Pause: session_->toggle_pause(); break;
      case ButtonAction::Reset: reset_flight(); break;
      case ButtonAction::Record: toggle_recording(); break;
      case ButtonAction::TimeFaster:
      case ButtonAction::TimeSlower: {
        const double a = session_->runtime().snapshot().time_acceleration;
        session_->set_time_acceleration(e->action == ButtonAction::TimeFaster ? std::min(a * 2, 16.0) : std::max(a / 2, 0.25));
        break;
      }
      case ButtonAction::FlapsUp:
      case ButtonAction::FlapsDown:
        statusBar()->showMessage(QString("Flaps %1 %").arg(e->value * 100.0, 0, 'f', 0), 2000);
        break;
      case ButtonAction::ParkingBrake:
        statusBar()->showMessage(e->value > 0.5 ? "Parking brake set" : "Parking brake released", 2000);
        break;
      default: break;
    }
  }
}

void MainWindow::toggle_recording() {
  if (!session_) return;
  if (session_->recording()) {
    session_->stop_recording();
    statusBar()->showMessage(QString::fromStdString("Recording saved: " + session_->recording_file().string()), 8000);
  } else {
    session_->start_recording();
    statusBar()->showMessage(QString::fromStdString("Recording to " + session_->recording_file().string()), 8000);
  }
}

// Keys go to the input thread wherever the focus is in this window (not in its dialogs);
// menu shortcuts have taken theirs before this sees them.
bool MainWindow::eventFilter(QObject* watched, QEvent* e) {
  const bool press = e->type() == QEvent::KeyPress, release = e->type() == QEvent::KeyRelease;
  if (e->type() == QEvent::WindowDeactivate && watched == this && session_ && session_->input())
    session_->input()->release_keys();
  if (!(press || release) || !session_ || !watched->isWidgetType()) return false;
  auto* w = static_cast<QWidget*>(watched);
  if (w->window() != this) return false;
  const auto* k = static_cast<QKeyEvent*>(e);
  if (k->isAutoRepeat()) return false;
  if (k->key() == Qt::Key_S && !(k->modifiers() & (Qt::ControlModifier | Qt::AltModifier))) {
    manual_starter_ = press;  // FlightGear's starter key: engaged while held
    session_->set_starter(press || autostart_);
    return true;
  }
  input::InputThread* in = session_->input();
  const auto key = key_of(*k);
  if (!in || !key) return false;
  if (press) in->key_down(*key, modifiers_of(*k));
  else in->key_up(*key);
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  save_settings();
  e->accept();
}

bool MainWindow::restore_settings() {
  QSettings s;
  const bool layout = s.contains("window/state");
  if (s.contains("window/geometry") && !options_.explicit_size) restoreGeometry(s.value("window/geometry").toByteArray());
  if (layout) restoreState(s.value("window/state").toByteArray());
  setup_.aircraft = s.value("flight/aircraft", "c172").toString().toStdString();
  setup_.runway = s.value("flight/runway", "27").toString().toStdString();
  if (const auto v = scene::view_from_name(s.value("view/view", "chase").toString().toStdString())) view_->set_view(*v);
  view_->set_hud(s.value("view/hud", false).toBool());
  set_units(units_from_name(s.value("view/units", "aviation").toString().toStdString()).value_or(Units::Aviation));
  return layout;
}

void MainWindow::save_settings() {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  s.setValue("flight/aircraft", QString::fromStdString(setup_.aircraft));
  s.setValue("flight/runway", QString::fromStdString(setup_.runway));
  s.setValue("view/view", scene::view_name(view_->view()));
  s.setValue("view/hud", view_->hud());
  s.setValue("view/units", QString::fromUtf8(units_name(units_).data(), qsizetype(units_name(units_).size())));
}

void MainWindow::set_units(Units u) {
  units_ = u;
  view_->set_units(u);
  panels_->set_units(u);
  if (QAction* a = action(u == Units::Metric ? "action_units_metric" : "action_units_aviation")) a->setChecked(true);
  if (const fdm::rt::SnapshotSource* src = source()) air_label_->setText(QString::fromStdString(air_data_text(src->snapshot(), u)));
}

QImage MainWindow::screenshot() {
  QImage img = grab().toImage();
  const QImage frame = view_->grab_frame();
  if (!frame.isNull()) {
    QPainter p(&img);
    p.drawImage(QRect(view_->mapTo(this, QPoint(0, 0)), view_->size()), frame);
  }
  return img;
}

void MainWindow::finish_benchmark() {
  const double t = wall_.elapsed() * 1e-3 - bench_t0_;
  const std::uint64_t frames = view_->frames() - bench_frames0_;
  const double fps = t > 0 ? frames / t : 0.0;
  const double cpu_s = process_cpu_s() - bench_cpu0_s_;
  std::printf("window     %dx%d, %.1f s measured after a 2 s warm-up\n", width(), height(), t);
  std::printf("start      first frame %.2f s after the window was created\n", first_frame_s_);
  std::printf("frames     %.1f fps (%llu frames)\n", fps, static_cast<unsigned long long>(frames));
  // Process CPU per frame depends far less on the machine's load than the frame rate does.
  std::printf("cpu        %.1f ms per frame (%.0f %% of one core)\n", frames ? cpu_s / frames * 1e3 : 0.0,
              t > 0 ? 100.0 * cpu_s / t : 0.0);
  if (const fdm::rt::SnapshotSource* src = source()) {
    const fdm::rt::Snapshot s = src->snapshot();
    const fdm::rt::Telemetry& tm = s.telemetry;
    std::printf("fdm        %s, t = %.1f s, step %llu\n", session_ ? session_->scheduling().c_str() : "replay", s.time_s,
                static_cast<unsigned long long>(s.step));
    std::printf("telemetry  step compute p50 %.1f us, p99 %.1f us, max %.1f us\n", tm.step_compute_p50_ns / 1e3,
                tm.step_compute_p99_ns / 1e3, tm.step_compute_max_ns / 1e3);
    std::printf("           lateness p50 %.1f us, p99 %.1f us, max %.1f us\n", tm.lateness_p50_ns / 1e3,
                tm.lateness_p99_ns / 1e3, tm.lateness_max_ns / 1e3);
    std::printf("           cycles %llu, catch-up steps %llu, dropped steps %llu\n",
                static_cast<unsigned long long>(tm.cycles), static_cast<unsigned long long>(tm.catch_up_steps),
                static_cast<unsigned long long>(tm.dropped_steps));
  }
  if (options_.screenshot) {
    const bool saved = screenshot().save(QString::fromStdString(options_.screenshot->string()), "PNG");
    std::printf("screenshot %s%s\n", options_.screenshot->c_str(), saved ? "" : ": could not be written");
  }
  std::fflush(stdout);
  close();
}

}  // namespace flightsim::window
