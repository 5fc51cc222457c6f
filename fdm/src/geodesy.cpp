#include "fdm/geodesy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fdm {
namespace {
// atan2 returns -pi for y = -0 (or a y so small that the angle rounds to -pi), e.g. on the
// 180th meridian; the documented range of Geodetic::longitude_rad is (-pi, pi].
double longitude_from(double y, double x) {
  const double lon = std::atan2(y, x);
  return lon <= -std::numbers::pi ? std::numbers::pi : lon;
}
}  // namespace

Ellipsoid::Ellipsoid(double a, double f)
    : a_(a),
      b_(a * (1.0 - f)),
      e2_(f * (2.0 - f)),
      ep2_((a * a - b_ * b_) / (b_ * b_)),
      b2_(b_ * b_),
      E2_(a * a - b_ * b_),
      e4_(e2_ * e2_),
      one_minus_e2_(1.0 - e2_) {}

Ellipsoid Ellipsoid::wgs84() { return Ellipsoid(6378137.0, 1.0 / 298.257223563); }

Ellipsoid::Radii Ellipsoid::radii_of_curvature(double sin_lat) const {
  const double chi = std::sqrt(1.0 - e2_ * sin_lat * sin_lat);  // (1.6)
  return {a_ * one_minus_e2_ / (chi * chi * chi), a_ / chi};
}

Eigen::Vector3d Ellipsoid::to_ecef(const Geodetic& g) const {
  const double sl = std::sin(g.latitude_rad), cl = std::cos(g.latitude_rad);
  const double chi = std::sqrt(1.0 - e2_ * sl * sl);  // (1.6)
  const double n = a_ / chi;                            // prime vertical radius of curvature
  return {(n + g.height_m) * cl * std::cos(g.longitude_rad),   // (1.7)
          (n + g.height_m) * cl * std::sin(g.longitude_rad),   // (1.8)
          (n * (1.0 - e2_) + g.height_m) * sl};                // (1.9)
}

Geodetic GeodeticTrig::geodetic() const {
  Geodetic g;
  g.latitude_rad = std::atan2(sin_lat, cos_lat);
  g.longitude_rad = longitude_from(sin_lon, cos_lon);
  g.height_m = height_m;
  return g;
}

Geodetic Ellipsoid::to_geodetic(const Eigen::Vector3d& p) const { return to_geodetic_trig(p).geodetic(); }

GeodeticTrig Ellipsoid::to_geodetic_trig(const Eigen::Vector3d& p) const {
  // Zhu's closed form with its constants precomputed and each division done once (this runs
  // four times per RK4 step).
  const double x = p.x(), y = p.y(), z = p.z();
  const double r2 = x * x + y * y, z2 = z * z;
  const double r = std::sqrt(r2);                                // (1.10)
  const double F = 54.0 * b2_ * z2;                              // (1.13)
  const double G = r2 + one_minus_e2_ * z2 - e2_ * E2_;          // (1.14), E2 of (1.11)
  if (G <= 0.0) return to_geodetic_near_centre(p);
  const double C = e4_ * F * r2 / (G * G * G);                   // (1.15)
  const double S = std::cbrt(1.0 + C + std::sqrt(C * C + 2.0 * C));  // (1.16)
  const double P0 = S + 1.0 / S + 1.0;                           // (1.17)
  const double P = F / (3.0 * P0 * P0 * G * G);                  // (1.18)
  const double Q = std::sqrt(1.0 + 2.0 * e4_ * P);               // (1.19)
  const double inv_Q = 1.0 / Q, inv_1pQ = 1.0 / (1.0 + Q);
  const double r0_sq = 0.5 * a_ * a_ * (1.0 + inv_Q) - P * one_minus_e2_ * z2 * inv_Q * inv_1pQ - 0.5 * P * r2;
  const double r0 = -P * e2_ * r * inv_1pQ + std::sqrt(std::max(r0_sq, 0.0));  // (1.20)
  const double U0 = r - e2_ * r0;                                // (1.21)
  const double U = std::sqrt(U0 * U0 + z2);                      // (1.22); no std::hypot: no overflow here, and it is 3x slower
  const double V = std::sqrt(U0 * U0 + one_minus_e2_ * z2);      // (1.23)
  const double b2_over_aV = b2_ / (a_ * V);
  const double Z0 = b2_over_aV * z;                              // (1.24)
  GeodeticTrig g;
  g.height_m = U * (1.0 - b2_over_aV);                           // (1.25)
  const double zn = z + ep2_ * Z0;                               // (1.26): tan(phi) = zn / r
  const double inv_n = 1.0 / std::sqrt(zn * zn + r2);
  g.sin_lat = zn * inv_n;
  g.cos_lat = r * inv_n;
  if (r > 0.0) {                                                 // (1.27): tan(lambda) = y / x
    const double inv_r = 1.0 / r;
    g.sin_lon = y * inv_r;
    g.cos_lon = x * inv_r;
  }  // on the axis the longitude is undefined: 0
  return g;
}

GeodeticTrig Ellipsoid::to_geodetic_near_centre(const Eigen::Vector3d& p) const {
  // Only reachable within ~53 km of the centre (G <= 0). Fixed-point iteration on latitude.
  const double r = std::hypot(p.x(), p.y());
  const double lon = longitude_from(p.y(), p.x());
  double lat = std::atan2(p.z(), r * (1.0 - e2_));
  for (int i = 0; i < 8; ++i) {
    const double n = a_ / std::sqrt(1.0 - e2_ * std::sin(lat) * std::sin(lat));
    lat = std::atan2(p.z() + e2_ * n * std::sin(lat), r);
  }
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double n = a_ / std::sqrt(1.0 - e2_ * sl * sl);
  GeodeticTrig g;
  g.height_m = r * cl + p.z() * sl - n * (1.0 - e2_ * sl * sl);
  g.sin_lat = sl;
  g.cos_lat = cl;
  g.sin_lon = std::sin(lon);
  g.cos_lon = std::cos(lon);
  return g;
}

Eigen::Matrix3d Ellipsoid::dcm_ned_from_ecef(double lat, double lon) {
  GeodeticTrig g;
  g.sin_lat = std::sin(lat);
  g.cos_lat = std::cos(lat);
  g.sin_lon = std::sin(lon);
  g.cos_lon = std::cos(lon);
  return dcm_ned_from_ecef(g);
}


}  // namespace fdm
