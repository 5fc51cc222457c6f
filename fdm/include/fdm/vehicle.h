#pragma once
// A vehicle is data: its mass elements and the force models built from its file.
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fdm/flight_controls.h"
#include "fdm/force_model.h"
#include "fdm/loading.h"
#include "fdm/mass.h"

namespace fdm {

/// Structural and speed limits; exceeding one is reported as an event (not enforced).
struct Limits {
  std::optional<double> max_load_factor;       // positive g limit, body -z
  std::optional<double> min_load_factor;       // negative g limit
  std::optional<double> never_exceed_ias_mps;  // V_NE, indicated
  std::optional<double> max_touchdown_sink_mps;  // sink rate the gear absorbs; beyond it a landing is a crash
};

/// A fuel tank: a variable point mass (spec 2.7) at the tank's centre.
struct FuelTank {
  std::string name;
  Eigen::Vector3d cm_body_m = Eigen::Vector3d::Zero();
  double capacity_kg = 0.0;
  double initial_kg = 0.0;  // the loading the vehicle starts with
};

class Vehicle {
 public:
  Vehicle(std::string name, std::vector<MassElement> mass_elements,
          std::vector<std::unique_ptr<ForceModel>> force_models, Limits limits = {},
          std::vector<FuelTank> tanks = {}, std::vector<Station> stations = {}, LoadLimits load_limits = {},
          FlightControls flight_controls = {});

  const std::string& name() const { return name_; }
  /// With the tanks at their initial contents.
  const MassProperties& mass() const { return mass_; }
  /// With the tanks holding fuel_kg[i] (one per tank). No allocation.
  MassProperties mass_with_fuel(std::span<const double> fuel_kg) const;
  const std::vector<FuelTank>& fuel_tanks() const { return tanks_; }
  const std::vector<MassElement>& mass_elements() const { return mass_elements_; }
  const Limits& limits() const { return limits_; }
  /// Seats and baggage areas, at the masses the vehicle is loaded with.
  const std::vector<Station>& stations() const { return stations_; }
  const LoadLimits& load_limits() const { return load_limits_; }
  /// Loaded as asked (fuel_tanks()[i].initial_kg becomes the tank's start): throws LoadingError
  /// for a name the vehicle lacks or a mass beyond a station's, a tank's, the total's or the
  /// centre-of-mass envelope's limit (fdm/src/loading.cpp).
  Vehicle with_loading(const Loading& loading) const;
  /// The same vehicle with other mass elements (another loading); the components are shared.
  Vehicle with_mass_elements(std::vector<MassElement> elements) const;
  /// Loaded to a total mass: the difference as a point mass at the centre of mass, so that the
  /// centre of mass and the inertia about it stay as they are (a test weight, the handbook's).
  Vehicle with_total_mass(double mass_kg) const;

  /// Sum of all force models (gravity excluded) for a vehicle whose components keep no state. Pure.
  ForcesMoments forces(const FlightConditions& c) const;
  /// The same with the components' states; writes the derivatives of the continuous ones. Pure.
  ForcesMoments forces(const FlightConditions& c, const ComponentStates& continuous, std::span<const double> discrete,
                       ComponentStates& continuous_dot) const;
  /// Once per step after RK4: the components advance their discrete states.
  void update(const FlightConditions& c, const ComponentStates& continuous, std::span<double> discrete,
              double dt_s) const;

  /// The path from the pilot's inputs to the surfaces (gearing and actuators).
  const FlightControls& flight_controls() const { return flight_controls_; }
  /// The surfaces' positions (the Controls the components read) for the pilot's inputs and the
  /// discrete states: the actuated ones where their actuators are. Pure.
  Controls surface_positions(const Controls& pilot, std::span<const double> discrete) const {
    return flight_controls_.positions(pilot, actuator_states(discrete));
  }
  /// Once per step, before RK4: the actuators move toward the pilot's inputs.
  void actuate(const Controls& pilot, std::span<double> discrete, double dt_s) const;
  /// The control surfaces' deflections at these positions (ForceModel::add_deflections).
  SurfaceDeflections surface_deflections(const Controls& positions) const;

  /// The flaps' full travel (the largest of the components'), 0 without flaps: the deflection at
  /// Controls::flaps = 1.
  double flap_travel_rad() const;
  /// The mixture setting of best power at this density: its first engine's, or (2.215)'s with the
  /// spec's carburettor when no component says.
  double best_power_mixture(double density_kg_m3) const;
  /// What the components show on the panel at this state.
  ComponentReadings read(const FlightConditions& c, const ComponentStates& continuous,
                         std::span<const double> discrete) const;
  /// The components' fuel flow at this state [kg/s]: read(...).fuel_flow_kg_s, alone (the fuel
  /// burn asks for it once per step).
  double fuel_flow_kg_s(const FlightConditions& c, const ComponentStates& continuous,
                        std::span<const double> discrete) const;
  /// Sizes of all the components' states (the actuators' last among the discrete ones), and
  /// their initial values.
  std::size_t continuous_state_count() const { return continuous_count_; }
  std::size_t discrete_state_count() const { return discrete_count_; }
  ComponentStates initial_continuous_states() const;
  std::vector<double> initial_discrete_states() const;
  /// Both, for a start on the ground or at rest (false) or in steady flight (true: engines
  /// running, see ForceModel::initialize_in_flight).
  struct ComponentStart {
    ComponentStates continuous;
    std::vector<double> discrete;
  };
  ComponentStart component_start(bool in_flight) const;

 private:
  std::string name_;
  std::vector<MassElement> mass_elements_;
  std::vector<FuelTank> tanks_;
  std::vector<Eigen::Matrix3d> tank_skew2_;  // skew(r) * skew(r) of each tank's centre, for mass_with_fuel
  std::vector<Station> stations_;
  LoadLimits load_limits_;
  MassSums dry_;  // the elements and the stations, without the fuel
  MassProperties mass_;
  std::vector<std::shared_ptr<const ForceModel>> force_models_;  // immutable: shared by loadings
  Limits limits_;
  FlightControls flight_controls_;
  std::size_t actuator_offset_ = 0;  // where the actuators' states start among the discrete ones
  std::span<const double> actuator_states(std::span<const double> discrete) const {
    return discrete.size() > actuator_offset_ ? discrete.subspan(actuator_offset_) : std::span<const double>();
  }
  void initialize(ComponentStates& x, std::vector<double>& d, bool in_flight) const;
  static MassSums sums_of(const std::vector<MassElement>& elements, const std::vector<Station>& stations);

  // Where each model's states start in the vehicle's state vectors.
  struct Slice {
    std::size_t continuous_offset, continuous_count, discrete_offset, discrete_count;
    bool ground_contact_only;  // ForceModel::ground_reach_m(): skipped while clear of the ground
  };
  std::vector<Slice> slices_;
  // The deepest ground_reach_m() of the models (-inf without any): above the highest ground by
  // more than it, none of them can touch it.
  double ground_reach_m_ = -std::numeric_limits<double>::infinity();
  bool clear_of_ground(const FlightConditions& c) const;
  // A model's slices of the vehicle's state vectors, by pointer and count: what subspan(offset,
  // count) gives, without its dynamic-extent test (the hot loops take them ten times per evaluation).
  template <class T>
  static std::span<T> continuous_of(const Slice& s, T* x) {
    return {x + s.continuous_offset, s.continuous_count};
  }
  template <class T>
  static std::span<T> discrete_of(const Slice& s, T* d) {
    return {d + s.discrete_offset, s.discrete_count};
  }
  std::size_t continuous_count_ = 0, discrete_count_ = 0;
};

}  // namespace fdm
