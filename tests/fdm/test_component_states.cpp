// Components with states of their own (fdm/force_model.h): continuous states integrated by RK4
// with the rigid body, discrete states advanced once per step outside RK4.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "fdm/simulation.h"

namespace {

// A shaft spinning up with a first-order lag: omega_dot = (omega_target - omega) / tau, so
// omega(t) = omega_target + (omega0 - omega_target) exp(-t / tau).
class LaggedShaft final : public fdm::ForceModel {
 public:
  LaggedShaft(double omega0, double target, double tau) : omega0_(omega0), target_(target), tau_(tau) {}
  std::size_t continuous_state_count() const override { return 1; }
  void initialize(std::span<double> x, std::span<double>) const override { x[0] = omega0_; }
  fdm::ForcesMoments compute_with_state(const fdm::FlightConditions&, std::span<const double> x,
                                        std::span<const double>, std::span<double> x_dot) const override {
    x_dot[0] = (target_ - x[0]) / tau_;
    return {};
  }

 private:
  double omega0_, target_, tau_;
};

// Counts the steps in a discrete state, and the calls of its derivative in another (which must
// not change: the derivative is pure).
class StepCounter final : public fdm::ForceModel {
 public:
  std::size_t discrete_state_count() const override { return 1; }
  void initialize(std::span<double>, std::span<double> d) const override { d[0] = 100.0; }
  void update(const fdm::FlightConditions&, std::span<const double>, std::span<double> d, double dt) const override {
    d[0] += 1.0;
    EXPECT_EQ(dt, 0.01);
  }
};

std::shared_ptr<const fdm::Vehicle> vehicle(std::vector<std::unique_ptr<fdm::ForceModel>> models) {
  fdm::MassElement e;
  e.name = "body";
  e.mass_kg = 5.0;
  e.inertia_cm_kgm2 = fdm::inertia_tensor(0.1, 0.2, 0.25, 0, 0, 0);
  return std::make_shared<const fdm::Vehicle>("test", std::vector<fdm::MassElement>{e}, std::move(models));
}

std::shared_ptr<const fdm::Vehicle> two_shafts_and_a_counter() {
  std::vector<std::unique_ptr<fdm::ForceModel>> m;
  m.push_back(std::make_unique<LaggedShaft>(0.0, 200.0, 0.5));
  m.push_back(std::make_unique<StepCounter>());
  m.push_back(std::make_unique<LaggedShaft>(300.0, 100.0, 2.0));
  return vehicle(std::move(m));
}

fdm::InitialConditions start() {
  fdm::InitialConditions ic;
  ic.position.height_m = 2000.0;
  ic.vel_ned_mps = {40.0, 0.0, 0.0};
  return ic;
}

TEST(ComponentStates, ContinuousStatesAreIntegratedByRk4WithTheRigidBody) {
  // RK4's error on exp(-t / tau) is (h / tau)^5 / 120 per step relative: 2.7e-10 at h = 0.01 s,
  // tau = 0.5 s, so 1e-8 relative over 100 steps bounds it; the slices of the two shafts must
  // not mix (their targets and lags differ).
  fdm::Simulation sim(two_shafts_and_a_counter(), fdm::Environment{}, start(), 0.01);
  ASSERT_EQ(sim.state().components.size(), 2);
  EXPECT_EQ(sim.state().components[0], 0.0);
  EXPECT_EQ(sim.state().components[1], 300.0);
  for (int i = 0; i < 100; ++i) sim.step();
  const double t = 1.0;
  EXPECT_NEAR(sim.state().components[0], 200.0 - 200.0 * std::exp(-t / 0.5), 1e-8 * 200.0);
  EXPECT_NEAR(sim.state().components[1], 100.0 + 200.0 * std::exp(-t / 2.0), 1e-8 * 300.0);
}

TEST(ComponentStates, DiscreteStatesChangeOncePerStepOutsideRk4) {
  fdm::Simulation sim(two_shafts_and_a_counter(), fdm::Environment{}, start(), 0.01);
  ASSERT_EQ(sim.discrete_states().size(), 1u);
  EXPECT_EQ(sim.discrete_states()[0], 100.0);
  for (int i = 0; i < 37; ++i) sim.step();
  EXPECT_EQ(sim.discrete_states()[0], 137.0);  // once per step, not once per RK4 stage
  (void)sim.derivative(sim.state());           // the derivative leaves them alone
  EXPECT_EQ(sim.discrete_states()[0], 137.0);
}

TEST(ComponentStates, ResetAndChangeOfVehicleStartTheComponentsAfresh) {
  fdm::Simulation sim(two_shafts_and_a_counter(), fdm::Environment{}, start(), 0.01);
  for (int i = 0; i < 10; ++i) sim.step();
  sim.reset();
  EXPECT_EQ(sim.state().components[0], 0.0);
  EXPECT_EQ(sim.discrete_states()[0], 100.0);
  std::vector<std::unique_ptr<fdm::ForceModel>> m;
  m.push_back(std::make_unique<LaggedShaft>(7.0, 1.0, 1.0));
  sim.change_vehicle(vehicle(std::move(m)));
  ASSERT_EQ(sim.state().components.size(), 1);
  EXPECT_EQ(sim.state().components[0], 7.0);
  EXPECT_TRUE(sim.discrete_states().empty());
  sim.step();  // and it steps with the new sizes
  EXPECT_LT(sim.state().components[0], 7.0);
}

TEST(ComponentStates, TooManyContinuousStatesAreRejected) {
  std::vector<std::unique_ptr<fdm::ForceModel>> m;
  for (int i = 0; i <= fdm::kMaxComponentStates; ++i) m.push_back(std::make_unique<LaggedShaft>(0, 1, 1));
  EXPECT_THROW(vehicle(std::move(m)), std::invalid_argument);
}

}  // namespace
