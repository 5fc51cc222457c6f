#include "render_fixture.h"

#include <cmath>
#include <numbers>

#include "render/scenario_state.h"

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

fdm::rt::Snapshot on_threshold(const scene::Scene& s, double pitch_deg, double roll_deg) {
  const fdm::PavedArea& rw = s.terrain().parameters().airfield.runway;
  const Eigen::Vector2d along(std::sin(rw.heading_rad), std::cos(rw.heading_rad));
  return render::placed_snapshot(s.terrain(), rw.centre_en_m - 0.5 * rw.length_m * along, 1.33, rw.heading_rad * 180.0 / std::numbers::pi,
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
