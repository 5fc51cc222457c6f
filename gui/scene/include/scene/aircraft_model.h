#pragma once
// A Cessna 172 built in code, in body axes (x forward, y right, z down, origin at the FDM's
// reference CG; gear contacts from data/aircraft/c172/aircraft.xml): fuselage, high wing with
// struts, tail, spring-steel gear and wheels, spinner and a propeller that turns into a
// translucent disc when the engine runs, navigation lights, and the control surfaces (ailerons,
// elevator, rudder, flaps) hinged and driven from the controls.
#include <osg/MatrixTransform>
#include <osg/Switch>

#include "fdm/controls.h"
#include "scene/local_frame.h"

namespace flightsim::scene {

inline constexpr unsigned kMaskCockpitInterior = 0x2;  // drawn only in the cockpit view
inline constexpr unsigned kMaskExterior = 0x4;         // the aircraft's outside

class AircraftModel {
 public:
  AircraftModel();
  osg::MatrixTransform* node() { return root_.get(); }
  void update(const Pose& pose, const fdm::Controls& controls, double engine_rpm);

  struct Deflections {  // trailing edge down / rudder trailing edge left positive [deg]
    double elevator, aileron_left, aileron_right, flaps, rudder;
  };
  static Deflections deflections(const fdm::Controls& c);

 private:
  struct Hinge {
    osg::ref_ptr<osg::MatrixTransform> transform;
    osg::Vec3d h0, axis;  // a point of the hinge line and its unit direction (body axes)
  };
  static Hinge hinged(osg::Group* parent, osg::Node* part, const osg::Vec3d& h0, const osg::Vec3d& h1);
  static void swing(const Hinge& h, double angle_deg);

  osg::ref_ptr<osg::MatrixTransform> root_;
  Hinge elevator_, rudder_, aileron_l_, aileron_r_, flap_l_, flap_r_;
  osg::ref_ptr<osg::Switch> propeller_;  // child 0: blades (stopped), 1: disc (turning)
};

}  // namespace flightsim::scene
