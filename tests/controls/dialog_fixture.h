#pragma once
// A controls dialog over a real input thread, with a private mapping file, and the helpers the
// tests use to find its widgets by name and to wait for the input thread. Nothing asserts time:
// each wait polls for an effect with a generous timeout that only matters when it never comes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QAbstractButton>
#include <QApplication>
#include <QTableWidget>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <thread>

#include "flightsim/controls/controls_dialog.h"
#include "flightsim/input/input_thread.h"
#include "virtual_device.h"

namespace flightsim::test {

namespace fs = std::filesystem;

class DialogTest : public ::testing::Test {
 protected:
  DialogTest() {
    dir = fs::temp_directory_path() / ("flightsim-controls-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    file = dir / "input.xml";
  }
  ~DialogTest() override {
    dialog.reset();
    if (input) input->stop();
    fs::remove_all(dir);
  }

  void open(input::LeverKeys levers = input::LeverKeys::Throttle) {
    input::InputConfig c;
    c.mapping_file = file;
    c.levers = levers;
    input = std::make_unique<input::InputThread>(c);
    input->start();
    dialog = std::make_unique<controls::ControlsDialog>(*input);
    dialog->show();
  }

  /// Runs the dialog's events (its timer) until `done`, or fails after 10 s.
  bool wait_for(const std::function<bool()>& done) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (true) {
      QApplication::processEvents();
      dialog->refresh();
      if (done()) return true;
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

  template <class W = QWidget>
  W* widget(const QString& name) {
    W* w = dialog->findChild<W*>(name);
    if (!w) ADD_FAILURE() << "no widget " << name.toStdString();
    return w;
  }
  double value(const QString& bar) { return widget(bar)->property("value").toDouble(); }
  QString text(const QString& name) { return widget(name)->property("text").toString(); }
  void click(const QString& button) { widget<QAbstractButton>(button)->click(); }
  QTableWidget* devices() { return widget<QTableWidget>(QStringLiteral("devices")); }
  /// Waits until the dialog lists `n` devices.
  bool wait_for_devices(int n) { return wait_for([&] { return devices()->rowCount() == n; }); }
  /// Waits until the dialog's raw bar of `action` shows `raw`.
  bool wait_for_raw(const char* action, int raw) {
    return wait_for([&] { return value(QStringLiteral("axis.%1.raw").arg(action)) == raw / 32768.0; });
  }

  std::string file_text() const {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir, file;
  SdlJoysticks sdl;
  std::unique_ptr<input::InputThread> input;
  std::unique_ptr<controls::ControlsDialog> dialog;
};

}  // namespace flightsim::test
