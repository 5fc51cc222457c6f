#include "scene/sun.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flightsim::scene {
namespace {

float smooth(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

osg::Vec3 mix(const osg::Vec3& a, const osg::Vec3& b, float t) { return a * (1.0f - t) + b * t; }

}  // namespace

osg::Vec3d sun_direction_enu(double lat, double lon, int day_of_year, double utc_hours) {
  constexpr double pi = std::numbers::pi;
  // NOAA Global Monitoring Division, "General Solar Position Calculations" (fractional year g).
  const double g = 2.0 * pi / 365.0 * (day_of_year - 1 + (utc_hours - 12.0) / 24.0);
  const double eqtime_min = 229.18 * (0.000075 + 0.001868 * std::cos(g) - 0.032077 * std::sin(g) -
                                      0.014615 * std::cos(2 * g) - 0.040849 * std::sin(2 * g));
  const double decl = 0.006918 - 0.399912 * std::cos(g) + 0.070257 * std::sin(g) - 0.006758 * std::cos(2 * g) +
                      0.000907 * std::sin(2 * g) - 0.002697 * std::cos(3 * g) + 0.00148 * std::sin(3 * g);
  const double true_solar_min = utc_hours * 60.0 + eqtime_min + 4.0 * lon * 180.0 / pi;
  const double ha = (true_solar_min / 4.0 - 180.0) * pi / 180.0;  // hour angle, 0 at solar noon
  return {-std::cos(decl) * std::sin(ha), std::cos(lat) * std::sin(decl) - std::sin(lat) * std::cos(decl) * std::cos(ha),
          std::sin(lat) * std::sin(decl) + std::cos(lat) * std::cos(decl) * std::cos(ha)};
}

SkyLight sky_light(const osg::Vec3d& sun_enu) {
  const float e = static_cast<float>(sun_enu.z());           // sine of the sun's elevation
  const float day = smooth(-0.05f, 0.30f, e);                 // 0 at dusk, 1 by day
  const float twilight = smooth(-0.25f, 0.0f, e);             // 0 in full night (sun 14 deg down)
  const float low = 1.0f - smooth(0.0f, 0.35f, e);            // reddening near the horizon
  SkyLight L;
  const osg::Vec3 warm(1.0f, 0.52f, 0.22f), white(1.0f, 0.96f, 0.88f);
  L.sun_colour = mix(white, warm, low) * (1.15f * smooth(-0.02f, 0.06f, e));
  // A clear night's sky and its light on the ground (starlight, airglow, the towns' glow): dark,
  // but enough that the ground, trees and an aircraft read against it.
  const osg::Vec3 night_sky(0.012f, 0.018f, 0.042f);
  L.zenith = mix(mix(night_sky, osg::Vec3(0.10f, 0.14f, 0.32f), twilight), osg::Vec3(0.16f, 0.36f, 0.74f), day);
  L.horizon_sun = mix(mix(night_sky * 1.5f, osg::Vec3(0.95f, 0.50f, 0.28f), twilight), osg::Vec3(0.78f, 0.85f, 0.94f), day);
  L.horizon_away = mix(mix(night_sky * 1.5f, osg::Vec3(0.32f, 0.30f, 0.45f), twilight), osg::Vec3(0.66f, 0.76f, 0.90f), day);
  L.ambient = mix(mix(osg::Vec3(0.06f, 0.07f, 0.10f), osg::Vec3(0.22f, 0.19f, 0.25f), twilight),
                  osg::Vec3(0.40f, 0.43f, 0.47f), day);
  L.ground_haze = mix(L.horizon_away, osg::Vec3(0.33f, 0.36f, 0.33f), 0.7f) * (0.3f + 0.7f * twilight);
  L.night = 1.0f - smooth(-0.12f, 0.02f, e);
  return L;
}

}  // namespace flightsim::scene
