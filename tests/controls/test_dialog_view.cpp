// What the user sees: the keyboard page lists FlightGear's keys from the keyboard logic itself,
// and the dialog rendered to a PNG (controls_dialog*.png in the build tree, to look at) with a
// deflected stick, whose mapped bar is checked pixel by pixel so a blank image fails.
#include <QImage>
#include <QTabWidget>
#include <QTableWidget>

#include "dialog_fixture.h"

namespace {

using flightsim::test::DialogTest;
using flightsim::test::VirtualDevice;

class DialogView : public DialogTest {};

QString png(const char* name) { return QStringLiteral(FLIGHTSIM_CONTROLS_PNG_DIR "/") + QLatin1String(name); }

QString keys_of(QTableWidget* t, const QString& action) {
  for (int r = 0; r < t->rowCount(); ++r)
    if (t->item(r, 0)->text() == action) return t->item(r, 1)->text();
  return {};
}

TEST_F(DialogView, TheKeyboardPageListsFlightGearsKeys) {
  open();
  auto* keys = widget<QTableWidget>(QStringLiteral("keys"));
  ASSERT_NE(keys, nullptr);
  EXPECT_EQ(keys_of(keys, "Nose down"), "Up, Keypad 8");
  EXPECT_EQ(keys_of(keys, "Flaps down"), "], F");
  EXPECT_EQ(keys_of(keys, "Flaps up"), "[, Shift+F");
  EXPECT_EQ(keys_of(keys, "Parking brake"), "Shift+B");
  EXPECT_EQ(keys_of(keys, "Record start / stop"), "Ctrl+R");
  EXPECT_EQ(keys_of(keys, "Reset"), "Shift+Esc");
  EXPECT_EQ(keys_of(keys, "Throttle up"), "Page Up, Keypad 9");
}

TEST_F(DialogView, AHelicoptersKeyboardPageListsTheCollectiveKeys) {
  open(flightsim::input::LeverKeys::Collective);  // the R44's input thread
  auto* keys = widget<QTableWidget>(QStringLiteral("keys"));
  ASSERT_NE(keys, nullptr);
  EXPECT_EQ(keys_of(keys, "Collective up"), "Page Up, Keypad 9");
  EXPECT_EQ(keys_of(keys, "Collective down"), "Page Down, Keypad 3");
  EXPECT_EQ(keys_of(keys, "Throttle up"), "");  // no key moves the twist grip
}

TEST_F(DialogView, RendersWithTheLiveBarFilledToTheMappedValue) {
  VirtualDevice stick(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 4, 8, 1, "Saitek-like Flight Stick");
  stick.axis(0, 12000);
  stick.axis(1, -24000);
  stick.axis(3, -16000);
  stick.button(0, true);
  open();
  ASSERT_TRUE(wait_for_devices(1));
  ASSERT_TRUE(wait_for_raw("pitch", -24000));
  ASSERT_TRUE(wait_for_raw("roll", 12000));
  click(QStringLiteral("axis.yaw.calibrate"));  // show a calibration in progress in the picture
  QApplication::processEvents();
  ASSERT_TRUE(dialog->grab().save(png("controls_dialog.png")));
  auto* tabs = widget<QTabWidget>(QStringLiteral("tabs"));
  for (int i : {1, 2}) {  // the buttons and the keyboard pages
    tabs->setCurrentIndex(i);
    ASSERT_TRUE(dialog->grab().save(png(i == 1 ? "controls_dialog_buttons.png" : "controls_dialog_keys.png")));
  }
  tabs->setCurrentIndex(0);

  // The pitch bar is centred: filled from the middle to the left by |mapped| of its half width.
  QWidget* bar = widget(QStringLiteral("axis.pitch.mapped"));
  const double v = value(QStringLiteral("axis.pitch.mapped"));
  ASSERT_LT(v, -0.5);
  const QImage img = bar->grab().toImage();
  const QColor fill = bar->palette().color(QPalette::Highlight);
  const QColor base = bar->palette().color(QPalette::Base);
  const int y = img.height() / 4;  // above the value's text
  const double mid = img.width() / 2.0, end = mid + v * img.width() / 2.0;
  // A few pixels away from the edges: anti-aliasing and the frame.
  EXPECT_EQ(img.pixelColor(int(mid - 3), y), fill);
  EXPECT_EQ(img.pixelColor(int(end + 3), y), fill);
  EXPECT_EQ(img.pixelColor(int(end - 3), y), base);
  EXPECT_EQ(img.pixelColor(int(mid + 3), y), base);
}

}  // namespace
