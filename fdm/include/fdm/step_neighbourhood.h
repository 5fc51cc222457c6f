#pragma once
// The position and the air at the start of an RK4 step, with their first derivatives, from which
// the step's later stages (2.34)-(2.36) find theirs by a first-order expansion instead of Zhu's
// inversion (1.10)-(1.27) and US76 (2.37)-(2.44) each time (about 520 instructions a stage, for
// about 135: docs/performance.md).
//
// Why first order is enough: a stage is at most one step's travel d from the start (0.5 m at
// 100 m/s and 5 ms; 4.3 m for the NASA check cases' cannonballs, 431 m/s for 0.01 s). What the
// expansion leaves out is of order d^2:
// - the height: the ellipsoid's curvature, d^2 / 2 (M + h): 2e-8 m for 0.5 m, 1.5e-6 m for 4.3 m;
// - latitude and longitude: (d / R)^2, 6e-15 rad for 0.5 m (a few hundredths of a micrometre), and
//   the same in the sines and cosines, which the NED frame is built from;
// - the air: its second derivative, relative (dz / H)^2 / 2 with the density's scale height H of
//   about 8 km: 2e-9 for 0.5 m of climb. A step that crosses a layer's base (the tropopause) misses
//   the change of lapse over the part beyond it: 6.5e-3 K/m times that, 3e-3 K for 0.5 m.
// Near a pole the longitude's change per metre, 1 / ((N + h) cos(lat)), grows without bound, and
// with it the second-order terms, (d / r)^2 with r the distance from the Earth's axis. Where the
// travel d exceeds 1e-6 of r (or of the meridian's radius), beyond 85.5 deg at 100 m/s and 5 ms,
// the position is found exactly: so every term left out stays below about 1e-12.
// All of it is far below what any force model resolves. The stage is still a pure function, of
// its state and of the step's start (kept for the step, like the ground's planes, ground_plane.h),
// and the state a step ends at gets its conditions the exact way.
#include <Eigen/Core>

#include "fdm/atmosphere.h"
#include "fdm/environment.h"
#include "fdm/geodesy.h"

namespace fdm {

struct FlightConditions;

class StepNeighbourhood {
 public:
  /// Around the conditions worked out exactly at the step's start.
  StepNeighbourhood(const FlightConditions& at_start, const Environment& env);

  /// The position at `pos_ecef_m` near the start: (1.10)-(1.27) to first order (exactly near a pole).
  GeodeticTrig position_at(const Eigen::Vector3d& pos_ecef_m) const;
  /// The air at geometric height `height_m` near the start's: US76 to first order.
  AtmosphereState air_at(double height_m) const;

 private:
  Ellipsoid ellipsoid_;  // for the exact form near the poles
  Eigen::Vector3d pos_ecef_m_;
  GeodeticTrig position_;
  // The gradients of height, latitude and longitude with respect to the ECEF position: the up,
  // north and east unit vectors, the last two over the meridian and parallel radii.
  Eigen::Vector3d dheight_decef_, dlat_decef_, dlon_decef_;
  double max_travel_m_;  // beyond it from the start, the exact form (the poles, above)
  AtmosphereState air_, air_per_m_;
};

}  // namespace fdm
