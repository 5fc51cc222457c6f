#include "render_fixture.h"

#include <cmath>
#include <numbers>

#include "fdm/rotations.h"

namespace flightsim::test {

render::OffscreenRenderer& renderer() {
  static render::OffscreenRenderer r(kWidth, kHeight);
  return r;
}

scene::Scene& default_scene() {
  static scene::Scene s;
  return s;
}

scene::Scene& flat_scene() {
  static scene::Scene s([] {
    scene::SceneOptions o;
    o.terrain.hill_scale_m = 0.0;
    o.trees = false;
    o.buildings = false;
    return o;
  }());
  return s;
}

fdm::rt::Snapshot placed(const scene::Scene& s, const Eigen::Vector2d& en, double height_m, double heading_deg,
                         double pitch_deg, double roll_deg) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const fdm::HeightfieldTerrain& t = s.terrain();
  const fdm::Geodetic g = t.geodetic_from_local(en, t.height_at(en) + height_m);
  const Eigen::Vector3d r = fdm::Ellipsoid::wgs84().to_ecef(g);
  const Eigen::Matrix3d ned_from_ecef = fdm::Ellipsoid::dcm_ned_from_ecef(g.latitude_rad, g.longitude_rad);
  const fdm::EulerAngles e{roll_deg * kDeg, pitch_deg * kDeg, heading_deg * kDeg};
  // att_ecef: the active rotation body -> ECEF, i.e. T_ecef_from_body = T_ecef_from_ned T_ned_from_body.
  const Eigen::Quaterniond q(ned_from_ecef.transpose() * fdm::dcm_body_from_reference(e).transpose());
  fdm::rt::Snapshot snap;
  snap.pos_ecef_m = {r.x(), r.y(), r.z()};
  snap.att_ecef_wxyz = {q.w(), q.x(), q.y(), q.z()};
  return snap;
}

fdm::rt::Snapshot on_threshold(const scene::Scene& s, double pitch_deg, double roll_deg) {
  const fdm::PavedArea& rw = s.terrain().parameters().airfield.runway;
  const Eigen::Vector2d along(std::sin(rw.heading_rad), std::cos(rw.heading_rad));
  return placed(s, rw.centre_en_m - 0.5 * rw.length_m * along, 1.33, rw.heading_rad * 180.0 / std::numbers::pi,
                pitch_deg, roll_deg);
}

Rgb pixel(const osg::Image& img, int x, int y) {
  const unsigned char* p = img.data(x, img.t() - 1 - y);  // the image is stored bottom row first
  return {p[0], p[1], p[2]};
}

bool is_sky(const Rgb& p) { return p.b - p.r > 35 && p.b > 120; }

int horizon_row(const osg::Image& img, int x) {
  for (int y = 0; y < img.t(); ++y)
    if (!is_sky(pixel(img, x, y))) return y;
  return -1;
}

}  // namespace flightsim::test
