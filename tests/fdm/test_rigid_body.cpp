// Equations of motion (spec 2.2, extended to a rotating Earth) and RK4 (2.32-2.36), checked
// against conservation laws, an independent choice of body origin, and RK4's order of accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "fdm/simulation.h"

namespace {

using Eigen::Vector3d;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// An asymmetric tumbling body (the NASA brick's inertia ratios, scaled to a 2 kg body) with no
// aerodynamics, whose centre of mass sits at `cm_body_m` in body axes.
std::shared_ptr<const fdm::Vehicle> body(const Vector3d& cm_body_m) {
  fdm::MassElement e;
  e.name = "body";
  e.mass_kg = 2.0;
  e.cm_body_m = cm_body_m;
  e.inertia_cm_kgm2 = fdm::inertia_tensor(0.02, 0.065, 0.075, 0.001, -0.002, 0.0015);
  return std::make_shared<const fdm::Vehicle>("test body", std::vector<fdm::MassElement>{e},
                                              std::vector<std::unique_ptr<fdm::ForceModel>>{});
}

fdm::Environment environment(fdm::EarthKind kind) {
  fdm::Environment env;
  env.earth = fdm::EarthModel::make(kind);
  return env;
}

fdm::InitialConditions tumbling_start() {
  fdm::InitialConditions ic;
  ic.position = {35.0 * kDeg, -120.0 * kDeg, 3000.0};
  ic.vel_ned_mps = {50.0, -20.0, -30.0};
  ic.attitude = {10.0 * kDeg, 20.0 * kDeg, 30.0 * kDeg};
  ic.omega_body_rps = Vector3d(10.0, 20.0, 30.0) * kDeg;
  return ic;
}

Eigen::Matrix3d T_ecef_from_body(const fdm::RigidBodyState& s) { return s.att_ecef.toRotationMatrix(); }

TEST(RigidBody, OriginAwayFromTheCentreOfMassGivesTheSameMotion) {
  // The same physical motion described with the body origin at the centre of mass (A) and with
  // the origin 0.4 m away from it (B) exercises the first-moment terms of the generalized mass
  // matrix (2.24) and of the right-hand side, including the rotating-Earth terms. The centre-of-
  // mass trajectories and attitudes must agree to the integration error (RK4 at 1 ms over 20 s:
  // ~1e-9 m), far below the 0.4 m a sign error in any first-moment term would produce.
  const Vector3d c(0.3, -0.2, 0.2);
  const auto env = environment(fdm::EarthKind::Wgs84Rotating);
  fdm::Simulation a(body(Vector3d::Zero()), env, tumbling_start(), 0.001);
  fdm::Simulation b(body(c), env, tumbling_start(), 0.001);

  fdm::RigidBodyState sb = a.state();  // origin of B: the CM minus c; its Earth-relative velocity
  sb.pos_ecef_m -= T_ecef_from_body(sb) * c;
  sb.vel_body_mps -= fdm::omega_body_wrt_earth(sb, env.earth).cross(c);
  b.set_state(sb);

  for (int i = 0; i < 20000; ++i) {
    a.step();
    b.step();
  }
  const Vector3d cm_a = a.state().pos_ecef_m;
  const Vector3d cm_b = b.state().pos_ecef_m + T_ecef_from_body(b.state()) * c;
  EXPECT_LT((cm_a - cm_b).norm(), 1e-6);
  EXPECT_LT(a.state().att_ecef.angularDistance(b.state().att_ecef), 1e-9);
  EXPECT_LT((a.state().omega_body_rps - b.state().omega_body_rps).norm(), 1e-9);
  // And the fall itself is real: the body dropped and rotated substantially.
  EXPECT_GT((a.state().pos_ecef_m - a.environment().earth.ellipsoid.to_ecef(tumbling_start().position)).norm(), 1000.0);
}

TEST(RigidBody, FreeFlightOverANonRotatingRoundEarthConservesEnergyAndMomentum) {
  // Point-mass gravitation, no air, no Earth rotation: the specific orbital energy v^2/2 - GM/r
  // and the angular momentum r x v are invariants (ECEF is inertial here). The body does not
  // rotate, so its axes are inertial too and the velocity it integrates is smooth.
  fdm::InitialConditions ic = tumbling_start();
  ic.omega_body_rps.setZero();
  fdm::Simulation sim(body(Vector3d::Zero()), environment(fdm::EarthKind::RoundNonRotating), ic, 0.01);
  const double gm = sim.environment().earth.gm_m3ps2;
  auto inertial = [&] { return Vector3d(T_ecef_from_body(sim.state()) * sim.state().vel_body_mps); };
  auto energy = [&] { return 0.5 * inertial().squaredNorm() - gm / sim.state().pos_ecef_m.norm(); };
  auto momentum = [&] { return Vector3d(sim.state().pos_ecef_m.cross(inertial())); };
  const double e0 = energy();
  const Vector3d h0 = momentum();
  for (int i = 0; i < 3000; ++i) sim.step();
  // RK4 at 10 ms on a 30 s arc: the truncation error is ~1e-14 relative; the bound leaves room
  // for rounding of the 6.4e6 m position (1e-16 relative per step, 3000 steps).
  EXPECT_NEAR(energy() / e0, 1.0, 1e-11);
  EXPECT_LT((momentum() - h0).norm() / h0.norm(), 1e-11);
}

TEST(RigidBody, TorqueFreeRotationConservesKineticEnergyAndAngularMomentum) {
  // With the origin at the centre of mass and no applied moment, 1/2 w.I.w and |I w| are invariant
  // whatever the Earth model (p, q, r are inertial rates).
  fdm::Simulation sim(body(Vector3d::Zero()), environment(fdm::EarthKind::Wgs84Rotating), tumbling_start(), 0.01);
  const Eigen::Matrix3d I = sim.vehicle().mass().inertia_kgm2;
  auto energy = [&] { return 0.5 * sim.state().omega_body_rps.dot(I * sim.state().omega_body_rps); };
  auto h_inertial = [&] { return Vector3d(T_ecef_from_body(sim.state()) * (I * sim.state().omega_body_rps)); };
  const double e0 = energy();
  const double h0 = h_inertial().norm();
  for (int i = 0; i < 3000; ++i) sim.step();
  EXPECT_NEAR(energy() / e0, 1.0, 1e-9);
  EXPECT_NEAR(h_inertial().norm() / h0, 1.0, 1e-9);
}

TEST(RigidBody, RungeKuttaIsFourthOrder) {
  // Halving the step divides the error of a classical RK4 by 2^4 = 16. The error is measured on
  // the tumbling body's angular velocity after 10 s against a run at a 16x smaller step.
  auto omega_after = [](double h) {
    fdm::Simulation sim(body(Vector3d::Zero()), environment(fdm::EarthKind::Wgs84Rotating), tumbling_start(), h);
    for (int i = 0; i < static_cast<int>(std::lround(10.0 / h)); ++i) sim.step();
    return sim.state().omega_body_rps;
  };
  const Vector3d exact = omega_after(0.1 / 16.0);
  const double e1 = (omega_after(0.1) - exact).norm();
  const double e2 = (omega_after(0.05) - exact).norm();
  const double ratio = e1 / e2;
  EXPECT_GT(ratio, 13.0) << "e(h) = " << e1 << ", e(h/2) = " << e2;
  EXPECT_LT(ratio, 19.0) << "e(h) = " << e1 << ", e(h/2) = " << e2;
}

TEST(RigidBody, SameInputsGiveBitIdenticalResults) {
  const auto env = environment(fdm::EarthKind::Wgs84Rotating);
  fdm::Simulation a(body(Vector3d(0.1, 0.0, 0.05)), env, tumbling_start(), 0.005);
  fdm::Simulation b(body(Vector3d(0.1, 0.0, 0.05)), env, tumbling_start(), 0.005);
  for (int i = 0; i < 2000; ++i) {
    a.step();
    b.step();
  }
  const auto& sa = a.state();
  const auto& sb = b.state();
  EXPECT_EQ(std::memcmp(sa.pos_ecef_m.data(), sb.pos_ecef_m.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(std::memcmp(sa.att_ecef.coeffs().data(), sb.att_ecef.coeffs().data(), sizeof(double) * 4), 0);
  EXPECT_EQ(std::memcmp(sa.vel_body_mps.data(), sb.vel_body_mps.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(std::memcmp(sa.omega_body_rps.data(), sb.omega_body_rps.data(), sizeof(double) * 3), 0);
  a.reset();
  EXPECT_EQ(a.step_count(), 0u);
  EXPECT_EQ(a.state().pos_ecef_m, fdm::initial_state(tumbling_start(), env).pos_ecef_m);
}

TEST(RigidBody, AtRestOnTheRotatingEarthFeelsNormalGravity) {
  // A body at rest relative to the Earth whose inertial rate is exactly the Earth rate keeps its
  // Earth-relative attitude and position (q_dot = 0, r_dot = 0), and accelerates, relative to the
  // Earth, with gravitation minus the centripetal acceleration: the apparent gravity. That must
  // be WGS-84 normal gravity (Somigliana's formula, NIMA TR-8350.2 eq. 4-1, with the first-order
  // free-air term -3.086e-6 h): J2 gravitation plus Earth rotation makes the ellipsoid an
  // equipotential up to terms of order f^2 ~ 1e-5, so the magnitude agrees to ~1e-5 relative and
  // the direction is the ellipsoid normal (NED down) to ~1e-5 rad.
  const auto env = environment(fdm::EarthKind::Wgs84Rotating);
  fdm::InitialConditions ic = tumbling_start();
  ic.vel_ned_mps.setZero();
  fdm::RigidBodyState s = fdm::initial_state(ic, env);
  s.omega_body_rps = T_ecef_from_body(s).transpose() * env.earth.omega_ecef_rps();
  EXPECT_LT(fdm::omega_body_wrt_earth(s, env.earth).norm(), 1e-20);
  const fdm::RigidBodyDerivative d =
      fdm::rigid_body_derivative(s, body(Vector3d::Zero())->mass(), fdm::ForcesMoments{}, env.earth);
  EXPECT_LT(d.att_ecef_dot.norm(), 1e-20);
  EXPECT_LT(d.pos_ecef_dot.norm(), 1e-20);

  const fdm::FlightConditions c = fdm::flight_conditions(s, env);
  const Vector3d g_ned = c.T_body_from_ned.transpose() * d.vel_body_dot;
  const double sl2 = std::pow(std::sin(ic.position.latitude_rad), 2);
  const double e2 = env.earth.ellipsoid.eccentricity_squared();
  const double somigliana = 9.7803253359 * (1.0 + 0.00193185265241 * sl2) / std::sqrt(1.0 - e2 * sl2);
  const double normal_gravity = somigliana - 3.086e-6 * ic.position.height_m;
  EXPECT_NEAR(g_ned.norm() / normal_gravity, 1.0, 2e-5);
  EXPECT_LT(std::hypot(g_ned.x(), g_ned.y()) / g_ned.norm(), 2e-5);
  EXPECT_GT(g_ned.z(), 0.0);
}

TEST(RigidBody, QuaternionStaysNormalized) {
  fdm::Simulation sim(body(Vector3d::Zero()), environment(fdm::EarthKind::Wgs84Rotating), tumbling_start(), 0.01);
  for (int i = 0; i < 10000; ++i) sim.step();
  EXPECT_NEAR(sim.state().att_ecef.norm(), 1.0, 1e-15);
}

}  // namespace
