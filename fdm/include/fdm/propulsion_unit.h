#pragma once
// A piston engine driving a fixed-pitch propeller (spec 2.8): one ForceModel.
//
// State: the shaft speed omega [rad/s] is a continuous state integrated with the rigid body,
//   J omega_dot = Q_engine(omega) - Q_propeller(omega, V) / gear_ratio   (referred to the engine)
// and whether the engine runs is a discrete state, decided once per step (update): it catches when
// the magnetos are on, the mixture burns (F_p > 0) and the shaft turns faster than the catch
// speed; it stops when the magnetos are off, the mixture no longer burns, or the shaft slows below
// the stall speed.
// On the airframe: the thrust along the shaft axis at the propeller hub, the reaction of the
// engine torque (the engine pushes the shaft one way and the airframe the other; in steady
// running this equals the propeller torque), and the gyroscopic moment of the spinning shaft,
// -omega_body x H with H = J_prop omega_prop along the axis.
#include <Eigen/Core>

#include "fdm/force_model.h"
#include "fdm/piston_engine.h"
#include "fdm/propeller.h"

namespace fdm {

struct PropulsionUnitParameters {
  Eigen::Vector3d hub_body_m = Eigen::Vector3d::Zero();       // where the thrust acts
  Eigen::Vector3d axis_body = Eigen::Vector3d::UnitX();       // unit, thrust direction
  double rotation_sense = 1.0;  // +1: clockwise seen from behind (angular velocity along +axis)
  double gear_ratio = 1.0;      // engine speed / propeller speed
  double shaft_inertia_kgm2 = 0.0;  // engine and propeller, referred to the engine shaft
  double propeller_inertia_kgm2 = 0.0;  // the propeller alone, for the gyroscopic moment
  double catch_omega_rad_s = 0.0;   // the engine starts firing above this speed
  double stall_omega_rad_s = 0.0;   // and stops below this one
  double initial_omega_rad_s = 0.0;
  bool initially_running = false;
};

class PropulsionUnit final : public ForceModel {
 public:
  /// throws std::invalid_argument for a non-positive inertia or gear ratio, or a zero axis.
  PropulsionUnit(PistonEngine engine, FixedPitchPropeller propeller, PropulsionUnitParameters p);

  std::size_t continuous_state_count() const override { return 1; }  // omega_engine
  std::size_t discrete_state_count() const override { return 1; }    // running (0 or 1)
  void initialize(std::span<double> continuous, std::span<double> discrete) const override;
  /// Running at 85 % of the engine's rated speed.
  void initialize_in_flight(std::span<double> continuous, std::span<double> discrete) const override;
  ForcesMoments compute_with_state(const FlightConditions& c, std::span<const double> continuous,
                                   std::span<const double> discrete, std::span<double> continuous_dot) const override;
  void update(const FlightConditions& c, std::span<const double> continuous, std::span<double> discrete,
              double dt_s) const override;

  void read(const FlightConditions& c, std::span<const double> continuous, std::span<const double> discrete,
            ComponentReadings& readings) const override;
  double fuel_flow_kg_s(const FlightConditions& c, std::span<const double> continuous,
                        std::span<const double> discrete) const override;
  std::optional<double> best_power_mixture(double density_kg_m3) const override {
    return engine_.best_power_mixture_of(density_kg_m3);
  }
  /// What the engine and the propeller do at this state (for instruments and tests).
  struct Output {
    PistonEngineOutput engine;
    PropellerOutput propeller;
  };
  Output evaluate(const FlightConditions& c, double omega_engine_rad_s, bool running) const;

 private:
  PistonEngineInputs engine_inputs(const Controls& c, bool running) const;

  PistonEngine engine_;
  FixedPitchPropeller propeller_;
  PropulsionUnitParameters p_;
};

}  // namespace fdm
