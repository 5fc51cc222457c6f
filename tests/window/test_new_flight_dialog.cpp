// The new-flight dialog's weight and fuel, at the dialog's level: a loading beyond one of the
// aircraft's limits shows the FDM library's own message (Vehicle::with_loading's LoadingError) in
// red and disables OK; bringing it back within the limits hides the message and enables OK.
#include <string>

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>

#include "fdm/loading.h"
#include "fdm/vehicle_reader.h"
#include "flightsim/paths.h"
#include "flightsim/window/flight_setup.h"
#include "flightsim/window/new_flight_dialog.h"

namespace flightsim::test {
namespace {

// The message the library itself gives for a loading (empty when it accepts it).
std::string library_message(const std::string& aircraft, const fdm::Loading& loading) {
  const auto vehicle = fdm::load_vehicle(window::vehicle_file(paths::find_resources().data_dir(), aircraft));
  try {
    (void)vehicle->with_loading(loading);
  } catch (const fdm::LoadingError& e) {
    return e.what();
  }
  return {};
}

// Pixels of the label's text that are clearly red: red well above green and blue.
int red_pixels(QLabel& label) {
  const QImage img = label.grab().toImage();
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QColor c = img.pixelColor(x, y);
      n += c.red() > 110 && c.red() > c.green() + 60 && c.red() > c.blue() + 60;
    }
  return n;
}

struct Dialog {
  window::NewFlightDialog d{window::FlightSetup{}, {"c172", "r44"}, paths::find_resources().data_dir()};
  QPushButton* ok = d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
  QLabel* error = d.findChild<QLabel*>("loading_error");
  QLabel* total = d.findChild<QLabel*>("loading_total");
  Dialog() {
    d.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&d));
  }
};

TEST(NewFlightDialog, ABaggageOverItsPlacardShowsTheLibrarysMessageInRedAndDisablesOk) {
  Dialog dlg;
  ASSERT_NE(dlg.ok, nullptr);
  ASSERT_NE(dlg.error, nullptr);
  auto* baggage = dlg.d.findChild<QDoubleSpinBox*>("station.baggage");
  ASSERT_NE(baggage, nullptr);
  // The C172's default loading is within its limits.
  EXPECT_TRUE(dlg.ok->isEnabled());
  EXPECT_FALSE(dlg.error->isVisible());
  EXPECT_TRUE(dlg.total->text().contains(" kg (")) << dlg.total->text().toStdString();

  baggage->setValue(80.0);  // kg, over the 172P's 120 lb (54.4 kg) baggage placard
  const std::string expected = library_message("c172", dlg.d.setup().loading);
  ASSERT_FALSE(expected.empty()) << "the library accepts 80 kg of baggage";
  EXPECT_EQ(dlg.error->text().toStdString(), expected);
  EXPECT_TRUE(dlg.error->isVisible());
  EXPECT_FALSE(dlg.ok->isEnabled());
  EXPECT_GT(red_pixels(*dlg.error), 40) << "the message is not drawn in red";

  baggage->setValue(20.0);  // within the placard
  EXPECT_EQ(library_message("c172", dlg.d.setup().loading), "");
  EXPECT_TRUE(dlg.ok->isEnabled());
  EXPECT_FALSE(dlg.error->isVisible());
  EXPECT_TRUE(dlg.total->text().contains(" kg (")) << dlg.total->text().toStdString();
}

TEST(NewFlightDialog, FuelBeyondATanksCapacityIsRefusedWithTheLibrarysMessage) {
  Dialog dlg;
  auto* left = dlg.d.findChild<QDoubleSpinBox*>("fuel.left");
  ASSERT_NE(left, nullptr);
  left->setValue(left->maximum());  // one and a half times the tank's capacity
  const std::string expected = library_message("c172", dlg.d.setup().loading);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(dlg.error->text().toStdString(), expected);
  EXPECT_FALSE(dlg.ok->isEnabled());
  EXPECT_GT(red_pixels(*dlg.error), 40);
  left->setValue(40.0);  // kg, under the 185 lb (84 kg) capacity
  EXPECT_TRUE(dlg.ok->isEnabled());
  EXPECT_FALSE(dlg.error->isVisible());
}

}  // namespace
}  // namespace flightsim::test
