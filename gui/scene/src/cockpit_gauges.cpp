#include "cockpit_gauges.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "seven_segment.h"

namespace flightsim::scene::gauges {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const osg::Vec4 kInk(0.93f, 0.93f, 0.90f, 1), kFace(0.035f, 0.035f, 0.04f, 1), kBezel(0.13f, 0.13f, 0.14f, 1);
const osg::Vec4 kSky(0.18f, 0.42f, 0.78f, 1), kGround(0.42f, 0.26f, 0.11f, 1), kSymbol(0.98f, 0.62f, 0.10f, 1);
const osg::Vec4 kCardinal(0.95f, 0.30f, 0.15f, 1);
// Heights above the face [m]: the marks, the moving parts, the fixed parts over them.
constexpr double kMarkW = 0.0004, kCardW = 0.0008, kOverW = 0.0030;

osg::Vec4 mark_colour(instruments::MarkColor c) {
  switch (c) {
    case instruments::MarkColor::White: return kInk;
    case instruments::MarkColor::Green: return {0.10f, 0.75f, 0.20f, 1};
    case instruments::MarkColor::Yellow: return {0.95f, 0.85f, 0.10f, 1};
    case instruments::MarkColor::Red: return {0.90f, 0.12f, 0.08f, 1};
    case instruments::MarkColor::Blue: return {0.20f, 0.40f, 0.95f, 1};
  }
  return kInk;
}

osg::Vec3 uv(double u, double v, double w) { return osg::Vec3(static_cast<float>(u), static_cast<float>(v), static_cast<float>(w)); }

// A bar of width `width` from (u0, v0) to (u1, v1), facing the pilot.
void bar(MeshBuilder& b, double u0, double v0, double u1, double v1, double width, const osg::Vec4& c, double w) {
  const double len = std::hypot(u1 - u0, v1 - v0);
  if (len <= 0.0) return;
  const double pu = (v1 - v0) / len * 0.5 * width, pv = -(u1 - u0) / len * 0.5 * width;  // to the right
  b.quad(uv(u0 - pu, v0 - pv, w), uv(u0 + pu, v0 + pv, w), uv(u1 + pu, v1 + pv, w), uv(u1 - pu, v1 - pv, w), c);
}

// A radial tick from r0 to r1 at an angle.
void tick(MeshBuilder& b, double r0, double r1, double angle_deg, double width, const osg::Vec4& c, double w) {
  const osg::Vec3 p = polar(r0, angle_deg), q = polar(r1, angle_deg);
  bar(b, p.x(), p.y(), q.x(), q.y(), width, c, w);
}

// A ring (or a sector of one) between radii r0 < r1, from angle a0 to a1 clockwise.
void ring(MeshBuilder& b, double r0, double r1, double a0, double a1, const osg::Vec4& c, double w) {
  const int n = std::max(2, static_cast<int>(std::ceil((a1 - a0) / 6.0)));
  for (int k = 0; k < n; ++k) {
    const double s = a0 + (a1 - a0) * k / n, e = a0 + (a1 - a0) * (k + 1) / n;
    b.quad(polar(r0, s, w), polar(r0, e, w), polar(r1, e, w), polar(r1, s, w), c);
  }
}

void disc(MeshBuilder& b, double u, double v, double r, const osg::Vec4& c, double w, int sides = 24) {
  for (int k = 0; k < sides; ++k) {
    const double a0 = 360.0 * k / sides, a1 = 360.0 * (k + 1) / sides;
    const osg::Vec3 o = uv(u, v, w);
    b.triangle(o, o + polar(r, a1), o + polar(r, a0), c);
  }
}

// A convex polygon in the face's plane, as a fan.
using Polygon = std::vector<osg::Vec2d>;
void fill(MeshBuilder& b, const Polygon& p, const osg::Vec4& c, double w) {
  for (std::size_t k = 1; k + 1 < p.size(); ++k)
    b.triangle(uv(p[0].x(), p[0].y(), w), uv(p[k].x(), p[k].y(), w), uv(p[k + 1].x(), p[k + 1].y(), w), c);
}

// The part of a convex polygon where n . p >= d (one Sutherland-Hodgman step).
Polygon clip(const Polygon& poly, const osg::Vec2d& n, double d) {
  Polygon out;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const osg::Vec2d &a = poly[k], &c = poly[(k + 1) % poly.size()];
    const double da = n * a - d, dc = n * c - d;
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (dc >= 0.0)) out.push_back(a + (c - a) * (da / (da - dc)));
  }
  return out;
}

bool is_multiple(double v, double step) {
  if (step <= 0.0) return false;
  const double q = v / step;
  return std::abs(q - std::round(q)) < 1e-6;
}

}  // namespace

osg::Vec3 polar(double r, double angle_deg, double w) {
  return uv(r * std::sin(angle_deg * kDeg), r * std::cos(angle_deg * kDeg), w);
}

void dial_face(MeshBuilder& b, double R) {
  disc(b, 0.0, 0.0, R, kFace, 0.0, 48);
  ring(b, R, 1.16 * R, 0.0, 360.0, kBezel, 0.0);
  ring(b, 1.02 * R, 1.10 * R, 0.0, 360.0, osg::Vec4(0.22f, 0.22f, 0.23f, 1), 0.004);
}

void dial_scale(MeshBuilder& b, const instruments::DialScale& s, double R) {
  for (const instruments::Arc& a : s.arcs) {
    const double r1 = a.band == 0 ? 0.97 * R : 0.86 * R;
    ring(b, r1 - 0.07 * R, r1, s.angle_deg(a.from), s.angle_deg(a.to), mark_colour(a.color), kMarkW);
  }
  const double step = s.minor > 0.0 ? s.minor : s.major;
  const int n = static_cast<int>(std::floor((s.max - s.min) / step + 1e-6));
  for (int k = 0; k <= n; ++k) {
    const double v = s.min + k * step;
    const bool major = is_multiple(v, s.major);
    tick(b, major ? 0.78 * R : 0.86 * R, 0.97 * R, s.angle_deg(v), major ? 0.045 * R : 0.025 * R, kInk, 2 * kMarkW);
  }
  for (const instruments::Line& l : s.lines)
    tick(b, 0.74 * R, 0.99 * R, s.angle_deg(l.value), 0.05 * R, mark_colour(l.color), 3 * kMarkW);
}

void digits(MeshBuilder& b, const std::string& text, double u, double v, double height, const osg::Vec4& colour) {
  const double w = 0.5 * height, stroke = 0.16 * height, gap = 0.25 * height;
  const double left = u - 0.5 * seven_segment_width(text, w, gap), bottom = v - 0.5 * height;
  seven_segment(text, height, w, stroke, gap, [&](double x0, double x1, double y0, double y1) {
    b.quad(uv(left + x0, bottom + y0, 2 * kMarkW), uv(left + x1, bottom + y0, 2 * kMarkW),
           uv(left + x1, bottom + y1, 2 * kMarkW), uv(left + x0, bottom + y1, 2 * kMarkW), colour);
  });
}

void dial_labels(MeshBuilder& b, const instruments::DialScale& s, double R) {
  if (s.label_every <= 0.0 || s.label_unit <= 0.0) return;
  const bool full_circle = s.sweep_deg >= 359.0;
  for (double v = std::ceil(s.min / s.label_every - 1e-6) * s.label_every; v <= s.max + 1e-9; v += s.label_every) {
    if (full_circle && v > s.max - 1e-6) break;  // where the scale meets its start
    const long label = std::lround(std::abs(v) / s.label_unit);
    const osg::Vec3 p = polar(0.58 * R, s.angle_deg(v));
    digits(b, std::to_string(label), p.x(), p.y(), 0.17 * R, kInk);
  }
}

osg::ref_ptr<osg::MatrixTransform> needle(double length_m, double width_m, double tail_m, const osg::Vec4& colour,
                                          double w) {
  MeshBuilder b;
  bar(b, 0.0, -tail_m, 0.0, 0.82 * length_m, width_m, colour, w);
  b.triangle(uv(-0.5 * width_m, 0.82 * length_m, w), uv(0.5 * width_m, 0.82 * length_m, w), uv(0.0, length_m, w), colour);
  disc(b, 0.0, 0.0, 1.3 * width_m, osg::Vec4(0.08f, 0.08f, 0.08f, 1), w + 0.0003, 12);
  osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform;
  t->addChild(geode(b).get());
  return t;
}

void point(osg::MatrixTransform* t, double angle_deg) {
  // Clockwise as seen from +w, the pilot's side: a negative turn about w.
  t->setMatrix(osg::Matrixd::rotate(-angle_deg * kDeg, osg::Vec3d(0, 0, 1)));
}

void attitude_ball(MeshBuilder& b, double r, double pitch_deg, double roll_deg) {
  // The horizon: n . p = d with n the card's up (turned counter-clockwise by the roll, as the
  // world turns for a pilot banking right) and d the pitch (nose up: the horizon goes down).
  constexpr double kPerDeg = 1.0 / 30.0;  // face radii per degree of pitch
  const osg::Vec2d n(-std::sin(roll_deg * kDeg), std::cos(roll_deg * kDeg)), t(n.y(), -n.x());
  const double d = -std::clamp(pitch_deg, -40.0, 40.0) * kPerDeg * r;
  Polygon circle;
  for (int k = 0; k < 64; ++k) {
    const osg::Vec3 p = polar(r, -360.0 * k / 64);  // counter-clockwise: facing the pilot
    circle.emplace_back(p.x(), p.y());
  }
  fill(b, clip(circle, n, d), kSky, 0.0);
  fill(b, clip(circle, -n, -d), kGround, 0.0);
  // Horizon line and pitch marks every 5 deg (long at 10 and 20), where they fall on the face.
  for (int p = -20; p <= 20; p += 5) {
    const double off = d + p * kPerDeg * r, half = p == 0 ? r : (p % 10 == 0 ? 0.32 : 0.16) * r;
    const double reach = std::sqrt(std::max(0.0, r * r - off * off));
    const double h = std::min(half, reach);
    if (h <= 0.02 * r) continue;
    const osg::Vec2d c = n * off, a = c - t * h, e = c + t * h;
    bar(b, a.x(), a.y(), e.x(), e.y(), p == 0 ? 0.035 * r : 0.022 * r, kInk, kCardW);
  }
  // The sky pointer turns with the card.
  const osg::Vec3 tip = polar(0.80 * r, -roll_deg, kCardW), l = polar(0.92 * r, -roll_deg - 4.0, kCardW),
                  rr = polar(0.92 * r, -roll_deg + 4.0, kCardW);
  b.triangle(tip, rr, l, kInk);
}

void attitude_symbol(MeshBuilder& b, double R) {
  for (double a : {-60.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 60.0})
    tick(b, 0.92 * R, a == 0.0 || std::abs(a) == 30.0 ? 1.06 * R : 1.0 * R, a, 0.035 * R, kInk, kOverW);
  bar(b, -0.60 * R, 0.0, -0.20 * R, 0.0, 0.06 * R, kSymbol, kOverW);
  bar(b, 0.20 * R, 0.0, 0.60 * R, 0.0, 0.06 * R, kSymbol, kOverW);
  bar(b, -0.20 * R, 0.0, -0.20 * R, -0.08 * R, 0.05 * R, kSymbol, kOverW);
  bar(b, 0.20 * R, 0.0, 0.20 * R, -0.08 * R, 0.05 * R, kSymbol, kOverW);
  disc(b, 0.0, 0.0, 0.04 * R, kSymbol, kOverW, 12);
}

void compass_card(MeshBuilder& b, double R) {
  disc(b, 0.0, 0.0, 0.98 * R, kFace, kMarkW, 48);
  for (int a = 0; a < 360; a += 5)
    tick(b, a % 10 == 0 ? 0.78 * R : 0.86 * R, 0.96 * R, a, a % 30 == 0 ? 0.04 * R : 0.022 * R, kInk, kCardW);
  // Numbers every 30 deg in tens of degrees, radial; the cardinal points marked in orange.
  for (int a = 0; a < 360; a += 30) {
    b.set_transform(osg::Matrixd::translate(0.0, 0.60 * R, 0.0) * osg::Matrixd::rotate(-a * kDeg, osg::Vec3d(0, 0, 1)));
    if (a % 90 == 0)
      b.triangle(uv(-0.08 * R, 0.02 * R, kCardW), uv(0.08 * R, 0.02 * R, kCardW), uv(0.0, 0.16 * R, kCardW), kCardinal);
    else
      digits(b, std::to_string(a / 10), 0.0, 0.0, 0.16 * R, kInk);
  }
  b.set_transform(osg::Matrixd());
}

void heading_symbol(MeshBuilder& b, double R) {
  bar(b, 0.0, 0.78 * R, 0.0, 1.02 * R, 0.04 * R, kSymbol, kOverW);  // lubber line
  bar(b, 0.0, -0.35 * R, 0.0, 0.30 * R, 0.05 * R, kSymbol, kOverW);  // the aircraft: fuselage
  bar(b, -0.28 * R, 0.08 * R, 0.28 * R, 0.08 * R, 0.05 * R, kSymbol, kOverW);  // wings
  bar(b, -0.12 * R, -0.30 * R, 0.12 * R, -0.30 * R, 0.04 * R, kSymbol, kOverW);  // tail
}

void turn_face(MeshBuilder& b, double R) {
  // Level and standard-rate marks (the symbol's wings at 20 deg of bank in a 3 deg/s turn, as
  // the 2-D panel's turn coordinator).
  for (double a : {-90.0, 90.0, -110.0, 110.0}) tick(b, 0.80 * R, 0.96 * R, a, 0.05 * R, kInk, kMarkW);
  // The ball's tube.
  bar(b, -0.36 * R, -0.48 * R, 0.36 * R, -0.48 * R, 0.16 * R, osg::Vec4(0.75f, 0.75f, 0.68f, 1), kMarkW);
  for (double u : {-0.09, 0.09}) bar(b, u * R, -0.57 * R, u * R, -0.39 * R, 0.012 * R, kFace, 2 * kMarkW);
}

void turn_symbol(MeshBuilder& b, double R) {
  bar(b, -0.72 * R, 0.0, 0.72 * R, 0.0, 0.06 * R, kInk, 0.0);
  disc(b, 0.0, 0.0, 0.10 * R, kInk, 0.0, 16);
  bar(b, 0.0, 0.0, 0.0, 0.20 * R, 0.04 * R, kInk, 0.0);
}

osg::ref_ptr<osg::Geode> geode(const MeshBuilder& b) {
  osg::ref_ptr<osg::Geode> g = new osg::Geode;
  if (!b.empty()) g->addDrawable(b.build().get());
  return g;
}

}  // namespace flightsim::scene::gauges
