#pragma once
// The 3-D cockpit's instrument panel: the instruments of the aircraft's panel.xml (the same file,
// scales and instrument models as the 2-D panel of gui/instruments) drawn as round gauges on a
// board in body axes, their needles, cards and horizons moved by each snapshot's indications.
#include <vector>

#include <osg/Geode>
#include <osg/MatrixTransform>

#include "fdm/rt/snapshot.h"
#include "flightsim/instruments/panel_dynamics.h"
#include "flightsim/instruments/panel_spec.h"
#include "scene/aircraft_visual.h"

namespace flightsim::scene {

class CockpitPanel {
 public:
  CockpitPanel(const instruments::PanelSpec& spec, const PanelPlacement& where);

  /// In body axes: to be placed by the vehicle's model matrix.
  osg::Group* node() { return root_.get(); }
  /// Moves every instrument to the snapshot's indications (the instrument models settle on the
  /// first snapshot or after a jump in time and follow with their lags after that).
  void update(const fdm::rt::Snapshot& s);

  struct Gauge {
    instruments::InstrumentSpec spec;
    osg::Matrixd face_to_body;  // the dial's plane: u right, v up, w towards the pilot [m]
    double radius_m = 0.0;
    osg::ref_ptr<osg::MatrixTransform> place;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> moving;  // needles, card, symbol, ball
    osg::ref_ptr<osg::Geode> redrawn;                        // the attitude indicator's horizon
  };
  const std::vector<Gauge>& gauges() const { return gauges_; }
  const instruments::Indications& indications() const { return dynamics_.indications(); }

 private:
  void build(Gauge& g);
  void show(Gauge& g, const instruments::Indications& in) const;

  osg::ref_ptr<osg::Group> root_;
  std::vector<Gauge> gauges_;
  instruments::PanelDynamics dynamics_;
  double last_time_s_ = -1.0;
};

}  // namespace flightsim::scene
