#include "fdm/vehicle.h"

#include "fdm/piston_engine.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fdm {

namespace {
std::vector<double> initial_contents(const std::vector<FuelTank>& tanks) {
  std::vector<double> kg;
  for (const auto& t : tanks) kg.push_back(t.initial_kg);
  return kg;
}

std::vector<Eigen::Matrix3d> skew_squared(const std::vector<FuelTank>& tanks) {
  std::vector<Eigen::Matrix3d> rr;
  for (const auto& t : tanks) rr.push_back(skew(t.cm_body_m) * skew(t.cm_body_m));
  return rr;
}
}  // namespace

Vehicle::Vehicle(std::string name, std::vector<MassElement> mass_elements,
                 std::vector<std::unique_ptr<ForceModel>> force_models, Limits limits, std::vector<FuelTank> tanks,
                 std::vector<Station> stations, LoadLimits load_limits, FlightControls flight_controls)
    : name_(std::move(name)),
      mass_elements_(std::move(mass_elements)),
      tanks_(std::move(tanks)),
      tank_skew2_(skew_squared(tanks_)),
      stations_(std::move(stations)),
      load_limits_(std::move(load_limits)),
      dry_(sums_of(mass_elements_, stations_)),
      mass_(mass_with_fuel(initial_contents(tanks_))),
      force_models_(std::make_move_iterator(force_models.begin()), std::make_move_iterator(force_models.end())),
      limits_(limits),
      flight_controls_(std::move(flight_controls)) {
  // Physical with the tanks empty and as loaded (mass_with_fuel does not check, for speed).
  (void)dry_.properties();
  (void)MassProperties::from_sums(mass_.mass_kg, mass_.first_moment_kgm, mass_.inertia_kgm2);
  for (const auto& m : force_models_) {
    const std::optional<double> reach = m->ground_reach_m();
    if (reach) ground_reach_m_ = std::max(ground_reach_m_, *reach);
    slices_.push_back(
        {continuous_count_, m->continuous_state_count(), discrete_count_, m->discrete_state_count(), reach.has_value()});
    continuous_count_ += m->continuous_state_count();
    discrete_count_ += m->discrete_state_count();
  }
  actuator_offset_ = discrete_count_;
  discrete_count_ += flight_controls_.state_count();
  if (continuous_count_ > static_cast<std::size_t>(kMaxComponentStates))
    throw std::invalid_argument("the vehicle's components have more than " + std::to_string(kMaxComponentStates) +
                                " continuous states");
}

MassProperties Vehicle::mass_with_fuel(std::span<const double> fuel_kg) const {
  MassSums sums = dry_;
  for (std::size_t i = 0; i < tanks_.size() && i < fuel_kg.size(); ++i)
    sums.add_point_mass(fuel_kg[i], tanks_[i].cm_body_m, tank_skew2_[i]);
  // The elements were checked when the vehicle was built; fuel only adds non-negative point
  // masses, which keep the generalized mass matrix positive definite.
  return sums.properties_unchecked();
}

MassSums Vehicle::sums_of(const std::vector<MassElement>& elements, const std::vector<Station>& stations) {
  MassSums sums;
  for (const auto& e : elements) sums.add(e);
  for (const auto& st : stations) sums.add_point_mass(st.mass_kg, st.cm_body_m);
  return sums;
}

Vehicle Vehicle::with_mass_elements(std::vector<MassElement> elements) const {
  Vehicle v = *this;
  v.mass_elements_ = std::move(elements);
  v.dry_ = sums_of(v.mass_elements_, v.stations_);
  v.mass_ = v.mass_with_fuel(initial_contents(v.tanks_));
  return v;
}

Vehicle Vehicle::with_total_mass(double mass_kg) const {
  std::vector<MassElement> elements = mass_elements_;
  MassElement adjustment;
  adjustment.name = "mass adjustment at the centre of mass";
  adjustment.mass_kg = mass_kg - mass_.mass_kg;
  adjustment.cm_body_m = mass_.cm_body_m();
  elements.push_back(adjustment);
  return with_mass_elements(std::move(elements));
}

double Vehicle::best_power_mixture(double density_kg_m3) const {
  for (const auto& m : force_models_)
    if (const auto mixture = m->best_power_mixture(density_kg_m3)) return *mixture;
  return PistonEngine::best_power_mixture(density_kg_m3);
}

ForcesMoments Vehicle::forces(const FlightConditions& c) const {
  ForcesMoments total;
  for (const auto& m : force_models_) total += m->compute(c);
  return total;
}

ForcesMoments Vehicle::forces(const FlightConditions& c, const ComponentStates& x, std::span<const double> d,
                              ComponentStates& x_dot) const {
  x_dot.setZero(static_cast<Eigen::Index>(continuous_count_));
  // The loop's bounds and arrays in locals: the virtual calls would make the compiler reload them
  // from the vectors on every pass. This loop runs ten times per evaluation.
  const std::size_t models = force_models_.size();
  const std::shared_ptr<const ForceModel>* model = force_models_.data();
  const Slice* slice = slices_.data();
  // In flight, the wheels and skids are not asked: each would give nothing (ground_reach_m()).
  const bool clear = clear_of_ground(c);
  ForcesMoments total;
  for (std::size_t i = 0; i < models; ++i) {
    if (clear && slice[i].ground_contact_only) continue;
    total += model[i]->compute_with_state(c, continuous_of(slice[i], x.data()), discrete_of(slice[i], d.data()),
                                          continuous_of(slice[i], x_dot.data()));
  }
  return total;
}

bool Vehicle::clear_of_ground(const FlightConditions& c) const {
  if (ground_reach_m_ == -std::numeric_limits<double>::infinity()) return false;  // no such model: nothing to skip
  return c.terrain == nullptr || c.position.height_m - ground_reach_m_ > c.terrain->highest_elevation_m();
}

void Vehicle::update(const FlightConditions& c, const ComponentStates& x, std::span<double> d, double dt_s) const {
  const std::size_t models = force_models_.size();
  const Slice* slice = slices_.data();
  for (std::size_t i = 0; i < models; ++i)
    force_models_[i]->update(c, continuous_of(slice[i], x.data()), discrete_of(slice[i], d.data()), dt_s);
}

void Vehicle::actuate(const Controls& pilot, std::span<double> discrete, double dt_s) const {
  if (discrete.size() > actuator_offset_) flight_controls_.advance(pilot, discrete.subspan(actuator_offset_), dt_s);
}

SurfaceDeflections Vehicle::surface_deflections(const Controls& positions) const {
  SurfaceDeflections d;
  for (const auto& m : force_models_) m->add_deflections(positions, d);
  return d;
}

double Vehicle::flap_travel_rad() const {
  double travel = 0.0;
  for (const auto& m : force_models_) travel = std::max(travel, m->flap_travel_rad());
  return travel;
}

ComponentReadings Vehicle::read(const FlightConditions& c, const ComponentStates& x, std::span<const double> d) const {
  const std::span<const double> xs(x.data(), static_cast<std::size_t>(x.size()));
  ComponentReadings readings;
  for (std::size_t i = 0; i < force_models_.size(); ++i) {
    const Slice& s = slices_[i];
    force_models_[i]->read(c, xs.subspan(s.continuous_offset, s.continuous_count),
                           d.subspan(s.discrete_offset, s.discrete_count), readings);
  }
  return readings;
}

double Vehicle::fuel_flow_kg_s(const FlightConditions& c, const ComponentStates& x, std::span<const double> d) const {
  double total = 0.0;  // summed in the components' order, as read() does
  const std::size_t models = force_models_.size();
  const Slice* slice = slices_.data();
  for (std::size_t i = 0; i < models; ++i)
    total += force_models_[i]->fuel_flow_kg_s(c, continuous_of(slice[i], x.data()), discrete_of(slice[i], d.data()));
  return total;
}

void Vehicle::initialize(ComponentStates& x, std::vector<double>& d, bool in_flight) const {
  x = ComponentStates::Zero(static_cast<Eigen::Index>(continuous_count_));
  d.assign(discrete_count_, 0.0);
  const std::span<double> xs(x.data(), continuous_count_);
  for (std::size_t i = 0; i < force_models_.size(); ++i) {
    const Slice& s = slices_[i];
    const std::span<double> xi = xs.subspan(s.continuous_offset, s.continuous_count);
    const std::span<double> di = std::span<double>(d).subspan(s.discrete_offset, s.discrete_count);
    if (in_flight)
      force_models_[i]->initialize_in_flight(xi, di);
    else
      force_models_[i]->initialize(xi, di);
  }
}

ComponentStates Vehicle::initial_continuous_states() const { return component_start(false).continuous; }
std::vector<double> Vehicle::initial_discrete_states() const { return component_start(false).discrete; }

Vehicle::ComponentStart Vehicle::component_start(bool in_flight) const {
  ComponentStart start;
  initialize(start.continuous, start.discrete, in_flight);
  return start;
}

}  // namespace fdm
