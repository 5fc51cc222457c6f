#include "scene/cockpit_panel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cockpit_gauges.h"
#include "scene/aircraft_model.h"

namespace flightsim::scene {
namespace {

using instruments::InstrumentKind;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;  // rad/s per rpm
constexpr double kFt = 0.3048;
const osg::Vec4 kNeedle(0.95f, 0.95f, 0.92f, 1), kBoard(0.11f, 0.11f, 0.12f, 1);

// The panel's plane in body axes: u = body y (right), v up the face, w its normal towards the
// pilot; tilted back by `tilt` about u.
osg::Matrixd panel_frame(const PanelPlacement& p) {
  const double t = p.tilt_deg * kDeg;
  const osg::Vec3d u(0, 1, 0), v(std::sin(t), 0, -std::cos(t)), w(-std::cos(t), 0, -std::sin(t));
  const osg::Vec3d& o = p.first_centre_body_m;
  return osg::Matrixd(u.x(), u.y(), u.z(), 0, v.x(), v.y(), v.z(), 0, w.x(), w.y(), w.z(), 0, o.x(), o.y(), o.z(), 1);
}

// The dial of a needle instrument, its needle values in the scale's SI unit.
bool is_dial(InstrumentKind k) {
  return k == InstrumentKind::Airspeed || k == InstrumentKind::VerticalSpeed || k == InstrumentKind::Tachometer ||
         k == InstrumentKind::ManifoldPressure || k == InstrumentKind::DualTachometer ||
         k == InstrumentKind::FuelQuantity;
}

std::vector<double> dial_values(const instruments::InstrumentSpec& s, const instruments::Indications& in) {
  switch (s.kind) {
    case InstrumentKind::Airspeed: return {in.airspeed_mps};
    case InstrumentKind::VerticalSpeed: return {in.vertical_speed_mps};
    case InstrumentKind::Tachometer: return {in.engine_rpm * kRpm};
    case InstrumentKind::ManifoldPressure: return {in.manifold_pressure_Pa};
    case InstrumentKind::DualTachometer:  // engine and rotor in fractions of their 100 %
      return {in.engine_rpm * kRpm / s.full_scale, in.rotor_rpm * kRpm / s.full_scale_2};
    case InstrumentKind::FuelQuantity: {  // volume per tank, the fuel split evenly
      const double per_tank = in.fuel_kg / s.density_kg_m3 / std::max(1, s.tanks);
      return std::vector<double>(static_cast<std::size_t>(std::max(1, s.tanks)), per_tank);
    }
    default: return {};
  }
}

// The altimeter's dial: 0 to 1000 ft once round, numbers every 100 ft.
instruments::DialScale altimeter_scale() {
  instruments::DialScale s;
  s.min = 0.0;
  s.max = 1000.0 * kFt;
  s.start_deg = 0.0;
  s.sweep_deg = 360.0;
  s.major = s.label_every = s.label_unit = 100.0 * kFt;
  s.minor = 20.0 * kFt;
  return s;
}

std::uint32_t warning_mask(const std::string& name) { return name == "low_rotor_rpm" ? fdm::kWarningLowRotorRpm : 0u; }

}  // namespace

CockpitPanel::CockpitPanel(const instruments::PanelSpec& spec, const PanelPlacement& where)
    : root_(new osg::Group), dynamics_(spec.dynamics) {
  root_->setName("cockpit panel");
  root_->setNodeMask(kMaskCockpitInterior);
  // Self-lit in part: the faces stay readable in the cabin's shade (and lit at night, as by
  // post lights).
  root_->getOrCreateStateSet()->addUniform(new osg::Uniform("u_emissive", 0.45f));
  const osg::Matrixd frame = panel_frame(where);
  int rows = 1;
  for (const instruments::InstrumentSpec& s : spec.instruments) {
    Gauge g;
    g.spec = s;
    g.radius_m = where.dial_radius_m;
    g.face_to_body = osg::Matrixd::translate(s.column * where.spacing_m, -s.row * where.spacing_m, 0.0) * frame;
    build(g);
    root_->addChild(g.place.get());
    gauges_.push_back(std::move(g));
    rows = std::max(rows, s.row + 1);
  }
  // The board the instruments sit in, a little behind their faces.
  MeshBuilder board;
  board.set_transform(frame);
  const double m = 0.6 * where.spacing_m, sp = where.spacing_m;
  board.box(osg::Vec3(static_cast<float>(-m), static_cast<float>(-(rows - 1) * sp - m), -0.02f),
            osg::Vec3(static_cast<float>((spec.columns - 1) * sp + m), static_cast<float>(m), -0.002f), kBoard);
  osg::ref_ptr<osg::Geode> b = gauges::geode(board);
  b->getOrCreateStateSet()->addUniform(new osg::Uniform("u_emissive", 0.0f));
  root_->addChild(b.get());
}

namespace {

// The flaps' dial: the needle from 2 o'clock (up) through 90 deg to full travel, a mark and a
// number every 10 deg of flap (the 2-D gauge's marks), the value being the flaps' fraction.
instruments::DialScale flaps_scale(double travel_rad) {
  instruments::DialScale s;
  const double travel_deg = travel_rad > 0.0 ? travel_rad / kDeg : 30.0;
  s.min = 0.0;
  s.max = 1.0;
  s.start_deg = 60.0;
  s.sweep_deg = 90.0;
  s.major = s.label_every = 10.0 / travel_deg;
  s.label_unit = 1.0 / travel_deg;  // a label reads degrees of flap
  return s;
}

}  // namespace

void CockpitPanel::build(Gauge& g) {
  const double R = g.radius_m;
  g.place = new osg::MatrixTransform(g.face_to_body);
  MeshBuilder face;
  gauges::dial_face(face, R);
  auto add_moving = [&](osg::ref_ptr<osg::MatrixTransform> t) {
    g.place->addChild(t.get());
    g.moving.push_back(t);
  };
  auto add_fixed = [&](const MeshBuilder& b) { g.place->addChild(gauges::geode(b).get()); };
  // A part drawn by `draw` at size r that moves as a whole (a card, a symbol, the ball).
  auto add_moving_part = [&](void (*draw)(MeshBuilder&, double), double r) {
    MeshBuilder part;
    draw(part, r);
    osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform;
    t->addChild(gauges::geode(part).get());
    add_moving(t);
  };
  const InstrumentKind k = g.spec.kind;
  if (is_dial(k)) {
    gauges::dial_scale(face, g.spec.scale, R);
    gauges::dial_labels(face, g.spec.scale, R);
    const std::size_t n = dial_values(g.spec, {}).size();
    for (std::size_t i = 0; i < n; ++i)  // the dual tachometer's rotor needle is the shorter
      add_moving(gauges::needle((i == 0 ? 0.88 : 0.70) * R, 0.055 * R, 0.15 * R, kNeedle, 0.0015 + 0.001 * i));
  } else if (k == InstrumentKind::Altimeter) {
    const instruments::DialScale s = altimeter_scale();
    gauges::dial_scale(face, s, R);
    gauges::dial_labels(face, s, R);
    add_moving(gauges::needle(0.55 * R, 0.10 * R, 0.10 * R, kNeedle, 0.0015));  // thousands
    add_moving(gauges::needle(0.92 * R, 0.025 * R, 0.0, kNeedle, 0.0020));      // ten thousands
    add_moving(gauges::needle(0.88 * R, 0.055 * R, 0.15 * R, kNeedle, 0.0025)); // hundreds
  } else if (k == InstrumentKind::Attitude) {
    g.redrawn = new osg::Geode;
    g.place->addChild(g.redrawn.get());
    MeshBuilder symbol;
    gauges::attitude_symbol(symbol, R);
    add_fixed(symbol);
  } else if (k == InstrumentKind::Heading) {
    add_moving_part(gauges::compass_card, R);
    MeshBuilder symbol;
    gauges::heading_symbol(symbol, R);
    add_fixed(symbol);
  } else if (k == InstrumentKind::TurnCoordinator) {
    gauges::turn_face(face, R);
    add_moving_part(gauges::turn_symbol, R);
    add_moving_part(gauges::dial_face, 0.055 * R);  // the ball: a small black disc in its tube
  } else if (k == InstrumentKind::FlapsTrim) {
    const instruments::DialScale s = flaps_scale(g.spec.flap_travel_rad);
    gauges::dial_scale(face, s, R);
    gauges::dial_labels(face, s, R);
    add_moving(gauges::needle(0.80 * R, 0.06 * R, 0.1 * R, kNeedle, 0.0015));
  } else if (k == InstrumentKind::WarningLight) {
    // The unlit lens in its grey frame on the face (without it the face is an empty black dial);
    // the lit lamp is moved out in front of it.
    face.box(osg::Vec3(-0.58f * R, -0.38f * R, 0.0001f), osg::Vec3(0.58f * R, 0.38f * R, 0.0005f), osg::Vec4(0.45f, 0.45f, 0.45f, 1));
    face.box(osg::Vec3(-0.5f * R, -0.3f * R, 0.0002f), osg::Vec3(0.5f * R, 0.3f * R, 0.0008f), osg::Vec4(0.30f, 0.06f, 0.04f, 1));
    osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform;  // lit: moved out of the face
    MeshBuilder lamp;
    lamp.box(osg::Vec3(-0.5f * R, -0.3f * R, -0.004f), osg::Vec3(0.5f * R, 0.3f * R, 0.0f), osg::Vec4(1.0f, 0.15f, 0.08f, 1));
    osg::ref_ptr<osg::Geode> lg = gauges::geode(lamp);
    lg->getOrCreateStateSet()->addUniform(new osg::Uniform("u_emissive", 1.0f));
    t->addChild(lg.get());
    add_moving(t);
  }
  add_fixed(face);
}

void CockpitPanel::show(Gauge& g, const instruments::Indications& in) const {
  const double R = g.radius_m;
  switch (g.spec.kind) {
    case InstrumentKind::Altimeter: {
      const double ft = in.altitude_m / kFt;
      gauges::point(g.moving[0].get(), ft / 10000.0 * 360.0);
      gauges::point(g.moving[1].get(), ft / 100000.0 * 360.0);
      gauges::point(g.moving[2].get(), ft / 1000.0 * 360.0);
      return;
    }
    case InstrumentKind::Attitude: {
      MeshBuilder ball;
      gauges::attitude_ball(ball, 0.97 * R, in.pitch_rad / kDeg, in.roll_rad / kDeg);
      g.redrawn->removeDrawables(0, g.redrawn->getNumDrawables());
      g.redrawn->addDrawable(ball.build().get());
      return;
    }
    case InstrumentKind::Heading: gauges::point(g.moving[0].get(), -in.heading_rad / kDeg); return;
    case InstrumentKind::TurnCoordinator: {
      // 20 deg of bank at the standard rate (3 deg/s), stopped at 40 (the 2-D panel's gauge).
      gauges::point(g.moving[0].get(), std::clamp(in.turn_rate_rps / kDeg / 3.0 * 20.0, -40.0, 40.0));
      // The ball at its tube's ends at 14 deg (the 2-D gauge's stop).
      const double u = std::clamp(in.ball_rad / kDeg, -14.0, 14.0) / 14.0 * 0.30 * R;
      g.moving[1]->setMatrix(osg::Matrixd::translate(u, -0.48 * R, 0.0008));
      return;
    }
    case InstrumentKind::FlapsTrim:
      gauges::point(g.moving[0].get(), flaps_scale(g.spec.flap_travel_rad).angle_deg(in.flaps));
      return;
    case InstrumentKind::WarningLight: {
      const bool lit = (in.warnings & warning_mask(g.spec.warning)) != 0;
      g.moving[0]->setMatrix(osg::Matrixd::translate(0.0, 0.0, lit ? 0.005 : -0.01));
      return;
    }
    default: break;
  }
  const std::vector<double> v = dial_values(g.spec, in);
  for (std::size_t i = 0; i < v.size() && i < g.moving.size(); ++i) {
    const double a = g.spec.scale.angle_deg(v[i]);
    // Two fuel tanks: the right needle mirrors the scale.
    gauges::point(g.moving[i].get(), g.spec.kind == InstrumentKind::FuelQuantity && i == 1 ? -a : a);
  }
}

void CockpitPanel::update(const fdm::rt::Snapshot& s) {
  const double dt = s.time_s - last_time_s_;
  // A repeated or earlier time, or a jump, is a new picture: the models start settled.
  if (last_time_s_ < 0.0 || dt <= 0.0 || dt > 1.0)
    dynamics_.reset(s);
  else
    dynamics_.advance(s, dt);
  last_time_s_ = s.time_s;
  for (Gauge& g : gauges_) show(g, dynamics_.indications());
}

}  // namespace flightsim::scene
