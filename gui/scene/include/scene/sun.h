#pragma once
// Where the sun is (NOAA's low-precision solar position, about 0.1 deg over 1800-2100), and the
// light, sky and fog colours that follow from its elevation.
#include <osg/Vec3>
#include <osg/Vec3d>

namespace flightsim::scene {

/// Unit vector towards the sun in east-north-up at a latitude and longitude [rad], for a day of
/// the year (1 = 1 January) and a time of day in hours UTC.
osg::Vec3d sun_direction_enu(double latitude_rad, double longitude_rad, int day_of_year, double utc_hours);

/// The light of the scene for a sun direction (ENU).
struct SkyLight {
  osg::Vec3 sun_colour;       // direct light (black below the horizon)
  osg::Vec3 ambient;          // sky light on a horizontal surface
  osg::Vec3 zenith;           // sky colour overhead
  osg::Vec3 horizon_sun;      // at the horizon under the sun
  osg::Vec3 horizon_away;     // at the horizon opposite the sun
  osg::Vec3 ground_haze;      // below the horizon, beyond the terrain
  float night = 0.0f;         // 0 by day, 1 in full night (lights on)
};
SkyLight sky_light(const osg::Vec3d& sun_enu);

}  // namespace flightsim::scene
