#include "window_fixture.h"

#include <cmath>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

#include "flightsim/window/run_window.h"

namespace flightsim::test {

bool wait_until(const std::function<bool()>& done, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeout_ms) return false;
    QTest::qWait(20);
  }
  return true;
}

RegionStats stats(const QImage& img, const QRect& r) {
  RegionStats s;
  double sum_l = 0, sum_l2 = 0;
  int n = 0, blue = 0, ground = 0;
  for (int y = r.top(); y <= r.bottom(); y += 2)
    for (int x = r.left(); x <= r.right(); x += 2) {
      const QRgb p = img.pixel(x, y);
      const int R = qRed(p), G = qGreen(p), B = qBlue(p);
      s.r += R;
      s.g += G;
      s.b += B;
      const double l = 0.299 * R + 0.587 * G + 0.114 * B;
      sum_l += l;
      sum_l2 += l * l;
      blue += B > R + 25 && B > G;
      ground += G >= B + 10 || R > B + 25;
      ++n;
    }
  s.r /= n;
  s.g /= n;
  s.b /= n;
  s.luma_sd = std::sqrt(std::max(0.0, sum_l2 / n - (sum_l / n) * (sum_l / n)));
  s.blue_fraction = static_cast<double>(blue) / n;
  s.ground_fraction = static_cast<double>(ground) / n;
  return s;
}

void WindowTest::SetUp() {
  if (QGuiApplication::platformName() != "xcb")
    GTEST_SKIP() << "the GL view needs the xcb platform (run under xvfb-run), not '"
                 << QGuiApplication::platformName().toStdString() << "'";
  QSettings settings;  // test mode: ~/.qttest, never the user's settings
  settings.clear();
  // The input thread's mappings: a file of the test's own, never the user's.
  settings.setValue("input/mapping_file", QDir::temp().filePath("flightsim_window_tests_input.xml"));
}

void WindowTest::TearDown() {
  window_.reset();
  QSettings().clear();
}

window::MainWindow& WindowTest::open(window::WindowOptions options) {
  options.width = 1280;
  options.height = 720;
  options.explicit_size = true;
  window_ = std::make_unique<window::MainWindow>(options);
  window_->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  return *window_;
}

}  // namespace flightsim::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (!qEnvironmentVariableIsSet("DISPLAY") && !qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");  // no X: the tests skip instead of aborting
  QStandardPaths::setTestModeEnabled(true);  // settings, flights and recordings under ~/.qttest
  flightsim::window::set_default_gl_format();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("flightsim-tests");
  QApplication::setApplicationName("window_tests");
  return RUN_ALL_TESTS();
}
