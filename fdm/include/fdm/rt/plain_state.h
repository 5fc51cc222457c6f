#pragma once
// The simulation's state and initial conditions in plain arrays (no Eigen, no std::optional):
// trivially copyable, for the lock-free channels of the FDM thread and for the recording format.
#include <array>
#include <cstdint>

#include "fdm/rigid_body.h"
#include "fdm/simulation.h"

namespace fdm::rt {

/// InitialConditions without Eigen or std::optional.
struct PlainInitialConditions {
  double latitude_rad = 0.0, longitude_rad = 0.0, height_m = 0.0;
  std::array<double, 3> vel_ned_mps{};
  bool has_airspeed = false;
  double airspeed_mps = 0.0, alpha_rad = 0.0, beta_rad = 0.0;
  double roll_rad = 0.0, pitch_rad = 0.0, heading_rad = 0.0;
  std::array<double, 3> omega_body_rps{};
  bool in_flight = false;                 // components as in steady flight (engines running)
  std::uint32_t component_count = 0;      // given component states (a trimmed start), else 0
  std::array<double, kMaxComponentStates> components{};
};
PlainInitialConditions to_plain(const InitialConditions& ic);
InitialConditions from_plain(const PlainInitialConditions& p);

/// RigidBodyState without Eigen.
struct PlainState {
  std::array<double, 3> pos_ecef_m{};
  std::array<double, 4> att_ecef_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> vel_body_mps{};
  std::array<double, 3> omega_body_rps{};
  std::uint32_t component_count = 0;
  std::array<double, kMaxComponentStates> components{};
};
PlainState to_plain(const RigidBodyState& s);
/// The same into `out`, writing only the components the state has (no copy of the whole array).
void to_plain(const RigidBodyState& s, PlainState& out);
RigidBodyState from_plain(const PlainState& p);

}  // namespace fdm::rt
