#include "runway_painter.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "scene/terrain_mesh.h"

namespace flightsim::scene {

RunwayPainter::RunwayPainter(const fdm::HeightfieldTerrain& t, const LocalFrame& frame, MeshBuilder& out,
                             const osg::Vec4& colour, const fdm::PavedArea& area, bool from_far_end)
    : terrain_(t), frame_(frame), out_(out), colour_(colour), area_(area) {
  along_ = Eigen::Vector2d(std::sin(area.heading_rad), std::cos(area.heading_rad));
  if (from_far_end) along_ = -along_;
  right_ = Eigen::Vector2d(along_.y(), -along_.x());
  start_ = area.centre_en_m - 0.5 * area.length_m * along_;
}

osg::Vec3 RunwayPainter::at(double s, double t) const {
  const Eigen::Vector2d en = start_ + s * along_ + t * right_;
  return osg::Vec3(ground_point(terrain_, frame_, en.x(), en.y()));
}

// Pieces of at most 25 m, so long rectangles follow the terrain (and the Earth's curvature).
void RunwayPainter::rect(double s0, double s1, double t0, double t1) {
  constexpr double kPiece = 25.0;
  const int ns = std::max(1, static_cast<int>(std::ceil((s1 - s0) / kPiece)));
  const int nt = std::max(1, static_cast<int>(std::ceil((t1 - t0) / kPiece)));
  for (int a = 0; a < ns; ++a)
    for (int b = 0; b < nt; ++b) {
      const double sa = s0 + (s1 - s0) * a / ns, sb = s0 + (s1 - s0) * (a + 1) / ns;
      const double ta = t0 + (t1 - t0) * b / nt, tb = t0 + (t1 - t0) * (b + 1) / nt;
      // Counter-clockwise seen from above: (s, t) is a left-handed pair in the ground plane.
      out_.quad(at(sa, ta), at(sa, tb), at(sb, tb), at(sb, ta), colour_);
    }
}

void RunwayPainter::text(const std::string& digits, double s0, double h) {
  // Seven-segment digits: a top, b upper right, c lower right, d bottom, e lower left,
  // f upper left, g middle (bit 0 = a).
  static constexpr std::array<unsigned, 10> kSegments = {0x3f, 0x06, 0x5b, 0x4f, 0x66, 0x6d, 0x7d, 0x07, 0x7f, 0x6f};
  const double w = h / 3.0, stroke = h / 12.0, pitch = w + 1.5;
  double left = -0.5 * (pitch * static_cast<double>(digits.size()) - 1.5);
  for (char ch : digits) {
    if (ch < '0' || ch > '9') continue;
    const unsigned seg = kSegments[static_cast<std::size_t>(ch - '0')];
    const double l = left, r = left + w, b = s0, top = s0 + h, mid = s0 + 0.5 * h;
    if (seg & 0x01) rect(top - stroke, top, l, r);
    if (seg & 0x02) rect(mid, top, r - stroke, r);
    if (seg & 0x04) rect(b, mid, r - stroke, r);
    if (seg & 0x08) rect(b, b + stroke, l, r);
    if (seg & 0x10) rect(b, mid, l, l + stroke);
    if (seg & 0x20) rect(mid, top, l, l + stroke);
    if (seg & 0x40) rect(mid - 0.5 * stroke, mid + 0.5 * stroke, l, r);
    left += pitch;
  }
}

}  // namespace flightsim::scene
