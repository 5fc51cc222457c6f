#pragma once
// Geographic coordinates on an ellipsoid of revolution (spec 1.4.2), WGS-84 by default [1].
#include <Eigen/Core>

namespace fdm {

struct Geodetic {
  double latitude_rad = 0.0;   // geodetic latitude phi
  double longitude_rad = 0.0;  // lambda, in (-pi, pi]
  double height_m = 0.0;       // height above the ellipsoid along its normal
  bool operator==(const Geodetic&) const = default;
};

/// A geodetic position as height and the trigonometric functions of latitude and longitude.
struct GeodeticTrig {
  double height_m = 0.0;
  double sin_lat = 0.0, cos_lat = 1.0, sin_lon = 0.0, cos_lon = 1.0;
  Geodetic geodetic() const;  // the angles, by atan2
};

class Ellipsoid {
 public:
  /// a: equatorial radius [m]; flattening f = (a - b) / a (0 for a sphere).
  Ellipsoid(double equatorial_radius_m, double flattening);
  static Ellipsoid wgs84();  // a = 6378137 m, 1/f = 298.257223563 (NIMA TR-8350.2)

  double equatorial_radius_m() const { return a_; }
  double polar_radius_m() const { return b_; }
  double eccentricity_squared() const { return e2_; }

  /// The radii of curvature at a latitude, with chi of (1.6): along the meridian M = a (1 - e^2) /
  /// chi^3, across it (the prime vertical) N = a / chi.
  struct Radii {
    double meridian_m, prime_vertical_m;
  };
  Radii radii_of_curvature(double sin_lat) const;

  /// Spec (1.5)-(1.9).
  Eigen::Vector3d to_ecef(const Geodetic& g) const;
  /// Zhu's closed form [4], spec (1.10)-(1.27). Exact (no iteration) everywhere except within
  /// about 53 km of the Earth's centre, where Zhu's cubic degenerates; there it falls back to
  /// a few Newton-like fixed-point iterations (Bowring), which no vehicle will ever need.
  Geodetic to_geodetic(const Eigen::Vector3d& r_ecef_m) const;

  /// The same as height and the sines and cosines of latitude and longitude, taken from the
  /// quantities the inversion already has: what the NED frame and the atmosphere need, without
  /// the two atan2 calls that only a display of the angles needs (this is on the FDM's hot path).
  GeodeticTrig to_geodetic_trig(const Eigen::Vector3d& r_ecef_m) const;

  /// Passive rotation T_ned_from_ecef at a geodetic latitude and longitude.
  static Eigen::Matrix3d dcm_ned_from_ecef(double latitude_rad, double longitude_rad);
  /// The same from the trig of the position (inline: the terrain's kept planes turn by it in each
  /// evaluation, several times per step).
  static Eigen::Matrix3d dcm_ned_from_ecef(const GeodeticTrig& g) {
    const double sl = g.sin_lat, cl = g.cos_lat, so = g.sin_lon, co = g.cos_lon;
    Eigen::Matrix3d T;  // rows: north, east, down in ECEF
    T(0, 0) = -sl * co, T(0, 1) = -sl * so, T(0, 2) = cl;
    T(1, 0) = -so, T(1, 1) = co, T(1, 2) = 0.0;
    T(2, 0) = -cl * co, T(2, 1) = -cl * so, T(2, 2) = -sl;
    return T;
  }

 private:
  GeodeticTrig to_geodetic_near_centre(const Eigen::Vector3d& r) const;
  double a_, b_, e2_, ep2_;
  double b2_, E2_, e4_, one_minus_e2_;  // derived constants of Zhu's formulas
};

}  // namespace fdm
