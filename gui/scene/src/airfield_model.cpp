#include "scene/airfield_model.h"

#include <cmath>
#include <numbers>

#include <osg/Geode>
#include <osg/PolygonOffset>

#include "scene/mesh_builder.h"
#include "runway_painter.h"

namespace flightsim::scene {
namespace {

const osg::Vec4 kAsphalt(0.23f, 0.23f, 0.24f, 1.0f), kTaxiway(0.30f, 0.30f, 0.30f, 1.0f);
const osg::Vec4 kWhite(0.92f, 0.92f, 0.90f, 1.0f), kYellow(0.90f, 0.72f, 0.10f, 1.0f);

osg::ref_ptr<osg::Geode> layer(const MeshBuilder& b, int order) {
  osg::ref_ptr<osg::Geode> g = new osg::Geode;
  g->addDrawable(b.build().get());
  osg::StateSet* ss = g->getOrCreateStateSet();
  // Coplanar with the ground: pull each layer towards the eye a little more than the last. The
  // top layer is drawn first and the terrain after all (bin 1): the depth test then rejects what
  // lies beneath before it is shaded, instead of shading the ground, the paving and the paint.
  ss->setAttributeAndModes(new osg::PolygonOffset(-1.0f * order, -2.0f * order));
  ss->setRenderBinDetails(-order, "RenderBin");
  return g;
}

// ICAO Annex 14, 5.2: the markings of one runway end, seen from the threshold.
void paint_runway_end(RunwayPainter& p, const std::string& designator, double length_m, double width_m) {
  // Threshold: 8 stripes of 30 m (for a 30 m runway), starting 6 m in, the central gap doubled.
  const int stripes = width_m >= 45 ? 12 : width_m >= 30 ? 8 : width_m >= 23 ? 6 : 4;
  const double sw = std::min(1.8, (width_m - 6.0) / (2.0 * stripes - 1.0 + 1.0));
  for (int k = 0; k < stripes / 2; ++k) {
    const double inner = sw + k * 2.0 * sw;
    p.rect(6.0, 36.0, inner, inner + sw);
    p.rect(6.0, 36.0, -inner - sw, -inner);
  }
  // Designator: 9 m digits, 12 m beyond the threshold stripes.
  p.text(designator, 48.0, 9.0);
  // Aiming point (for 1200 m <= LDA < 2400 m): from 300 m, 45 m long, 6 m wide, 18 m apart.
  const double ap = length_m >= 1200 ? 300.0 : 250.0, ap_len = length_m >= 1200 ? 45.0 : 30.0;
  const double ap_w = length_m >= 1200 ? 6.0 : 4.0, ap_gap = length_m >= 1200 ? 9.0 : 6.0;
  p.rect(ap, ap + ap_len, ap_gap, ap_gap + ap_w);
  p.rect(ap, ap + ap_len, -ap_gap - ap_w, -ap_gap);
  // Touchdown zone pairs every 150 m up to half the runway (3 pairs for 1200 m <= LDA < 1500 m,
  // the one at 300 m being the aiming point): 22.5 m stripes of 1.8 m, 1.5 m apart.
  for (double s = 150.0; s < 0.5 * length_m - 30.0; s += 150.0) {
    if (std::abs(s - ap) < 1.0) continue;
    const int n = s < 300.0 ? 3 : s < 600.0 ? 2 : 1;
    for (int k = 0; k < n; ++k) {
      const double t0 = ap_gap + k * 3.3;
      p.rect(s, s + 22.5, t0, t0 + 1.8);
      p.rect(s, s + 22.5, -t0 - 1.8, -t0);
    }
  }
}

void paint_runway(const fdm::Airfield& f, const fdm::HeightfieldTerrain& t, const LocalFrame& frame, MeshBuilder& b) {
  const fdm::PavedArea& rw = f.runway;
  const auto [d1, d2] = runway_designators(rw.heading_rad, f.magnetic_variation_rad);
  for (int end = 0; end < 2; ++end) {
    RunwayPainter p(t, frame, b, kWhite, rw, end == 1);
    paint_runway_end(p, end == 0 ? d1 : d2, rw.length_m, rw.width_m);
    // Centreline: 30 m stripes with 20 m gaps between the designators (painted from each end to
    // the middle); side stripes 0.9 m wide at the edges.
    for (double s = 66.0; s + 30.0 <= 0.5 * rw.length_m + 10.0; s += 50.0) p.rect(s, s + 30.0, -0.45, 0.45);
    p.rect(0.0, 0.5 * rw.length_m, 0.5 * rw.width_m - 1.2, 0.5 * rw.width_m - 0.3);
    p.rect(0.0, 0.5 * rw.length_m, -0.5 * rw.width_m + 0.3, -0.5 * rw.width_m + 1.2);
  }
}

void paint_taxiways(const fdm::Airfield& f, const fdm::HeightfieldTerrain& t, const LocalFrame& frame,
                    MeshBuilder& b) {
  for (const fdm::PavedArea& a : f.taxiways) {
    if (a.width_m > 50.0) continue;  // the apron has no centreline
    RunwayPainter p(t, frame, b, kYellow, a, false);
    // Connectors start on the runway centreline: their paint starts at the runway's edge.
    const bool connector = a.length_m < 100.0;
    p.rect(connector ? 0.5 * f.runway.width_m : 0.0, a.length_m, -0.08, 0.08);
    // Holding position (pattern A: two solid and two dashed lines), 30 m from the runway centreline.
    if (connector) {
      const double s = 30.0;
      for (int k = 0; k < 4; ++k) {
        const double s0 = s + k * 0.3 + (k > 1 ? 0.6 : 0.0);
        if (k < 2) {
          p.rect(s0, s0 + 0.15, -0.5 * a.width_m, 0.5 * a.width_m);
        } else {
          for (double c = -0.5 * a.width_m; c < 0.5 * a.width_m; c += 2.0) p.rect(s0, s0 + 0.15, c, c + 1.0);
        }
      }
    }
  }
}

}  // namespace

std::pair<std::string, std::string> runway_designators(double true_heading_rad, double variation_rad) {
  auto number = [](double deg) {
    int n = static_cast<int>(std::lround(std::fmod(deg + 720.0, 360.0) / 10.0));
    if (n == 0) n = 36;
    return (n < 10 ? "0" : "") + std::to_string(n);
  };
  const double mag_deg = (true_heading_rad - variation_rad) * 180.0 / std::numbers::pi;
  return {number(mag_deg), number(mag_deg + 180.0)};
}

osg::ref_ptr<osg::Group> make_airfield(const fdm::HeightfieldTerrain& t, const LocalFrame& frame) {
  const fdm::Airfield& f = t.parameters().airfield;
  MeshBuilder pavement, paint;
  pavement.set_noise_scale(1.0f / 12.0f);
  paint.set_noise_scale(1.0f / 12.0f);
  for (const fdm::PavedArea& a : f.taxiways) RunwayPainter(t, frame, pavement, kTaxiway, a, false).surface();
  MeshBuilder runway;
  runway.set_noise_scale(1.0f / 12.0f);
  RunwayPainter(t, frame, runway, kAsphalt, f.runway, false).surface();
  paint_runway(f, t, frame, paint);
  paint_taxiways(f, t, frame, paint);
  osg::ref_ptr<osg::Group> g = new osg::Group;
  g->setName("airfield");
  g->addChild(layer(pavement, 1).get());
  g->addChild(layer(runway, 2).get());
  g->addChild(layer(paint, 3).get());
  return g;
}

}  // namespace flightsim::scene
