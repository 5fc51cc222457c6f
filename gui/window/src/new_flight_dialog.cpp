#include "flightsim/window/new_flight_dialog.h"

#include <cmath>

#include <QComboBox>
#include <QDateTimeEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>

#include "fdm/vehicle_reader.h"
#include "flightsim/window/loading_check.h"

namespace flightsim::window {
namespace {

constexpr double kFoot = 0.3048, kKnot = 0.514444, kPound = 0.45359237;
constexpr double kAnyStation = 300.0;  // kg: the spin box's top for a seat without a placard

QDoubleSpinBox* spin(double lo, double hi, double value, const char* suffix, const QString& name, QWidget* parent) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(0);
  s->setValue(value);
  s->setSuffix(suffix);
  s->setObjectName(name);
  return s;
}

// "left_passenger" -> "Left passenger".
QString label_of(const std::string& name) {
  QString s = QString::fromStdString(name).replace('_', ' ');
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

double mass_in(const std::vector<std::pair<std::string, double>>& named, const std::string& name, double fallback) {
  for (const auto& [n, kg] : named)
    if (n == name) return kg;
  return fallback;
}

}  // namespace

NewFlightDialog::NewFlightDialog(const FlightSetup& current, const std::vector<std::string>& aircraft,
                                 const std::filesystem::path& data_dir, QWidget* parent)
    : QDialog(parent), base_(current), data_dir_(data_dir) {
  setWindowTitle("New flight");
  setObjectName("new_flight_dialog");
  auto* form = new QFormLayout(this);
  aircraft_ = new QComboBox(this);
  aircraft_->setObjectName("aircraft");
  for (const auto& a : aircraft) aircraft_->addItem(QString::fromStdString(a));
  aircraft_->setCurrentText(QString::fromStdString(current.aircraft));
  start_ = new QComboBox(this);
  start_->setObjectName("start");
  start_->addItems({"On the runway, ready for take-off", "In the air, on final"});
  start_->setCurrentIndex(current.start == FlightSetup::Start::Air ? 1 : 0);
  runway_ = new QComboBox(this);
  runway_->addItems({"09", "27"});
  runway_->setCurrentText(QString::fromStdString(current.runway));
  distance_ = spin(0, 30000, current.distance_m, " m", "distance", this);
  height_ft_ = spin(100, 15000, std::round(current.height_m / kFoot), " ft above the field", "height", this);
  speed_kt_ = spin(40, 160, std::round(current.airspeed_cas_mps / kKnot), " KCAS", "airspeed", this);
  when_ = new QDateTimeEdit(this);
  when_->setDisplayFormat("d MMMM, HH:mm");
  when_->setDate(QDate(2026, 1, 1).addDays(current.day_of_year - 1));
  when_->setTime(QTime(0, 0).addSecs(static_cast<int>(current.local_time_h * 3600.0)));
  auto* load_box = new QGroupBox("Weight and fuel", this);
  load_form_ = new QFormLayout(load_box);

  form->addRow("Aircraft", aircraft_);
  form->addRow("Start", start_);
  form->addRow("Runway", runway_);
  form->addRow("Distance from the threshold", distance_);
  form->addRow("Altitude", height_ft_);
  form->addRow("Airspeed", speed_kt_);
  form->addRow(load_box);
  form->addRow("Date and local time", when_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(start_, &QComboBox::currentIndexChanged, this, [this] { update_enabled(); });
  connect(aircraft_, &QComboBox::currentTextChanged, this, [this] { build_loading({}); });
  build_loading(current.loading);
  update_enabled();
}

void NewFlightDialog::update_enabled() {
  const bool air = start_->currentIndex() == 1;
  height_ft_->setEnabled(air);
  speed_kt_->setEnabled(air);
  if (air && distance_->value() < 1000) distance_->setValue(5000);
  if (!air && distance_->value() > 1000) distance_->setValue(10);
}

void NewFlightDialog::build_loading(const fdm::Loading& loading) {
  while (load_form_->rowCount() > 0) load_form_->removeRow(0);  // deletes the old rows' widgets
  stations_.clear();
  tanks_.clear();
  total_ = new QLabel(this);
  total_->setObjectName("loading_total");
  load_error_ = new QLabel(this);
  load_error_->setObjectName("loading_error");
  load_error_->setWordWrap(true);
  load_error_->setStyleSheet("color: #b00;");
  try {
    vehicle_ = fdm::load_vehicle(vehicle_file(data_dir_, aircraft_->currentText().toStdString()));
  } catch (const std::exception& e) {
    vehicle_.reset();
    load_form_->addRow(load_error_);
    load_error_->setText(QString::fromUtf8(e.what()));
    ok_->setEnabled(false);
    return;
  }
  for (const fdm::Station& st : vehicle_->stations()) {
    const double kg = mass_in(loading.station_mass_kg, st.name, st.mass_kg);
    // The spin box goes beyond a placard, so that the FDM's check is what refuses it.
    const double top = st.max_mass_kg ? std::max(*st.max_mass_kg * 2.0, 50.0) : kAnyStation;
    auto* s = spin(0, top, kg, " kg", QString::fromStdString("station." + st.name), this);
    if (st.max_mass_kg) s->setToolTip(QString("Placard: %1 kg").arg(*st.max_mass_kg, 0, 'f', 0));
    load_form_->addRow(label_of(st.name), s);
    stations_.emplace_back(st.name, s);
  }
  for (const fdm::FuelTank& t : vehicle_->fuel_tanks()) {
    const double kg = mass_in(loading.fuel_mass_kg, t.name, t.initial_kg);
    auto* s = spin(0, t.capacity_kg * 1.5, kg, " kg", QString::fromStdString("fuel." + t.name), this);
    s->setToolTip(QString("Capacity: %1 kg").arg(t.capacity_kg, 0, 'f', 0));
    load_form_->addRow("Fuel, " + label_of(t.name).toLower() + " tank", s);
    tanks_.emplace_back(t.name, s);
  }
  load_form_->addRow("Total", total_);
  load_form_->addRow(load_error_);
  for (auto* list : {&stations_, &tanks_})
    for (const auto& entry : *list)
      connect(entry.second, &QDoubleSpinBox::valueChanged, this, [this] { check_loading(); });
  check_loading();
}

fdm::Loading NewFlightDialog::loading() const {
  fdm::Loading l;
  for (const auto& [name, s] : stations_) l.station_mass_kg.emplace_back(name, s->value());
  for (const auto& [name, s] : tanks_) l.fuel_mass_kg.emplace_back(name, s->value());
  return l;
}

// The FDM's own check (Vehicle::with_loading): OK is refused with its message.
void NewFlightDialog::check_loading() {
  if (!vehicle_) return;
  const LoadingCheck c = window::check_loading(*vehicle_, loading());
  ok_->setEnabled(c.ok());
  load_error_->setText(QString::fromStdString(c.error));
  load_error_->setVisible(!c.ok());
  if (!c.ok()) {
    total_->setText("—");
    return;
  }
  QString text = QString("%1 kg (%2 lb), centre of mass %3 m").arg(c.mass_kg, 0, 'f', 0).arg(c.mass_kg / kPound, 0, 'f', 0)
                     .arg(c.cg_x_m, 0, 'f', 3);
  if (c.cg_limits_x_m)
    text += QString(" (limits %1 to %2)").arg(c.cg_limits_x_m->first, 0, 'f', 3).arg(c.cg_limits_x_m->second, 0, 'f', 3);
  total_->setText(text);
}

FlightSetup NewFlightDialog::setup() const {
  FlightSetup s = base_;
  s.aircraft = aircraft_->currentText().toStdString();
  s.start = start_->currentIndex() == 1 ? FlightSetup::Start::Air : FlightSetup::Start::Runway;
  s.runway = runway_->currentText().toStdString();
  s.distance_m = distance_->value();
  s.height_m = height_ft_->value() * kFoot;
  s.airspeed_cas_mps = speed_kt_->value() * kKnot;
  s.loading = loading();
  s.total_mass_kg.reset();  // the stations and tanks say the weight
  s.day_of_year = when_->date().dayOfYear();
  s.local_time_h = when_->time().msecsSinceStartOfDay() / 3.6e6;
  return s;
}

}  // namespace flightsim::window
