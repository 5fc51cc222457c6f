#pragma once
// A helicopter's rotors and their drive as one component: the main rotor, the tail rotor and the
// engine with governor and freewheeling clutch share the rotor speed, so they share one state
// vector (rotor_drive.h). On the airframe: both rotors' aerodynamic forces and moments, the
// reaction of the torque the transmission gives the main rotor shaft (the engine and gearbox are
// fixed to the airframe), and the gyroscopic moment of the spinning main rotor,
// -omega_body x (J_r Omega spin_axis). The tail rotor's own torque reaction (about 50 N m about
// its lateral shaft at hover power) is neglected.
#include "fdm/force_model.h"
#include "fdm/main_rotor.h"
#include "fdm/rotor_drive.h"
#include "fdm/tail_rotor.h"

namespace fdm {

class RotorSystem final : public ForceModel {
 public:
  enum ContinuousState { kRotorOmega, kClutchSlip, kGovernor, kStateCount };
  /// The engine running (0 or 1), then the swashplate kept for the next step: whether it is kept
  /// (0 or 1), the tilts it was worked out for and their sines and cosines (MainRotor::Swashplate).
  enum DiscreteState {
    kRunning, kSwashplateKept, kTiltBack, kTiltRight, kCosBack, kSinBack, kCosRight, kSinRight, kDiscreteCount
  };

  RotorSystem(MainRotor main, TailRotor tail, RotorDrive drive, double initial_rotor_omega_rad_s = 0.0,
              bool initially_running = false);

  std::size_t continuous_state_count() const override { return kStateCount; }
  std::size_t discrete_state_count() const override { return kDiscreteCount; }
  void initialize(std::span<double> continuous, std::span<double> discrete) const override;
  /// Engine running, rotor at the governed speed, clutch engaged.
  void initialize_in_flight(std::span<double> continuous, std::span<double> discrete) const override;
  ForcesMoments compute_with_state(const FlightConditions& c, std::span<const double> continuous,
                                   std::span<const double> discrete, std::span<double> continuous_dot) const override;
  void update(const FlightConditions& c, std::span<const double> continuous, std::span<double> discrete,
              double dt_s) const override;
  void read(const FlightConditions& c, std::span<const double> continuous, std::span<const double> discrete,
            ComponentReadings& readings) const override;
  double fuel_flow_kg_s(const FlightConditions& c, std::span<const double> continuous,
                        std::span<const double> discrete) const override;

  struct Output {
    MainRotorOutput main;
    TailRotorOutput tail;
    RotorDriveOutput drive;
    ForcesMoments loads;
  };
  Output evaluate(const FlightConditions& c, std::span<const double> continuous, std::span<const double> discrete) const;

  const MainRotor& main_rotor() const { return main_; }
  const TailRotor& tail_rotor() const { return tail_; }
  std::optional<double> best_power_mixture(double density_kg_m3) const override {
    return drive_.engine().best_power_mixture_of(density_kg_m3);
  }
  const RotorDrive& drive() const { return drive_; }

 private:
  /// Both rotors' outputs at main rotor speed omega (the drive's and the sum's left empty).
  Output rotors(const FlightConditions& c, double omega_rad_s, std::span<const double> discrete) const;
  /// The swashplate for c.controls: the one kept among the discrete states where it was worked out
  /// for the same tilts (to the bit), else worked out now; the same numbers either way.
  MainRotor::Swashplate swashplate(const Controls& c, std::span<const double> discrete) const;
  static RotorDriveState drive_state(std::span<const double> continuous, std::span<const double> discrete);
  MainRotor main_;
  TailRotor tail_;
  RotorDrive drive_;
  double initial_omega_;
  bool initially_running_;
};

}  // namespace fdm
