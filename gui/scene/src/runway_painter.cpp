#include "runway_painter.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "scene/terrain_mesh.h"
#include "seven_segment.h"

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
  const double w = h / 3.0, stroke = h / 12.0, gap = 1.5;
  const double left = -0.5 * seven_segment_width(digits, w, gap);
  seven_segment(digits, h, w, stroke, gap,
                [&](double x0, double x1, double y0, double y1) { rect(s0 + y0, s0 + y1, left + x0, left + x1); });
}

}  // namespace flightsim::scene
