// The R44 flown: the autorotation entry of the issue (engine cut in level flight at 70 KIAS,
// collective lowered within 1.5 s) and the hover on the skids (lift-off, no bouncing, no sliding).
// A test pilot in the loop holds the attitude (the helicopter is not stable hands-off).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fdm/instruments.h"
#include "fdm/rotations.h"
#include "fdm/trim.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

using fdm::units::kt_mps;
constexpr double kFpm = fdm::units::ft_m / 60.0;
constexpr double kStep = 0.005;

std::shared_ptr<const fdm::Vehicle> r44() {
  static const auto v = fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/r44/aircraft.xml");
  return v;
}

// A test pilot's hands: attitude and heading (or the ball) held about references by cyclic and
// pedals, around the trimmed inputs, with a slow integral for a standing error. Stiff loops (about
// 0.5 s, from the control power of about 1.7 rad/s^2 of pitch and 5 rad/s^2 of roll and yaw per unit
// input): with gains three times lower the pitch attitude lags its reference by 0.1 rad and the
// autorotation's phugoid, coupled with the rotor speed, grows (period about 18 s).
struct Pilot {
  fdm::Controls trim;
  double pitch_ref = 0.0, roll_ref = 0.0, heading_ref = 0.0;
  double pitch_integral = 0.0, roll_integral = 0.0;  // rad s: a pilot trims out a standing error
  bool ball_centred = false;  // in forward flight the pedals keep the sideslip at 0, not the heading
  fdm::Controls fly(const fdm::Simulation& sim) {
    const fdm::FlightConditions c = sim.conditions();
    const fdm::EulerAngles e = fdm::euler_from_dcm(c.T_body_from_ned);
    const Eigen::Vector3d w = c.omega_air_body_rps;
    fdm::Controls u = trim;
    pitch_integral += kStep * (pitch_ref - e.pitch_rad);
    roll_integral += kStep * (roll_ref - e.roll_rad);
    u.pitch = std::clamp(trim.pitch + 8.0 * (pitch_ref - e.pitch_rad) + 0.3 * pitch_integral - 1.5 * w.y(), -1.0, 1.0);
    u.roll = std::clamp(trim.roll + 4.0 * (roll_ref - e.roll_rad) + 0.2 * roll_integral - 0.6 * w.x(), -1.0, 1.0);
    const double heading_error = std::remainder(heading_ref - e.heading_rad, 2.0 * M_PI);
    const double yaw_error = ball_centred ? c.angles().beta_rad : heading_error;
    u.yaw = std::clamp(trim.yaw + 1.0 * yaw_error - 0.5 * w.z(), -1.0, 1.0);
    return u;
  }
};

TEST(R44Flight, AutorotationEntryAfterAnEngineCutAt70Knots) {
  fdm::Environment env;
  env.terrain = nullptr;  // at sea level, but clear of the ground throughout (no terrain)
  fdm::TrimTarget t;
  t.tas_mps = 70.0 * kt_mps;  // sea level ISA: KIAS = KTAS
  t.climb_mps = 0.0;
  const fdm::TrimResult trimmed = fdm::trim(*r44(), env, t);
  ASSERT_TRUE(trimmed.converged) << trimmed.failure;
  fdm::Simulation sim(r44(), env, trimmed.initial, kStep);
  const fdm::EulerAngles e0 = trimmed.attitude;
  Pilot pilot{trimmed.controls, e0.pitch_rad, e0.roll_rad, e0.heading_rad};
  pilot.ball_centred = true;
  const double v_ref = trimmed.tas_mps;

  // The pilot knows the autorotation's attitude and control positions (its steady trim at 70 kt,
  // collective down) and flies towards them once the engine quits.
  fdm::TrimTarget a = t;
  a.climb_mps.reset();
  a.throttle = 0.0;
  const fdm::TrimResult autorotation = fdm::trim(*r44(), env, a);
  ASSERT_TRUE(autorotation.converged) << autorotation.failure;

  constexpr double kCut = 1.0, kLowered = 1.5, kEnd = 40.0;
  double rpm_min = 1e9, rpm_max = 0.0, descent_sum = 0.0, rpm_at_30 = 0.0;
  int descent_samples = 0;
  while (sim.time_s() < kEnd) {
    const double time = sim.time_s();
    if (time >= kCut) {
      // Throttle closed at once; collective and the other inputs to the autorotation's over 1.5 s;
      // the speed kept with the pitch attitude (0.03 rad per m/s too fast).
      const double f = std::min(1.0, (time - kCut) / kLowered);
      pilot.trim.throttle = 0.0;
      pilot.trim.collective = (1.0 - f) * trimmed.controls.collective + f * autorotation.controls.collective;
      pilot.trim.pitch = (1.0 - f) * trimmed.controls.pitch + f * autorotation.controls.pitch;
      pilot.trim.roll = (1.0 - f) * trimmed.controls.roll + f * autorotation.controls.roll;
      pilot.trim.yaw = (1.0 - f) * trimmed.controls.yaw + f * autorotation.controls.yaw;
      pilot.roll_ref = autorotation.attitude.roll_rad;
      pilot.pitch_ref = std::clamp(autorotation.attitude.pitch_rad + 0.03 * (sim.conditions().tas_mps - v_ref), -0.3, 0.3);
    }
    sim.step(pilot.fly(sim));
    const fdm::InstrumentData d = fdm::instrument_data(sim);
    ASSERT_TRUE(std::isfinite(d.rotor_rpm));
    if (time > kCut) rpm_min = std::min(rpm_min, d.rotor_rpm), rpm_max = std::max(rpm_max, d.rotor_rpm);
    if (time > 30.0 && rpm_at_30 == 0.0) rpm_at_30 = d.rotor_rpm;
    if (time > 30.0) descent_sum += -d.vertical_speed_mps, ++descent_samples;
  }
  const fdm::InstrumentData end = fdm::instrument_data(sim);
  // The power-off limits (refdata: 360-432 rpm, 90-108 %), settled (within 1 % over the last 10 s),
  // and the steady descent of the issue, averaged over the last 10 s.
  EXPECT_GT(rpm_min, 360.0);
  EXPECT_LT(rpm_max, 432.0);
  EXPECT_NEAR(end.rotor_rpm, rpm_at_30, 4.0);
  const double descent = descent_sum / descent_samples;
  RecordProperty("rotor_rpm_min", std::to_string(rpm_min));
  RecordProperty("rotor_rpm_max", std::to_string(rpm_max));
  RecordProperty("rotor_rpm_end", std::to_string(end.rotor_rpm));
  RecordProperty("descent_fpm", std::to_string(descent / kFpm));
  EXPECT_GT(descent, 1200.0 * kFpm);
  EXPECT_LT(descent, 2200.0 * kFpm);
  EXPECT_NEAR(end.true_airspeed_mps, v_ref, 3.0);  // the pilot held the speed
}

// Standing on the skids, rotor turning at the governed speed.
fdm::InitialConditions on_the_ground() {
  fdm::InitialConditions ic;
  ic.position.height_m = 1.25 - 0.05;  // the skids' contact height less their static deflection
  ic.in_flight = true;                 // engine running, rotor at 102 %
  return ic;
}

TEST(R44Flight, StandsOnItsSkidsWithoutBouncingOrSliding) {
  // Collective down, cyclic and pedals centred, rotor at speed: the tail rotor pushes sideways and
  // the rotor torque turns the airframe; the skids' friction must hold it without creeping, and the
  // skid springs must not bounce (no ground resonance: the model has no lag dynamics to excite one,
  // and the gear's damping settles the heave).
  fdm::Simulation sim(r44(), fdm::Environment{}, on_the_ground(), kStep);
  fdm::Controls c;
  c.throttle = 1.0;
  for (int i = 0; i < 400; ++i) sim.step(c);  // 2 s to settle
  const Eigen::Vector3d p0 = sim.state().pos_ecef_m;
  double max_vertical = 0.0;
  for (int i = 0; i < 1600; ++i) {  // 8 s
    sim.step(c);
    max_vertical = std::max(max_vertical, std::abs(sim.conditions().vel_ned_mps.z()));
  }
  const fdm::InstrumentData d = fdm::instrument_data(sim);
  EXPECT_EQ(d.wheels_on_ground, 4);
  EXPECT_LT((sim.state().pos_ecef_m - p0).norm(), 0.01);  // less than 1 cm in 8 s
  EXPECT_LT(max_vertical, 0.01);                            // no heave above 1 cm/s
  EXPECT_GT(d.rotor_rpm, 400.0);
}

TEST(R44Flight, LiftsOffAtTheHoverCollective) {
  // The collective raised at 0.05 per second with the hover's cyclic and pedals: the skids leave
  // the ground when the thrust carries the weight, at the collective of a hover in ground effect
  // with the skids just clear (the centre of mass 1.25 m up at touchdown, here 1.30 m) within the
  // 0.05 the ramp and the skids' spring allow.
  fdm::TrimTarget t;
  t.position.height_m = 1.30;
  t.tas_mps = 0.0;
  t.climb_mps = 0.0;
  const fdm::TrimResult hover = fdm::trim(*r44(), fdm::Environment{}, t);
  ASSERT_TRUE(hover.converged) << hover.failure;

  fdm::Simulation sim(r44(), fdm::Environment{}, on_the_ground(), kStep);
  Pilot pilot{hover.controls, 0.0, 0.0, 0.0};
  pilot.trim.collective = 0.0;
  for (int i = 0; i < 400; ++i) sim.step(pilot.trim);
  double lift_off = -1.0;
  while (sim.time_s() < 30.0 && lift_off < 0.0) {
    pilot.trim.collective = std::min(1.0, pilot.trim.collective + 0.05 * kStep);
    sim.step(fdm::instrument_data(sim).wheels_on_ground > 0 ? pilot.trim : pilot.fly(sim));
    if (fdm::instrument_data(sim).wheels_on_ground == 0) lift_off = pilot.trim.collective;
  }
  RecordProperty("lift_off_collective", std::to_string(lift_off));
  RecordProperty("hover_collective", std::to_string(hover.controls.collective));
  EXPECT_NEAR(lift_off, hover.controls.collective, 0.05);
}

}  // namespace
