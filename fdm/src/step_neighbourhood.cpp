#include "fdm/step_neighbourhood.h"

#include <algorithm>
#include <cmath>

#include "fdm/flight_conditions.h"

namespace fdm {

namespace {
constexpr double kMaxAngle_rad = 1e-6;  // the travel's largest part of r (step_neighbourhood.h)
}  // namespace

StepNeighbourhood::StepNeighbourhood(const FlightConditions& at_start, const Environment& env)
    : ellipsoid_(env.earth.ellipsoid), pos_ecef_m_(at_start.pos_ecef_m), position_(at_start.position), air_(at_start.air) {
  const Eigen::Matrix3d T_ned_from_ecef = Ellipsoid::dcm_ned_from_ecef(position_);  // rows: north, east, down
  const Ellipsoid::Radii r = ellipsoid_.radii_of_curvature(position_.sin_lat);
  const double h = position_.height_m;
  dheight_decef_ = -T_ned_from_ecef.row(2).transpose();
  dlat_decef_ = T_ned_from_ecef.row(0).transpose() / (r.meridian_m + h);
  // At a pole (cos_lat 0) the longitude's gradient is huge, but kept finite for a stage at the
  // start itself; position_at is exact anywhere else there.
  const double axis_distance_m = (r.prime_vertical_m + h) * position_.cos_lat;
  dlon_decef_ = T_ned_from_ecef.row(1).transpose() / std::max(axis_distance_m, 1e-9);
  max_travel_m_ = kMaxAngle_rad * std::min(r.meridian_m + h, axis_distance_m);
  air_per_m_ = env.atmosphere.vertical_gradient_at(air_, h);
}

GeodeticTrig StepNeighbourhood::position_at(const Eigen::Vector3d& pos_ecef_m) const {
  const Eigen::Vector3d d = pos_ecef_m - pos_ecef_m_;
  if (!(d.squaredNorm() <= max_travel_m_ * max_travel_m_)) return ellipsoid_.to_geodetic_trig(pos_ecef_m);
  const double dlat = dlat_decef_.dot(d), dlon = dlon_decef_.dot(d);
  GeodeticTrig g;
  g.height_m = position_.height_m + dheight_decef_.dot(d);
  // sin(a + x) = sin a + x cos a, cos(a + x) = cos a - x sin a, to O(x^2): below 5e-13 here.
  g.sin_lat = position_.sin_lat + dlat * position_.cos_lat;
  g.cos_lat = position_.cos_lat - dlat * position_.sin_lat;
  g.sin_lon = position_.sin_lon + dlon * position_.cos_lon;
  g.cos_lon = position_.cos_lon - dlon * position_.sin_lon;
  return g;
}

AtmosphereState StepNeighbourhood::air_at(double height_m) const {
  const double dz = height_m - position_.height_m;
  AtmosphereState a;
  a.temperature_K = air_.temperature_K + dz * air_per_m_.temperature_K;
  a.pressure_Pa = air_.pressure_Pa + dz * air_per_m_.pressure_Pa;
  a.density_kg_m3 = air_.density_kg_m3 + dz * air_per_m_.density_kg_m3;
  a.speed_of_sound_mps = air_.speed_of_sound_mps + dz * air_per_m_.speed_of_sound_mps;
  a.dynamic_viscosity_Pa_s = air_.dynamic_viscosity_Pa_s + dz * air_per_m_.dynamic_viscosity_Pa_s;
  a.kinematic_viscosity_m2_s = air_.kinematic_viscosity_m2_s + dz * air_per_m_.kinematic_viscosity_m2_s;
  return a;
}

}  // namespace fdm
