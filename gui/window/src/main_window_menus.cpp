// The main window's menus and dialogs.
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <tuple>

#include "flightsim/paths.h"
#include "flightsim/window/main_window.h"
#include "flightsim/window/new_flight_dialog.h"
#include "flightsim/window/scene_view.h"
#include "panels.h"
#ifdef FLIGHTSIM_HAVE_CONTROLS_DIALOG
#include "flightsim/controls/controls_dialog.h"
#endif

namespace flightsim::window {
namespace {

constexpr const char* kKeys =
    "<table cellspacing=4>"
    "<tr><td><b>Up / Down</b> (kp8 / kp2)</td><td>stick forward / back</td></tr>"
    "<tr><td><b>Left / Right</b> (kp4 / kp6)</td><td>ailerons</td></tr>"
    "<tr><td><b>kp0 / kp Enter</b></td><td>rudder left / right</td></tr>"
    "<tr><td><b>kp5</b></td><td>centre stick and rudder</td></tr>"
    "<tr><td><b>PageUp / PageDown</b> (kp9 / kp3)</td><td>throttle (R44: collective)</td></tr>"
    "<tr><td><b>Home / End</b> (kp7 / kp1)</td><td>trim nose down / up</td></tr>"
    "<tr><td><b>b</b>, <b>,</b> <b>.</b>, <b>Shift+B</b></td><td>brakes (held), left, right; parking brake</td></tr>"
    "<tr><td><b>f</b> or <b>]</b> / <b>Shift+F</b> or <b>[</b></td><td>flaps down / up a notch</td></tr>"
    "<tr><td><b>m / Shift+M</b></td><td>mixture leaner / richer</td></tr>"
    "<tr><td><b>s</b> (held)</td><td>starter (a new flight starts the engine by itself)</td></tr>"
    "<tr><td><b>v</b></td><td>next view</td></tr>"
    "<tr><td><b>a / Shift+A</b></td><td>time faster / slower</td></tr>"
    "<tr><td><b>P</b>, <b>Shift+Esc</b></td><td>pause, reset</td></tr>"
    "<tr><td><b>Ctrl+N</b>, <b>Ctrl+Q</b></td><td>new flight, quit</td></tr>"
    "<tr><td><b>Ctrl+1</b>, <b>Ctrl+2</b>, <b>Ctrl+3</b>, <b>Ctrl+4</b></td><td>cockpit, chase, orbit, tower view</td></tr>"
    "<tr><td><b>Ctrl+H</b>, <b>Ctrl+I</b>, <b>Ctrl+L</b>, <b>F11</b></td><td>HUD, instrument panel, live plots, full screen</td></tr>"
    "<tr><td>View &gt; Units</td><td>knots, feet, ft/min or km/h, metres, m/s</td></tr>"
    "<tr><td><b>Ctrl+R</b>, <b>Ctrl+O</b></td><td>record / stop, open a recording</td></tr>"
    "<tr><td><b>Ctrl+T</b></td><td>take control: fly on from the replayed moment</td></tr>"
    "<tr><td><b>F1</b></td><td>these keys</td></tr>"
    "<tr><td><b>Shift</b> + arrows (held), a stick's second hat</td><td>look around in the cockpit</td></tr>"
    "<tr><td>mouse drag, wheel</td><td>look around (cockpit), move the camera (orbit); zoom</td></tr>"
    "</table>";

}  // namespace

QAction* MainWindow::add_action(QMenu* menu, const char* name, const QString& text, const QKeySequence& keys,
                                std::function<void()> f) {
  QAction* a = menu->addAction(text);
  a->setObjectName(name);
  a->setShortcut(keys);
  a->setShortcutContext(Qt::WindowShortcut);
  connect(a, &QAction::triggered, this, [f = std::move(f)] { f(); });
  return a;
}

QAction* MainWindow::action(const char* name) const { return findChild<QAction*>(name); }

void MainWindow::build_menus() {
  build_flight_menu();
  build_view_menu();
  build_other_menus();
}

void MainWindow::build_flight_menu() {
  QMenu* m = menuBar()->addMenu("&Flight");
  add_action(m, "action_new_flight", "&New flight...", QKeySequence::New, [this] { new_flight_dialog(); });
  add_action(m, "action_pause", "&Pause / resume", QKeySequence(Qt::Key_P), [this] {
    if (session_) session_->toggle_pause();
    else if (player_) player_->playing() ? player_->pause() : player_->play();
  });
  add_action(m, "action_reset", "&Reset", QKeySequence(Qt::SHIFT | Qt::Key_Escape), [this] { reset_flight(); });
  QMenu* where = m->addMenu("Re&position");
  for (const char* rwy : {"09", "27"}) {
    FlightSetup ground;
    ground.runway = rwy;
    add_action(where, (std::string("action_reposition_runway_") + rwy).c_str(), QString("On runway %1").arg(rwy), {},
               [this, ground] { reposition(ground); });
    add_action(where, (std::string("action_reposition_final_") + rwy).c_str(),
               QString("On a 5 km final for runway %1, 1000 ft, 90 KCAS").arg(rwy), {},
               [this, rwy] { reposition(final_approach(setup_.aircraft, rwy)); });
  }
  QMenu* accel = m->addMenu("&Time acceleration");
  for (double f : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0})
    add_action(accel, "action_time_acceleration", QString("x%1").arg(f), {}, [this, f] {
      if (session_) session_->set_time_acceleration(f);
    });
  add_action(m, "action_start_engine", "Start the &engine", {}, [this] {
    autostart_ = true;
    if (session_) autostart_until_s_ = session_->runtime().snapshot().time_s + 10.0;
  });
  m->addSeparator();
  add_action(m, "action_quit", "&Quit", QKeySequence::Quit, [this] { close(); });
}

void MainWindow::build_view_menu() {
  QMenu* m = menuBar()->addMenu("&View");
  auto* group = new QActionGroup(this);
  const std::pair<scene::View, const char*> views[] = {
      {scene::View::Cockpit, "&Cockpit"}, {scene::View::Chase, "C&hase"}, {scene::View::Orbit, "&Orbit"},
      {scene::View::Tower, "&Tower"}};
  int n = 0;
  for (const auto& [v, text] : views) {
    QAction* a = add_action(m, (std::string("action_view_") + scene::view_name(v)).c_str(), text,
                            QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + n++)), [this, v] { view_->set_view(v); });
    a->setCheckable(true);
    a->setChecked(view_->view() == v);
    group->addAction(a);
  }
  connect(view_, &SceneView::view_changed, this, [this](scene::View v) {
    if (QAction* a = action((std::string("action_view_") + scene::view_name(v)).c_str())) a->setChecked(true);
  });
  m->addSeparator();
  QAction* hud = add_action(m, "action_hud", "&HUD", QKeySequence(Qt::CTRL | Qt::Key_H), [this] {
    view_->set_hud(!view_->hud());
  });
  hud->setCheckable(true);
  hud->setChecked(view_->hud());
  QAction* panel = panels_->panel_dock()->toggleViewAction();
  panel->setObjectName("action_panel");
  panel->setText("&Instrument panel");
  panel->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  m->addAction(panel);
  if (QDockWidget* plots = panels_->plot_dock()) {
    QAction* a = plots->toggleViewAction();
    a->setObjectName("action_plots");
    a->setText("&Live plots");
    a->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    m->addAction(a);
  }
  add_action(m, "action_full_screen", "&Full screen", QKeySequence(Qt::Key_F11),
             [this] { isFullScreen() ? showNormal() : showFullScreen(); });
  build_units_menu(m);
}

void MainWindow::build_units_menu(QMenu* view) {
  QMenu* m = view->addMenu("&Units");
  auto* group = new QActionGroup(this);
  const std::tuple<Units, const char*, const char*> choices[] = {
      {Units::Aviation, "action_units_aviation", "&Knots, feet, feet per minute"},
      {Units::Metric, "action_units_metric", "&Metric: km/h, metres, metres per second"}};
  for (const auto& [u, name, text] : choices) {
    QAction* a = add_action(m, name, text, {}, [this, u] { set_units(u); });
    a->setCheckable(true);
    a->setChecked(units_ == u);
    group->addAction(a);
  }
}

void MainWindow::build_other_menus() {
  QMenu* c = menuBar()->addMenu("&Controls");
  add_action(c, "action_controls", "&Joystick and keyboard...", {}, [this] { controls_dialog(); });
  QMenu* r = menuBar()->addMenu("&Recording");
  add_action(r, "action_record", "&Record / stop", QKeySequence(Qt::CTRL | Qt::Key_R), [this] { toggle_recording(); });
  add_action(r, "action_open_recording", "&Open a recording for replay...", QKeySequence::Open,
             [this] { open_replay_dialog(); });
  add_action(r, "action_take_control", "&Take control (fly on from the replay)", QKeySequence(Qt::CTRL | Qt::Key_T),
             [this] { take_control(); });
  add_action(r, "action_back_to_flight", "&Back to flying", {}, [this] { fly(setup_); });
  QMenu* h = menuBar()->addMenu("&Help");
  add_action(h, "action_keys", "&Keys", QKeySequence(Qt::Key_F1), [this] {
    auto* box = new QMessageBox(QMessageBox::Information, "Keys", kKeys, QMessageBox::Close, this);
    box->setObjectName("keys_box");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  });
  add_action(h, "action_about", "&About flightsim", {}, [this] {
    const QString sched = session_ ? QString::fromStdString(session_->scheduling()) : QString();
    auto* box = new QMessageBox(QMessageBox::Information, "About flightsim",
                                "<b>flightsim</b> — a desktop flight simulator whose flight dynamics are tested "
                                "against published references.<br><br>" + sched +
                                (view_->gl_error().isEmpty() ? QString() : "<br>Shader error: " + view_->gl_error()),
                                QMessageBox::Close, this);
    box->setObjectName("about_box");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  });
}

void MainWindow::new_flight_dialog() {
  auto* d = new NewFlightDialog(setup_, flyable_aircraft(data_dir_), data_dir_, this);
  d->setAttribute(Qt::WA_DeleteOnClose);
  connect(d, &QDialog::accepted, this, [this, d] { fly(d->setup()); });
  d->open();
}

void MainWindow::open_replay_dialog() {
  const QString dir = QString::fromStdString((paths::user_data_dir() / "recordings").string());
  auto* d = new QFileDialog(this, "Open a recording", dir, "Recordings (*.flrec);;All files (*)");
  d->setObjectName("open_recording_dialog");
  d->setAttribute(Qt::WA_DeleteOnClose);
  d->setFileMode(QFileDialog::ExistingFile);
  connect(d, &QFileDialog::fileSelected, this, [this](const QString& f) { open_replay(f.toStdString()); });
  d->open();
}

void MainWindow::controls_dialog() {
#ifdef FLIGHTSIM_HAVE_CONTROLS_DIALOG
  if (session_ && session_->input()) {
    auto* d = new controls::ControlsDialog(*session_->input(), this);
    d->setObjectName("controls_dialog");
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->open();
    return;
  }
  tell("Controls", session_ ? QString::fromStdString("No input: " + session_->input_error())
                                                      : QString("The controls are for flying, not for a replay."));
#else
  tell("Controls", "This build has no controls dialog (gui/controls).");
#endif
}

}  // namespace flightsim::window
