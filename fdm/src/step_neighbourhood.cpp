#include "fdm/step_neighbourhood.h"

#include <algorithm>
#include <cmath>

#include "fdm/flight_conditions.h"

namespace fdm {

StepNeighbourhood::StepNeighbourhood(const FlightConditions& at_start, const Environment& env)
    : ellipsoid_(env.earth.ellipsoid), pos_ecef_m_(at_start.pos_ecef_m), position_(at_start.position), air_(at_start.air) {
  const Ellipsoid& e = ellipsoid_;
  const Eigen::Matrix3d T_ned_from_ecef = Ellipsoid::dcm_ned_from_ecef(position_);  // rows: north, east, down
  // The prime-vertical and meridian radii of curvature at the start (spec 1.4.2).
  const double w2 = 1.0 - e.eccentricity_squared() * position_.sin_lat * position_.sin_lat;
  const double n = e.equatorial_radius_m() / std::sqrt(w2);
  const double m = n * (1.0 - e.eccentricity_squared()) / w2;
  const double h = position_.height_m;
  dheight_decef_ = -T_ned_from_ecef.row(2).transpose();
  dlat_decef_ = T_ned_from_ecef.row(0).transpose() / (m + h);
  // At a pole (cos_lat 0) the longitude's gradient is huge: position_at is exact there.
  dlon_decef_ = T_ned_from_ecef.row(1).transpose() / ((n + h) * std::max(position_.cos_lat, 1e-9));
  air_per_m_ = env.atmosphere.vertical_gradient_at(air_, h);
}

GeodeticTrig StepNeighbourhood::position_at(const Eigen::Vector3d& pos_ecef_m) const {
  const Eigen::Vector3d d = pos_ecef_m - pos_ecef_m_;
  const double dlat = dlat_decef_.dot(d), dlon = dlon_decef_.dot(d);
  constexpr double kMaxAngle_rad = 1e-6;  // step_neighbourhood.h: near the poles
  if (!(std::abs(dlat) <= kMaxAngle_rad && std::abs(dlon) <= kMaxAngle_rad)) return ellipsoid_.to_geodetic_trig(pos_ecef_m);
  GeodeticTrig g;
  g.height_m = position_.height_m + dheight_decef_.dot(d);
  // sin(a + x) = sin a + x cos a, cos(a + x) = cos a - x sin a, to O(x^2) ~ 1e-14.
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
