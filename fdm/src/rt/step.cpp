#include "fdm/rt/step.h"

#include <cmath>
#include <cstdio>

namespace fdm::rt {
namespace {

void name_fault(Fault& f, const char* what, int axis) {
  std::snprintf(f.variable.data(), f.variable.size(), "%s.%c", what, "xyzw"[axis]);
}

// The first non-finite or diverging component of the state, or nullopt. The velocity and the
// body rate are checked first: forces and moments act on them, and attitude and position are
// their integrals, so a bad force or moment (a NaN) shows in all four by the end of an RK4 step
// and the fault should name the variable it acted on, not one it spread to.
bool find_fault(const RigidBodyState& s, const DivergenceLimits& c, Fault& f) {
  auto check = [&](const Eigen::Vector3d& v, const char* what, double limit) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(v[i]) || std::abs(v[i]) > limit) {
        name_fault(f, what, i);
        f.value = v[i];
        return true;
      }
    return false;
  };
  if (check(s.vel_body_mps, "vel_body_mps", c.max_speed_mps) || check(s.omega_body_rps, "omega_body_rps", c.max_rate_rps))
    return true;
  const Eigen::Vector4d q = s.att_ecef.coeffs();  // x, y, z, w
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(q[i])) {
      name_fault(f, "att_ecef", i);
      f.value = q[i];
      return true;
    }
  if (check(s.pos_ecef_m, "pos_ecef_m", 1.0e9)) return true;
  for (Eigen::Index i = 0; i < s.components.size(); ++i)  // the components' own states (shaft speeds, ...)
    if (!std::isfinite(s.components[i])) {
      std::snprintf(f.variable.data(), f.variable.size(), "components[%d]", static_cast<int>(i));
      f.value = s.components[i];
      return true;
    }
  return false;
}

}  // namespace

bool integrate_step(Simulation& sim, const Controls& inputs, const Freezes& freezes, const DivergenceLimits& limits,
                    Fault& fault) {
  const RigidBodyState before = sim.state();
  const std::uint64_t before_step = sim.step_count();
  sim.set_fuel_frozen(freezes.fuel);  // the tanks keep their contents while the freeze holds
  sim.step(inputs);
  Fault f;
  if (find_fault(sim.state(), limits, f)) {
    sim.rewind_to(before, before_step);  // keep the last good state, with its step and time
    f.active = true;
    f.step = before_step;
    f.time_s = sim.time_s();
    f.inputs = inputs;
    fault = f;
    return false;
  }
  if (freezes.position || freezes.attitude) {
    RigidBodyState s = sim.state();
    if (freezes.position) s.pos_ecef_m = before.pos_ecef_m;
    if (freezes.attitude) {
      s.att_ecef = before.att_ecef;
      s.omega_body_rps = before.omega_body_rps;
    }
    sim.set_state(s);
  }
  return true;
}

}  // namespace fdm::rt
