// WGS-84 geodetic <-> ECEF (fdm/geodesy.h) against refdata/wgs84, round trips over the globe,
// and the NED frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <Eigen/Dense>

#include "fdm/geodesy.h"
#include "support/refdata.h"

namespace {

using fdm::Ellipsoid;
using fdm::Geodetic;
using flightsim::test::CsvTable;
using flightsim::test::refdata_dir;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double angle_in_rad(const CsvTable& t, std::size_t i, const std::string& col) {
  const std::string unit = t.text(i, col + "_unit");
  const double v = t.number(i, col);
  if (unit == "rad") return v;
  if (unit == "deg") return v * kDeg;
  ADD_FAILURE() << "unknown angle unit " << unit;
  return v;
}

double wrap(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

TEST(GeodesyWgs84, DefiningParameters) {
  const Ellipsoid e = Ellipsoid::wgs84();
  EXPECT_EQ(e.equatorial_radius_m(), 6378137.0);
  // b = 6356752.314245179 m and e^2 = 6.69437999014e-3 (NIMA TR-8350.2 Table 3.3, printed to
  // 1e-9 m and 12 significant figures respectively).
  EXPECT_NEAR(e.polar_radius_m(), 6356752.314245179, 1e-8);
  EXPECT_NEAR(e.eccentricity_squared(), 6.69437999014e-3, 1e-14);
}

// Every reference pair in its tested direction, with the file's tolerances:
// fwd 1e-6 m per axis; inv 1e-12 rad and 1e-6 m, except n-vector Example 3 (angles printed to
// 1e-8 deg, so 5e-9 deg).
TEST(GeodesyWgs84, ReferenceTestPoints) {
  const CsvTable t = CsvTable::read(refdata_dir() / "wgs84" / "wgs84_geodetic_ecef_testpoints.csv");
  ASSERT_EQ(t.rows(), 10u);
  const Ellipsoid wgs = Ellipsoid::wgs84();
  int fwd = 0, inv = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const std::string id = t.text(i, "id");
    SCOPED_TRACE(id);
    const Geodetic g{angle_in_rad(t, i, "lat"), angle_in_rad(t, i, "lon"), t.number(i, "h_m")};
    const Eigen::Vector3d r(t.number(i, "X_m"), t.number(i, "Y_m"), t.number(i, "Z_m"));
    const std::string dir = t.text(i, "direction");
    if (dir == "fwd") {
      ++fwd;
      const Eigen::Vector3d got = wgs.to_ecef(g);
      EXPECT_NEAR(got.x(), r.x(), 1e-6);
      EXPECT_NEAR(got.y(), r.y(), 1e-6);
      EXPECT_NEAR(got.z(), r.z(), 1e-6);
    } else if (dir == "inv") {
      ++inv;
      const Geodetic got = wgs.to_geodetic(r);
      const double tol_rad = id == "NVEC_ex3" ? 5e-9 * kDeg : 1e-12;
      EXPECT_NEAR(got.latitude_rad, g.latitude_rad, tol_rad);
      EXPECT_NEAR(wrap(got.longitude_rad - g.longitude_rad), 0.0, tol_rad);
      EXPECT_NEAR(got.height_m, g.height_m, 1e-6);
    } else {
      ADD_FAILURE() << "unknown direction " << dir;
    }
  }
  EXPECT_EQ(fwd, 8);
  EXPECT_EQ(inv, 2);
}

// Round trip geodetic -> ECEF -> geodetic over the whole globe.
// Achievable in double precision: ECEF coordinates of order 6.4e6 m carry rounding of a few ulp,
// ~1e-9 m, i.e. ~2e-16 rad of arc at the Earth's surface; Zhu's closed form adds a few more
// roundings. So |dlat|, |dlon| <= 1e-12 rad (6 um on the ground, 4 orders above the floor but
// 6 orders below anything an FDM would notice) and |dh| <= 1e-6 m are safe and still tight
// enough to catch any formula error (which shows up at the mm..km level). Longitude is not
// defined at the poles themselves, so there only latitude, height and the position are checked.
TEST(GeodesyWgs84, RoundTripOverTheGlobe) {
  const Ellipsoid wgs = Ellipsoid::wgs84();
  const double lats_deg[] = {-90.0, -89.9999, -89.0, -75.0, -60.0, -45.0, -30.0, -15.0, -1e-7, 0.0, 1e-7,
                             10.0,  33.3,     45.0,  60.0,  75.0,  88.0,  89.9999, 90.0};
  const double heights_m[] = {-1000.0, -1.0, 0.0, 0.001, 1000.0, 9144.0, 30000.0, 100000.0};
  double worst_lat = 0.0, worst_lon = 0.0, worst_h = 0.0;
  for (const double lat_deg : lats_deg) {
    const bool pole = std::abs(lat_deg) == 90.0;
    // -90 deg * pi/180 rounds to exactly -pi/2 in double, so the poles are hit exactly.
    const double lat = lat_deg * kDeg;
    for (double lon_deg = -180.0; lon_deg <= 180.0; lon_deg += 15.0) {
      const double lon = lon_deg * kDeg;
      for (const double h : heights_m) {
        const Geodetic g{lat, lon, h};
        const Eigen::Vector3d r = wgs.to_ecef(g);
        const Geodetic back = wgs.to_geodetic(r);
        SCOPED_TRACE("lat " + std::to_string(lat_deg) + " lon " + std::to_string(lon_deg) + " h " + std::to_string(h));
        const double dlat = std::abs(back.latitude_rad - lat);
        const double dh = std::abs(back.height_m - h);
        EXPECT_LE(dlat, 1e-12);
        EXPECT_LE(dh, 1e-6);
        worst_lat = std::max(worst_lat, dlat);
        worst_h = std::max(worst_h, dh);
        if (!pole) {
          const double dlon = std::abs(wrap(back.longitude_rad - lon));
          EXPECT_LE(dlon, 1e-12);
          worst_lon = std::max(worst_lon, dlon);
        }
        // The result is in the documented range and maps back onto the same point (1e-6 m).
        EXPECT_GT(back.longitude_rad, -kPi);
        EXPECT_LE(back.longitude_rad, kPi);
        EXPECT_LE((wgs.to_ecef(back) - r).norm(), 1e-6);
      }
    }
  }
  std::printf("worst round trip: dlat %.3g rad, dlon %.3g rad, dh %.3g m\n", worst_lat, worst_lon, worst_h);
}

// Points far from the surface (satellites, and the region near the centre where Zhu's cubic is
// replaced by iteration) must still invert onto the same ECEF position.
TEST(GeodesyWgs84, InverseFarFromTheSurface) {
  const Ellipsoid wgs = Ellipsoid::wgs84();
  for (const double h : {-6.0e6, -6.3e6, 1.0e6, 3.6e7}) {
    for (const double lat_deg : {-80.0, -30.0, 0.0, 20.0, 60.0}) {
      const Geodetic g{lat_deg * kDeg, 0.7, h};
      const Eigen::Vector3d r = wgs.to_ecef(g);
      const Geodetic back = wgs.to_geodetic(r);
      SCOPED_TRACE("lat " + std::to_string(lat_deg) + " h " + std::to_string(h));
      // 1e-6 m, as for the test points: at 36 000 km the floor is ~1e-8 m.
      EXPECT_LE((wgs.to_ecef(back) - r).norm(), 1e-6);
    }
  }
}

// dcm_ned_from_ecef: a proper rotation whose rows are the north, east and down unit vectors in
// ECEF. North must be the direction of increasing latitude (d r / d lat), east of increasing
// longitude, down minus the ellipsoid normal (d r / d h, exact because r is linear in h).
// Central differences with a 1e-6 rad step have truncation error ~ step^2 ~ 1e-12 and rounding
// error ~ 1e-9 m / (6.4e6 m * 1e-6) ~ 2e-10 in the unit vector: 1e-8 bounds both.
TEST(GeodesyWgs84, NedFrameFromEcef) {
  const Ellipsoid wgs = Ellipsoid::wgs84();
  constexpr double kStep = 1e-6;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 15.0) {
    for (double lon_deg = -180.0; lon_deg <= 180.0; lon_deg += 30.0) {
      SCOPED_TRACE("lat " + std::to_string(lat_deg) + " lon " + std::to_string(lon_deg));
      const double lat = lat_deg * kDeg, lon = lon_deg * kDeg;
      const double h = 500.0;
      const Eigen::Matrix3d T = Ellipsoid::dcm_ned_from_ecef(lat, lon);
      EXPECT_LE((T * T.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15 * 10);
      EXPECT_NEAR(T.determinant(), 1.0, 1e-15 * 10);

      const Eigen::Vector3d north = T.row(0).transpose();
      const Eigen::Vector3d east = T.row(1).transpose();
      const Eigen::Vector3d down = T.row(2).transpose();

      const Eigen::Vector3d d_lat =
          (wgs.to_ecef({lat + kStep, lon, h}) - wgs.to_ecef({lat - kStep, lon, h})) / (2.0 * kStep);
      const Eigen::Vector3d d_h = (wgs.to_ecef({lat, lon, h + 1.0}) - wgs.to_ecef({lat, lon, h - 1.0})) / 2.0;
      EXPECT_LE((north - d_lat.normalized()).norm(), 1e-8);
      EXPECT_GT(north.dot(d_lat), 0.0);  // points toward increasing latitude
      EXPECT_LE((down + d_h.normalized()).norm(), 1e-8);
      // Analytic outward normal of the ellipsoid at geodetic latitude lat.
      const Eigen::Vector3d normal(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      EXPECT_LE((down + normal).norm(), 1e-15 * 10);
      if (std::abs(lat_deg) != 90.0) {
        const Eigen::Vector3d d_lon =
            (wgs.to_ecef({lat, lon + kStep, h}) - wgs.to_ecef({lat, lon - kStep, h})) / (2.0 * kStep);
        EXPECT_LE((east - d_lon.normalized()).norm(), 1e-8);
      }
      // The east axis is always horizontal in the equatorial plane and x cross y = z (NED is right-handed).
      EXPECT_EQ(east.z(), 0.0);
      EXPECT_LE((north.cross(east) - down).norm(), 1e-15 * 10);
    }
  }
  // At (0, 0) NED is [z; y; -x] of ECEF.
  Eigen::Matrix3d expected;
  expected << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  EXPECT_LE((Ellipsoid::dcm_ned_from_ecef(0.0, 0.0) - expected).norm(), 1e-16);
}

// A sphere (f = 0) is a legal ellipsoid: the geodetic height is then |r| - a exactly.
TEST(GeodesySphere, SphericalEarth) {
  const Ellipsoid sphere(6371000.0, 0.0);
  EXPECT_EQ(sphere.polar_radius_m(), 6371000.0);
  EXPECT_EQ(sphere.eccentricity_squared(), 0.0);
  const Eigen::Vector3d r(1.0e6, -2.0e6, 5.5e6);
  const Geodetic g = sphere.to_geodetic(r);
  EXPECT_NEAR(g.height_m, r.norm() - 6371000.0, 1e-6);
  EXPECT_NEAR(g.latitude_rad, std::asin(r.z() / r.norm()), 1e-12);
  EXPECT_NEAR(g.longitude_rad, std::atan2(r.y(), r.x()), 1e-12);
}

}  // namespace
