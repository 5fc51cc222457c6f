#pragma once
// A Robinson R44 built in code, in body axes (x forward, y right, z down, origin at the FDM's
// reference centre of mass; rotors from the aircraft's visual.xml): bubble cabin with its
// glazing, engine cowling, tail boom, vertical and horizontal stabilisers, the tail rotor on the
// left of the boom, skids on cross tubes, mast and a two-blade teetering main rotor that turns at
// the snapshot's rotor speed and becomes a translucent disc at speed, navigation lights.
#include <osg/MatrixTransform>
#include <osg/Switch>

#include "scene/aircraft_visual.h"
#include "scene/local_frame.h"

namespace flightsim::scene {

class RotorcraftModel {
 public:
  explicit RotorcraftModel(const AircraftVisual& v);
  osg::MatrixTransform* node() { return root_.get(); }
  /// `time_s` drives the blades' azimuth (integrated at `rotor_rpm` since the last call).
  void update(const Pose& pose, double rotor_rpm, double time_s);

  /// Above this the blades blur into a disc (a quarter of the R44's 400 rpm: the eye no longer
  /// follows a blade at 3 turns a second).
  static constexpr double kDiscRpm = 100.0;

 private:
  struct Rotor {
    osg::ref_ptr<osg::MatrixTransform> spin;  // blades about the shaft
    osg::ref_ptr<osg::Switch> look;           // child 0: blades, 1: disc
    osg::Vec3d hub, axis;                     // body axes
  };
  Rotor rotor(const RotorVisual& r, const osg::Vec3d& axis, float chord_m, const osg::Vec4& colour);
  static void turn(Rotor& r, double azimuth_rad, bool blurred);

  AircraftVisual visual_;
  osg::ref_ptr<osg::MatrixTransform> root_;
  Rotor main_, tail_;
  double azimuth_rad_ = 0.0, last_time_s_ = 0.0;
  bool started_ = false;
};

}  // namespace flightsim::scene
