#include "scene/aircraft_model.h"

#include <cmath>
#include <numbers>

#include <osg/Geode>
#include <osg/Point>

#include "aircraft_shapes.h"

namespace flightsim::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const osg::Vec4 kPaint(0.93f, 0.93f, 0.91f, 1), kGlass(0.10f, 0.14f, 0.18f, 1), kStripe(0.62f, 0.10f, 0.10f, 1);
const osg::Vec4 kTyre(0.06f, 0.06f, 0.06f, 1), kMetal(0.55f, 0.56f, 0.58f, 1), kPanel(0.20f, 0.20f, 0.21f, 1);
const osg::Vec4 kFrame(0.30f, 0.30f, 0.29f, 1);

// Fuselage stations: x, half width, top and bottom (z down) [m].
struct Station {
  float x, hw, top, bottom;
};
constexpr Station kStations[] = {{1.86f, 0.26f, -0.22f, 0.28f}, {1.60f, 0.46f, -0.38f, 0.46f}, {1.05f, 0.54f, -0.46f, 0.55f},
                                 {0.78f, 0.56f, -0.60f, 0.56f}, {0.36f, 0.57f, -0.90f, 0.56f}, {-0.85f, 0.56f, -0.90f, 0.52f},
                                 {-1.45f, 0.48f, -0.80f, 0.40f}, {-2.60f, 0.32f, -0.64f, 0.22f}, {-4.40f, 0.16f, -0.54f, -0.06f},
                                 {-5.80f, 0.05f, -0.50f, -0.32f}};

// A superellipse (exponent 2.6): the boxy section of a light aircraft's cabin.
std::vector<osg::Vec3> fuselage_ring(const Station& s, int n) { return superellipse_ring(s.x, s.hw, s.top, s.bottom, 2.6, n); }

void fuselage(MeshBuilder& b) {
  constexpr int kAround = 20;
  std::vector<std::vector<osg::Vec3>> rings;
  for (const Station& s : kStations) rings.push_back(fuselage_ring(s, kAround));
  loft(b, rings, [&](int k, int m) {
    const osg::Vec3 p = (rings[k][m] + rings[k + 1][(m + 1) % kAround]) * 0.5f;
    const Station& s = kStations[k];
    const float rel = (p.z() - s.top) / (s.bottom - s.top);  // 0 top .. 1 bottom
    const bool side = std::abs(p.y()) > 0.35f * s.hw;
    if (p.x() < 0.80f && p.x() > -1.55f && rel < 0.42f && rel > 0.02f && (side || p.x() > 0.4f)) return kGlass;
    if (rel > 0.50f && rel < 0.62f && side && p.x() < 1.1f) return kStripe;
    return kPaint;
  });
}

// One half wing: fixed part to 72 % chord, the fixed trailing edge outboard, and the tip.
struct WingGeom {
  static float chord(float y) { return y < 2.6f ? 1.63f : 1.63f - (y - 2.6f) / 2.9f * 0.51f; }
  static float le_x(float y) { return y < 2.6f ? 0.45f : 0.45f - (y - 2.6f) / 2.9f * 0.10f; }
  static float z(float y) { return -0.93f - std::tan(1.73f * static_cast<float>(kDeg)) * y; }
  static std::vector<osg::Vec3> section(float y, float side, double f0, double f1) {
    return airfoil(f0, f1, 0.15, [&](double f, double h) {
      return osg::Vec3(le_x(y) - static_cast<float>(f) * chord(y), side * y, z(y) - static_cast<float>(h) * chord(y));
    });
  }
  static osg::Vec3 hinge(float y, float side, double f) {
    return osg::Vec3(le_x(y) - static_cast<float>(f) * chord(y), side * y, z(y));
  }
};

void wing_panel(MeshBuilder& b, float side, float y0, float y1, double f0, double f1, const osg::Vec4& c) {
  std::vector<std::vector<osg::Vec3>> rings;
  for (float y : {y0, 0.5f * (y0 + y1), y1}) rings.push_back(WingGeom::section(y, side, f0, f1));
  loft(b, rings, [&](int, int) { return c; });
}

void wings(MeshBuilder& b) {
  for (float side : {-1.0f, 1.0f}) {
    wing_panel(b, side, 0.50f, 2.6f, 0.0, 0.72, kPaint);
    wing_panel(b, side, 2.6f, 5.50f, 0.0, 0.72, kPaint);
    wing_panel(b, side, 2.6f, 2.9f, 0.72, 1.0, kPaint);
    wing_panel(b, side, 5.15f, 5.50f, 0.72, 1.0, kPaint);
    // Tip: a fan closing the section at 5.5 m.
    const std::vector<osg::Vec3> tip = WingGeom::section(5.5f, side, 0.0, 1.0);
    const osg::Vec3 c = centroid(tip);
    for (std::size_t m = 0; m < tip.size(); ++m) {
      const osg::Vec3 &p = tip[m], &q = tip[(m + 1) % tip.size()];
      if (side > 0) b.triangle(c, q, p, kPaint); else b.triangle(c, p, q, kPaint);
    }
    // Strut from the wing to the fuselage's lower edge.
    rod(b, osg::Vec3(0.15f, side * 2.65f, WingGeom::z(2.65f) + 0.08f), osg::Vec3(0.05f, side * 0.50f, 0.45f), 0.035f, kPaint);
  }
}

void tail(MeshBuilder& b) {
  for (float side : {-1.0f, 1.0f}) {  // horizontal stabiliser (fixed part to 55 % chord)
    std::vector<std::vector<osg::Vec3>> rings;
    for (float y : {0.05f, 1.7f})
      rings.push_back(airfoil(0.0, 0.55, 0.10, [&](double f, double h) {
        const float chord = y < 1.0f ? 1.10f : 0.95f;
        return osg::Vec3(-4.85f - static_cast<float>(f) * chord, side * y, -0.38f - static_cast<float>(h) * chord);
      }));
    loft(b, rings, [](int, int) { return kPaint; });
  }
  std::vector<std::vector<osg::Vec3>> fin;
  for (float z : {-0.45f, -1.95f}) {
    const float t = (-0.45f - z) / 1.5f, chord = 1.55f - 0.75f * t, le = -4.30f - 0.90f * t;
    fin.push_back(airfoil(0.0, 0.62, 0.10, [&](double f, double h) {
      return osg::Vec3(le - static_cast<float>(f) * chord, static_cast<float>(h) * chord, z);
    }));
  }
  loft(b, fin, [](int, int) { return kPaint; });
}

void gear(MeshBuilder& b) {
  // Contacts (aircraft.xml, uncompressed): nose (1.214, 0, 1.422), mains (-0.437, +-1.092, 1.321).
  for (float side : {-1.0f, 1.0f}) {
    rod(b, osg::Vec3(-0.40f, side * 0.42f, 0.50f), osg::Vec3(-0.437f, side * 1.00f, 1.13f), 0.035f, kMetal);
    wheel(b, osg::Vec3(-0.437f, side * 1.092f, 1.131f), 0.19f, 0.14f, kTyre);
  }
  rod(b, osg::Vec3(1.25f, 0, 0.45f), osg::Vec3(1.214f, 0, 1.26f), 0.03f, kMetal);
  wheel(b, osg::Vec3(1.214f, 0, 1.262f), 0.16f, 0.12f, kTyre);
}

osg::ref_ptr<osg::Geode> geode(const MeshBuilder& b) { return to_geode(b); }

// A control surface's panel (built in place, in body axes).
osg::ref_ptr<osg::Geode> wing_surface(float side, float y0, float y1, double f0) {
  MeshBuilder b;
  wing_panel(b, side, y0, y1, f0, 1.0, kPaint);
  return geode(b);
}

osg::ref_ptr<osg::Node> propeller_blades() {
  MeshBuilder b;
  for (float s : {-1.0f, 1.0f}) b.box(osg::Vec3(1.93f, -0.05f, s > 0 ? 0.0f : -0.95f), osg::Vec3(1.96f, 0.05f, s > 0 ? 0.95f : 0.0f), kTyre);
  return geode(b);
}

// A turning propeller: a faint blur over most of the disc and a denser ring where the blade tips
// sweep. From the seat it lies across the view ahead, where a dense disc read as a grey dome.
osg::ref_ptr<osg::Node> propeller_disc() {
  MeshBuilder b;
  constexpr int kSides = 32;
  constexpr float kRadius = 0.95f, kRingFrom = 0.82f * kRadius;
  const osg::Vec4 blur(0.2f, 0.2f, 0.2f, 0.035f), tips(0.25f, 0.25f, 0.25f, 0.09f);
  auto at = [](double a, float r) { return osg::Vec3(1.95f, r * static_cast<float>(std::cos(a)), r * static_cast<float>(std::sin(a))); };
  for (int k = 0; k < kSides; ++k) {
    const double a0 = 2 * std::numbers::pi * k / kSides, a1 = 2 * std::numbers::pi * (k + 1) / kSides;
    b.triangle(osg::Vec3(1.95f, 0, 0), at(a1, kRingFrom), at(a0, kRingFrom), blur);
    b.quad(at(a0, kRingFrom), at(a1, kRingFrom), at(a1, kRadius), at(a0, kRadius), tips);
  }
  osg::ref_ptr<osg::Geode> g = geode(b);
  make_translucent(g->getOrCreateStateSet());
  return g;
}

// The lights' glow: a point a few pixels across at each lens, so that the lights read from the
// tower or a distant chase, where the lens itself is under a pixel.
osg::ref_ptr<osg::Drawable> nav_light_glow(const std::vector<std::pair<osg::Vec3, osg::Vec4>>& lights) {
  osg::ref_ptr<osg::Vec3Array> at = new osg::Vec3Array, up = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> colour = new osg::Vec4Array;
  osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
  for (const auto& [p, c] : lights) {
    at->push_back(p);
    colour->push_back(c);
  }
  up->resize(at->size(), osg::Vec3(0, 0, -1));
  uv->resize(at->size(), osg::Vec2(0, 0));
  osg::ref_ptr<osg::Geometry> g = make_geometry(at.get(), up.get(), colour.get(), uv.get(),
                                                new osg::DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(at->size())));
  g->getOrCreateStateSet()->setAttributeAndModes(new osg::Point(4.0f));
  return g;
}

osg::ref_ptr<osg::Node> nav_lights() {
  MeshBuilder b;
  const osg::Vec4 red(1.0f, 0.1f, 0.05f, 1), green(0.1f, 1.0f, 0.2f, 1), white(1, 1, 1, 1);
  b.box(osg::Vec3(0.25f, -5.56f, -1.13f), osg::Vec3(0.40f, -5.50f, -1.07f), red);
  b.box(osg::Vec3(0.25f, 5.50f, -1.13f), osg::Vec3(0.40f, 5.56f, -1.07f), green);
  b.box(osg::Vec3(-5.86f, -0.03f, -0.45f), osg::Vec3(-5.80f, 0.03f, -0.39f), white);
  osg::ref_ptr<osg::Geode> g = geode(b);
  g->addDrawable(nav_light_glow({{osg::Vec3(0.33f, -5.57f, -1.10f), red},
                                 {osg::Vec3(0.33f, 5.57f, -1.10f), green},
                                 {osg::Vec3(-5.87f, 0, -0.42f), white}}).get());
  make_light(g->getOrCreateStateSet());
  return g;
}

// What the pilot sees of the inside: glareshield, the panel's board (the instruments are the
// scene's CockpitPanel, on the grid of PanelPlacement's defaults: two rows at z -0.27 and
// -0.175 m, 0.66 m forward), pillars and headliner.
osg::ref_ptr<osg::Node> cockpit_interior() {
  MeshBuilder b;
  // Glareshield lip 0.16 m below and 0.48 m ahead of the eye: 18 deg down, as over a C172's panel.
  b.box(osg::Vec3(0.68f, -0.60f, -0.34f), osg::Vec3(0.80f, 0.60f, 0.35f), kPanel);
  b.box(osg::Vec3(0.60f, -0.60f, -0.38f), osg::Vec3(0.86f, 0.60f, -0.345f), osg::Vec4(0.12f, 0.12f, 0.12f, 1));
  for (float side : {-1.0f, 1.0f}) rod(b, osg::Vec3(0.74f, side * 0.55f, -0.36f), osg::Vec3(0.34f, side * 0.56f, -0.90f), 0.016f, kFrame);
  rod(b, osg::Vec3(0.34f, -0.57f, -0.90f), osg::Vec3(0.34f, 0.57f, -0.90f), 0.02f, kFrame);
  // The cabin's walls below the windows (from the sill at z -0.29) and its floor: the outside's
  // faces are culled from within.
  const osg::Vec4 trim(0.40f, 0.38f, 0.35f, 1);
  for (float y : {-0.54f, 0.54f})
    b.quad(osg::Vec3(0.68f, y, -0.29f), osg::Vec3(0.68f, y, 0.48f), osg::Vec3(-0.9f, y, 0.48f), osg::Vec3(-0.9f, y, -0.29f), trim);
  b.quad(osg::Vec3(0.68f, -0.54f, 0.48f), osg::Vec3(0.68f, 0.54f, 0.48f), osg::Vec3(-0.9f, 0.54f, 0.48f),
         osg::Vec3(-0.9f, -0.54f, 0.48f), osg::Vec4(0.22f, 0.21f, 0.20f, 1));
  b.quad(osg::Vec3(0.34f, -0.56f, -0.87f), osg::Vec3(-0.9f, -0.56f, -0.87f), osg::Vec3(-0.9f, 0.56f, -0.87f),
         osg::Vec3(0.34f, 0.56f, -0.87f), osg::Vec4(0.45f, 0.43f, 0.40f, 1));
  osg::ref_ptr<osg::Geode> g = geode(b);
  g->setNodeMask(kMaskCockpitInterior);
  return g;
}

}  // namespace

AircraftModel::Deflections AircraftModel::deflections(const fdm::Controls& c) {
  // C172 travel (POH): elevator 28 up / 23 down, ailerons 20 up / 15 down, rudder 16.5 each way, flaps 30.
  auto aileron = [](double r) { return r > 0 ? 15.0 * r : 20.0 * r; };
  return {c.pitch > 0 ? -28.0 * c.pitch : -23.0 * c.pitch, aileron(c.roll), aileron(-c.roll), 30.0 * c.flaps,
          -16.5 * c.yaw};
}

AircraftModel::Hinge AircraftModel::hinged(osg::Group* parent, osg::Node* part, const osg::Vec3d& h0,
                                           const osg::Vec3d& h1) {
  Hinge h{new osg::MatrixTransform, h0, h1 - h0};
  h.axis.normalize();
  h.transform->addChild(part);
  parent->addChild(h.transform.get());
  return h;
}

void AircraftModel::swing(const Hinge& h, double angle_deg) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(angle_deg * kDeg, Eigen::Vector3d(h.axis.x(), h.axis.y(), h.axis.z())).toRotationMatrix();
  h.transform->setMatrix(osg::Matrixd::translate(-h.h0) * LocalFrame::to_osg(R, h.h0));
}

AircraftModel::AircraftModel() : root_(new osg::MatrixTransform) {
  root_->setName("aircraft");
  osg::ref_ptr<osg::Group> outside = exterior_group();
  MeshBuilder body;
  fuselage(body);
  wings(body);
  tail(body);
  gear(body);
  rod(body, osg::Vec3(1.84f, 0, 0), osg::Vec3(2.12f, 0, 0), 0.0f, kPaint);
  body.set_transform(osg::Matrixd::rotate(osg::Vec3d(0, 0, 1), osg::Vec3d(1, 0, 0)) * osg::Matrixd::translate(1.84, 0, 0));
  body.frustum(0.21f, 0.0f, 0.0f, 0.30f, 12, kPaint);  // spinner
  outside->addChild(geode(body).get());
  // Control surfaces, each turning about its hinge line (positive angle: right-hand about the
  // axis h0 -> h1, which points to +y for the wing and tail surfaces and +z for the rudder).
  for (float side : {-1.0f, 1.0f}) {
    const Hinge ail = hinged(outside.get(), wing_surface(side, 2.9f, 5.15f, 0.72).get(),
                                                    WingGeom::hinge(side < 0 ? 5.15f : 2.9f, side, 0.72),
                                                    WingGeom::hinge(side < 0 ? 2.9f : 5.15f, side, 0.72));
    const Hinge flap = hinged(outside.get(), wing_surface(side, 0.55f, 2.6f, 0.72).get(),
                                                     WingGeom::hinge(side < 0 ? 2.6f : 0.55f, side, 0.72),
                                                     WingGeom::hinge(side < 0 ? 0.55f : 2.6f, side, 0.72));
    (side < 0 ? aileron_l_ : aileron_r_) = ail;
    (side < 0 ? flap_l_ : flap_r_) = flap;
  }
  MeshBuilder elev;
  std::vector<std::vector<osg::Vec3>> er;
  for (float y : {-1.7f, -0.05f, 0.05f, 1.7f})
    er.push_back(airfoil(0.55, 1.0, 0.10, [&](double f, double h) {
      const float chord = std::abs(y) < 1.0f ? 1.10f : 0.95f;
      return osg::Vec3(-4.85f - static_cast<float>(f) * chord, y, -0.38f - static_cast<float>(h) * chord);
    }));
  loft(elev, er, [](int, int) { return kPaint; });
  elevator_ = hinged(outside.get(), geode(elev).get(), osg::Vec3d(-5.455, -1.0, -0.38), osg::Vec3d(-5.455, 1.0, -0.38));
  MeshBuilder rud;
  std::vector<std::vector<osg::Vec3>> rr;
  for (float z : {-1.95f, -0.45f}) {
    const float t = (-0.45f - z) / 1.5f, chord = 1.55f - 0.75f * t, le = -4.30f - 0.90f * t;
    rr.push_back(airfoil(0.62, 1.0, 0.10, [&](double f, double h) {
      return osg::Vec3(le - static_cast<float>(f) * chord, static_cast<float>(h) * chord, z);
    }));
  }
  loft(rud, rr, [&](int, int m) { return m % 3 == 0 ? kStripe : kPaint; });
  rudder_ = hinged(outside.get(), geode(rud).get(), osg::Vec3d(-4.30 - 0.90 - 0.62 * 0.80, 0, -1.95),
                   osg::Vec3d(-4.30 - 0.62 * 1.55, 0, -0.45));
  propeller_ = new osg::Switch;
  propeller_->addChild(propeller_blades().get(), true);
  propeller_->addChild(propeller_disc().get(), false);
  outside->addChild(propeller_.get());
  outside->addChild(nav_lights().get());
  root_->addChild(outside.get());
  root_->addChild(cockpit_interior().get());
}

void AircraftModel::update(const Pose& pose, const fdm::Controls& c, double engine_rpm) {
  root_->setMatrix(LocalFrame::model_matrix(pose));
  const Deflections d = deflections(c);
  // Aft of a hinge along +y, trailing edge down is a positive rotation; about +z (down), a
  // positive rotation moves the rudder's trailing edge left.
  swing(elevator_, d.elevator);
  swing(aileron_l_, d.aileron_left);
  swing(aileron_r_, d.aileron_right);
  swing(flap_l_, d.flaps);
  swing(flap_r_, d.flaps);
  swing(rudder_, d.rudder);
  const bool turning = engine_rpm > 200.0;
  propeller_->setValue(0, !turning);
  propeller_->setValue(1, turning);
}

}  // namespace flightsim::scene
