#include "fdm/rt/step_record.h"

namespace fdm::rt {
namespace {

std::array<double, 3> plain(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

PlainInitialConditions to_plain(const InitialConditions& ic) {
  PlainInitialConditions p;
  p.latitude_rad = ic.position.latitude_rad;
  p.longitude_rad = ic.position.longitude_rad;
  p.height_m = ic.position.height_m;
  p.vel_ned_mps = plain(ic.vel_ned_mps);
  p.has_airspeed = ic.airspeed_mps.has_value();
  p.airspeed_mps = ic.airspeed_mps.value_or(0.0);
  p.alpha_rad = ic.airspeed_angles.alpha_rad;
  p.beta_rad = ic.airspeed_angles.beta_rad;
  p.roll_rad = ic.attitude.roll_rad;
  p.pitch_rad = ic.attitude.pitch_rad;
  p.heading_rad = ic.attitude.heading_rad;
  p.omega_body_rps = plain(ic.omega_body_rps);
  p.in_flight = ic.in_flight;
  p.component_count = static_cast<std::uint32_t>(ic.component_states.size());
  for (Eigen::Index i = 0; i < ic.component_states.size(); ++i) p.components[static_cast<std::size_t>(i)] = ic.component_states[i];
  return p;
}

InitialConditions from_plain(const PlainInitialConditions& p) {
  InitialConditions ic;
  ic.position = {p.latitude_rad, p.longitude_rad, p.height_m};
  ic.vel_ned_mps = vec(p.vel_ned_mps);
  if (p.has_airspeed) ic.airspeed_mps = p.airspeed_mps;
  ic.airspeed_angles = {p.alpha_rad, p.beta_rad};
  ic.attitude = {p.roll_rad, p.pitch_rad, p.heading_rad};
  ic.omega_body_rps = vec(p.omega_body_rps);
  ic.in_flight = p.in_flight;
  ic.component_states = ComponentStates::Map(p.components.data(), static_cast<Eigen::Index>(p.component_count));
  return ic;
}

PlainState to_plain(const RigidBodyState& s) {
  PlainState p;
  to_plain(s, p);
  return p;
}

void to_plain(const RigidBodyState& s, PlainState& p) {
  p.pos_ecef_m = plain(s.pos_ecef_m);
  p.att_ecef_wxyz = {s.att_ecef.w(), s.att_ecef.x(), s.att_ecef.y(), s.att_ecef.z()};
  p.vel_body_mps = plain(s.vel_body_mps);
  p.omega_body_rps = plain(s.omega_body_rps);
  p.component_count = static_cast<std::uint32_t>(s.components.size());
  for (Eigen::Index i = 0; i < s.components.size(); ++i) p.components[static_cast<std::size_t>(i)] = s.components[i];
}

RigidBodyState from_plain(const PlainState& p) {
  RigidBodyState s;
  s.pos_ecef_m = vec(p.pos_ecef_m);
  s.att_ecef = Eigen::Quaterniond(p.att_ecef_wxyz[0], p.att_ecef_wxyz[1], p.att_ecef_wxyz[2], p.att_ecef_wxyz[3]);
  s.vel_body_mps = vec(p.vel_body_mps);
  s.omega_body_rps = vec(p.omega_body_rps);
  const auto n = static_cast<Eigen::Index>(std::min<std::uint32_t>(p.component_count, kMaxComponentStates));
  s.components.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) s.components[i] = p.components[static_cast<std::size_t>(i)];
  return s;
}

void write_step(StreamRecord& slot, std::uint64_t serial, const Simulation& sim) {
  auto* held = std::get_if<StepRecord>(&slot);
  StepRecord& r = held ? *held : slot.emplace<StepRecord>();
  r.serial = serial;
  r.step = sim.step_count();
  r.inputs = sim.controls();
  to_plain(sim.state(), r.state);
}

}  // namespace fdm::rt
