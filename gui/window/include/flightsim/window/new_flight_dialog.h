#pragma once
// Flight > New flight: aircraft (the folders of data/aircraft that have a panel), start on a
// runway or in the air on final at an altitude and airspeed, weight and fuel (each seat, baggage
// area and tank of the aircraft, with the total mass and the centre of mass; a loading outside
// the aircraft's limits is refused with the FDM's message), date and time of day.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <QDialog>

#include "fdm/vehicle.h"
#include "flightsim/window/flight_setup.h"

class QComboBox;
class QDateTimeEdit;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;

namespace flightsim::window {

class NewFlightDialog : public QDialog {
  Q_OBJECT

 public:
  NewFlightDialog(const FlightSetup& current, const std::vector<std::string>& aircraft,
                  const std::filesystem::path& data_dir, QWidget* parent = nullptr);
  FlightSetup setup() const;

 private:
  void update_enabled();
  /// The weight-and-fuel rows of the chosen aircraft, from `loading` where it names them.
  void build_loading(const fdm::Loading& loading);
  void check_loading();
  fdm::Loading loading() const;

  FlightSetup base_;
  std::filesystem::path data_dir_;
  std::shared_ptr<const fdm::Vehicle> vehicle_;  // the chosen aircraft, empty when its file is bad
  QComboBox *aircraft_, *start_, *runway_;
  QDoubleSpinBox *distance_, *height_ft_, *speed_kt_;
  QFormLayout* load_form_;
  std::vector<std::pair<std::string, QDoubleSpinBox*>> stations_, tanks_;
  QLabel *total_ = nullptr, *load_error_ = nullptr;
  QPushButton* ok_;
  QDateTimeEdit* when_;
};

}  // namespace flightsim::window
