#include "scene/rotorcraft_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>


#include "aircraft_shapes.h"
#include "scene/aircraft_model.h"

namespace flightsim::scene {
namespace {

// Sizes of the Robinson R44 (refdata r44_published_data.csv: overall length 38 ft 3 in = 11.66 m
// from the main rotor's front tip to the tail rotor's aft tip, height 10 ft 9 in = 3.28 m to the
// top of the rotor head; rotors from visual.xml). Not in the refdata, ESTIMATES from three-view
// drawings: cabin 1.30 m wide (about 51 in), belly 0.45 m and roof 1.95 m above the ground, nose
// 2.3 m ahead of the mast, fuselage 8.6 m from the nose to the fins' trailing edges. Ground
// (skid contacts, aircraft.xml): z = +1.25 m. Skid track 2.18 m (aircraft.xml's contacts).
const osg::Vec4 kPaint(0.94f, 0.94f, 0.92f, 1), kTrim(0.12f, 0.20f, 0.45f, 1), kGlass(0.10f, 0.14f, 0.18f, 1);
const osg::Vec4 kMetal(0.62f, 0.63f, 0.65f, 1), kBlade(0.16f, 0.16f, 0.17f, 1), kDark(0.25f, 0.25f, 0.26f, 1);
constexpr float kGroundZ = 1.25f, kSkidY = 1.09f;

struct Station {
  float x, hw, top, bottom;
};
// The cabin bubble, then the engine and transmission cowling tapering into the boom.
constexpr Station kStations[] = {{2.26f, 0.08f, 0.10f, 0.36f},   {2.12f, 0.38f, -0.24f, 0.62f},
                                 {1.80f, 0.58f, -0.56f, 0.76f},  {1.30f, 0.65f, -0.72f, 0.80f},
                                 {0.60f, 0.65f, -0.76f, 0.80f},  {-0.20f, 0.62f, -0.78f, 0.78f},
                                 {-0.85f, 0.50f, -0.84f, 0.60f}, {-1.55f, 0.38f, -0.72f, 0.36f},
                                 {-2.10f, 0.20f, -0.48f, -0.08f}};

void cabin(MeshBuilder& b) {
  constexpr int kAround = 24;
  std::vector<std::vector<osg::Vec3>> rings;
  for (const Station& s : kStations) rings.push_back(superellipse_ring(s.x, s.hw, s.top, s.bottom, 2.2, kAround));
  loft(b, rings, [&](int k, int m) {
    const osg::Vec3 p = (rings[k][m] + rings[k + 1][(m + 1) % kAround]) * 0.5f;
    const Station& s = kStations[k];
    const float rel = (p.z() - s.top) / (s.bottom - s.top);  // 0 top .. 1 bottom
    // The bubble: windscreen and roof glazing ahead of the door posts down to the chin, the doors'
    // windows behind.
    if (p.x() > 0.95f && rel < 0.78f && p.x() < 2.15f) return kGlass;
    if (p.x() > -0.35f && p.x() < 0.85f && rel > 0.04f && rel < 0.50f && std::abs(p.y()) > 0.45f) return kGlass;
    if (rel > 0.66f && rel < 0.74f && p.x() < 1.2f) return kTrim;
    return kPaint;
  });
}

// Fin or stabiliser panel lofted between two airfoil sections: place(f, h, k) for section k.
template <class Place>
void panel(MeshBuilder& b, Place place, const osg::Vec4& colour) {
  std::vector<std::vector<osg::Vec3>> rings;
  for (int k = 0; k < 2; ++k) rings.push_back(airfoil(0.0, 1.0, 0.12, [&](double f, double h) { return place(f, h, k); }));
  loft(b, rings, [&](int, int) { return colour; });
}

void tail(MeshBuilder& b) {
  tapered_rod(b, osg::Vec3(-2.0f, 0, -0.30f), osg::Vec3(-6.25f, 0, -0.60f), 0.21f, 0.08f, kPaint, 12);
  // Upper and lower vertical stabilisers at the boom's end, swept back.
  for (float tip_z : {-1.45f, 0.20f}) {
    panel(b, [&](double f, double h, int k) {
      const float z = k == 0 ? -0.58f : tip_z, chord = k == 0 ? 0.72f : 0.42f;
      const float le = k == 0 ? -5.78f : -6.18f;
      return osg::Vec3(le - static_cast<float>(f) * chord, static_cast<float>(h) * chord, z);
    }, tip_z < 0 ? kPaint : kTrim);
  }
  // Horizontal stabiliser ahead of the tail rotor's disc, 1.3 m span.
  panel(b, [&](double f, double h, int k) {
    const float y = k == 0 ? -0.65f : 0.65f;
    return osg::Vec3(-4.55f - static_cast<float>(f) * 0.38f, y, -0.52f - static_cast<float>(h) * 0.38f);
  }, kPaint);
  // Tail rotor gearbox and shaft out to the left.
  rod(b, osg::Vec3(-5.95f, 0.0f, -0.60f), osg::Vec3(-5.95f, -0.25f, -0.60f), 0.04f, kMetal);
}

void skids(MeshBuilder& b) {
  const float tube = 0.035f, z = kGroundZ - tube;
  for (float side : {-1.0f, 1.0f}) {
    const float y = side * kSkidY;
    rod(b, osg::Vec3(-1.50f, y, z), osg::Vec3(1.35f, y, z), tube, kMetal, 8);
    rod(b, osg::Vec3(1.35f, y, z), osg::Vec3(1.72f, y, z - 0.28f), tube, kMetal, 8);  // the upturned toe
    for (float x : {0.80f, -0.90f}) rod(b, osg::Vec3(x, y, z), osg::Vec3(x, side * 0.52f, 0.74f), 0.04f, kMetal, 8);
  }
  for (float x : {0.80f, -0.90f}) rod(b, osg::Vec3(x, -0.52f, 0.74f), osg::Vec3(x, 0.52f, 0.74f), 0.04f, kMetal, 8);
}

void mast(MeshBuilder& b, const osg::Vec3& hub) {
  tapered_rod(b, osg::Vec3(hub.x(), 0, -0.80f), osg::Vec3(hub.x(), 0, -1.20f), 0.30f, 0.10f, kPaint, 12);  // fairing
  rod(b, osg::Vec3(hub.x(), 0, -1.15f), hub + osg::Vec3(0, 0, 0.05f), 0.055f, kMetal, 8);
  rod(b, hub + osg::Vec3(0, -0.16f, 0), hub + osg::Vec3(0, 0.16f, 0), 0.07f, kDark, 8);  // teeter hinge
}

osg::ref_ptr<osg::Node> nav_lights() {
  MeshBuilder b;
  b.box(osg::Vec3(-4.78f, -0.70f, -0.56f), osg::Vec3(-4.68f, -0.65f, -0.48f), osg::Vec4(1.0f, 0.1f, 0.05f, 1));
  b.box(osg::Vec3(-4.78f, 0.65f, -0.56f), osg::Vec3(-4.68f, 0.70f, -0.48f), osg::Vec4(0.1f, 1.0f, 0.2f, 1));
  b.box(osg::Vec3(-6.62f, -0.03f, -1.47f), osg::Vec3(-6.54f, 0.03f, -1.41f), osg::Vec4(1, 1, 1, 1));
  b.box(osg::Vec3(-0.95f, -0.05f, -0.90f), osg::Vec3(-0.85f, 0.05f, -0.84f), osg::Vec4(1.0f, 0.05f, 0.05f, 1));  // beacon
  osg::ref_ptr<osg::Geode> g = to_geode(b);
  make_light(g->getOrCreateStateSet());
  return g;
}

// What the pilot in the right seat sees of the inside (ESTIMATES from cockpit photographs): the
// centre console under the instruments (their tilted board is the scene's CockpitPanel, placed by
// visual.xml), the cyclic's centre post with its T-bar grips, the pedals, the floor, the door
// posts and the roof beam.
osg::ref_ptr<osg::Node> cockpit_interior() {
  MeshBuilder b;
  const osg::Vec4 console(0.13f, 0.13f, 0.14f, 1), floor(0.20f, 0.20f, 0.21f, 1), grip(0.05f, 0.05f, 0.05f, 1);
  b.box(osg::Vec3(1.40f, -0.23f, 0.12f), osg::Vec3(1.72f, 0.23f, 0.76f), console);   // pedestal
  b.quad(osg::Vec3(0.40f, -0.62f, 0.76f), osg::Vec3(0.40f, 0.62f, 0.76f), osg::Vec3(1.40f, 0.62f, 0.76f),
         osg::Vec3(1.40f, -0.62f, 0.76f), floor);
  rod(b, osg::Vec3(1.15f, 0, 0.76f), osg::Vec3(1.15f, 0, 0.16f), 0.025f, console, 8);          // cyclic post
  rod(b, osg::Vec3(1.15f, 0, 0.16f), osg::Vec3(0.98f, 0.33f, 0.10f), 0.018f, console, 8);       // to the pilot's grip
  rod(b, osg::Vec3(1.15f, 0, 0.16f), osg::Vec3(0.98f, -0.33f, 0.10f), 0.018f, console, 8);
  for (float y : {-0.33f, 0.33f}) rod(b, osg::Vec3(0.98f, y - 0.07f, 0.10f), osg::Vec3(0.98f, y + 0.07f, 0.10f), 0.022f, grip, 8);
  for (float y : {-0.42f, -0.24f, 0.24f, 0.42f})
    b.box(osg::Vec3(1.80f, y - 0.04f, 0.50f), osg::Vec3(1.86f, y + 0.04f, 0.62f), grip);  // pedals
  for (float side : {-1.0f, 1.0f}) rod(b, osg::Vec3(0.95f, side * 0.64f, 0.45f), osg::Vec3(0.95f, side * 0.56f, -0.74f), 0.02f, console);
  rod(b, osg::Vec3(0.95f, -0.56f, -0.75f), osg::Vec3(0.95f, 0.56f, -0.75f), 0.025f, console);
  osg::ref_ptr<osg::Geode> g = to_geode(b);
  g->setNodeMask(kMaskCockpitInterior);
  return g;
}

// Blades in the rotor's own axes: the shaft along +z, blade k along azimuth 2 pi k / n.
osg::ref_ptr<osg::Node> blades(const RotorVisual& r, float chord, const osg::Vec4& colour) {
  MeshBuilder b;
  for (int k = 0; k < r.blades; ++k) {
    b.set_transform(osg::Matrixd::rotate(2.0 * std::numbers::pi * k / r.blades, osg::Vec3d(0, 0, 1)));
    b.box(osg::Vec3(0.12f * static_cast<float>(r.radius_m), -0.5f * chord, -0.015f),
          osg::Vec3(static_cast<float>(r.radius_m), 0.5f * chord, 0.015f), colour);
    b.box(osg::Vec3(0.0f, -0.3f * chord, -0.02f), osg::Vec3(0.12f * static_cast<float>(r.radius_m), 0.3f * chord, 0.02f), kDark);
  }
  return to_geode(b);
}

osg::ref_ptr<osg::Node> disc(const RotorVisual& r) {
  MeshBuilder b;
  constexpr int kSides = 48;
  const float R = static_cast<float>(r.radius_m);
  for (int k = 0; k < kSides; ++k) {
    const double a0 = 2 * std::numbers::pi * k / kSides, a1 = 2 * std::numbers::pi * (k + 1) / kSides;
    const osg::Vec3 p0(R * std::cos(a0), R * std::sin(a0), 0), p1(R * std::cos(a1), R * std::sin(a1), 0);
    b.triangle(osg::Vec3(), p0, p1, osg::Vec4(0.15f, 0.15f, 0.16f, 0.25f));
  }
  osg::ref_ptr<osg::Geode> g = to_geode(b);
  make_translucent(g->getOrCreateStateSet());
  return g;
}

}  // namespace

RotorcraftModel::Rotor RotorcraftModel::rotor(const RotorVisual& r, const osg::Vec3d& axis, float chord_m,
                                              const osg::Vec4& colour) {
  Rotor out{new osg::MatrixTransform, new osg::Switch, r.hub_body_m, axis};
  out.look->addChild(blades(r, chord_m, colour).get(), true);
  out.look->addChild(disc(r).get(), false);
  out.spin->addChild(out.look.get());
  return out;
}

void RotorcraftModel::turn(Rotor& r, double azimuth_rad, bool blurred) {
  r.spin->setMatrix(osg::Matrixd::rotate(azimuth_rad, osg::Vec3d(0, 0, 1)) *
                    osg::Matrixd::rotate(osg::Vec3d(0, 0, 1), r.axis) * osg::Matrixd::translate(r.hub));
  r.look->setValue(0, !blurred);
  r.look->setValue(1, blurred);
}

RotorcraftModel::RotorcraftModel(const AircraftVisual& v) : visual_(v), root_(new osg::MatrixTransform) {
  root_->setName("rotorcraft");
  osg::ref_ptr<osg::Group> outside = exterior_group();
  MeshBuilder body;
  cabin(body);
  tail(body);
  skids(body);
  mast(body, osg::Vec3(v.main_rotor.hub_body_m));
  outside->addChild(to_geode(body).get());
  outside->addChild(nav_lights().get());
  // Main rotor: up is body -z, and it turns counter-clockwise seen from above (American rotors);
  // blade chord 10 in (aircraft.xml). Tail rotor: its shaft along body y, 5.1 in chord.
  main_ = rotor(v.main_rotor, osg::Vec3d(0, 0, -1), 0.254f, kBlade);
  tail_ = rotor(v.tail_rotor, osg::Vec3d(0, -1, 0), 0.13f, kBlade);
  outside->addChild(main_.spin.get());
  outside->addChild(tail_.spin.get());
  root_->addChild(outside.get());
  root_->addChild(cockpit_interior().get());
  turn(main_, 0.0, false);
  turn(tail_, 0.0, false);
}

void RotorcraftModel::update(const Pose& pose, double rotor_rpm, double time_s) {
  root_->setMatrix(LocalFrame::model_matrix(pose));
  const double omega = rotor_rpm * 2.0 * std::numbers::pi / 60.0;
  // A still picture of a turning rotor starts at the azimuth of its time; then it advances by the
  // frames' time steps (at most 0.1 s: a pause or a seek does not spin it round).
  azimuth_rad_ = started_ ? azimuth_rad_ + omega * std::clamp(time_s - last_time_s_, 0.0, 0.1) : omega * time_s;
  started_ = true;
  last_time_s_ = time_s;
  const double tail_rpm = rotor_rpm * visual_.tail_rotor.gear_ratio;
  turn(main_, azimuth_rad_, rotor_rpm > kDiscRpm);
  turn(tail_, azimuth_rad_ * visual_.tail_rotor.gear_ratio, tail_rpm > kDiscRpm);
}

}  // namespace flightsim::scene
