#pragma once
// The views: where the camera is and where it looks, in double precision, for a vehicle pose.
#include <optional>
#include <string>

#include <osg/Matrixd>

#include "scene/aircraft_visual.h"
#include "scene/local_frame.h"

namespace flightsim::scene {

enum class View { Cockpit, Chase, Orbit, Tower };
std::optional<View> view_from_name(const std::string& name);
const char* view_name(View v);

struct ViewParameters {
  // The pilot's head turned from its rest (the seat's head_pitch_deg): right and up positive [deg].
  double cockpit_yaw_deg = 0.0;
  double cockpit_pitch_deg = 0.0;
  std::optional<CockpitVisual> seat;  // the eye point and the head's rest; the scene sets the aircraft's
  double chase_distance_m = 16.0, chase_height_m = 3.5;
  double orbit_azimuth_deg = 140.0;  // from the nose, clockwise seen from above
  double orbit_elevation_deg = 12.0, orbit_distance_m = 22.0;
  osg::Vec3d tower_eye;              // set by the scene: the tower cab
};

struct CameraSetup {
  osg::Matrixd view;    // world (local ENU) to eye
  osg::Vec3d eye;       // in the local frame
  double vfov_deg = 50.0;
  double near_m = 1.0, far_m = 40000.0;
};

CameraSetup camera_for(View v, const Pose& pose, const ViewParameters& p);

// Panning the cockpit view (the mouse, a hat switch, a key). The head turns within the neck's
// reach: yaw +-kHeadYawLimitDeg, pitch +-kHeadPitchLimitDeg from the rest.
inline constexpr double kHeadYawLimitDeg = 160.0, kHeadPitchLimitDeg = 60.0;
inline constexpr double kHatRateDegPerS = 90.0;  // a hat switch held turns the head this fast

/// Turns the head by yaw_deg (right) and pitch_deg (up) more, within the reach.
void pan_head(ViewParameters& p, double yaw_deg, double pitch_deg);
/// A hat switch held for dt_s seconds in a direction: x right, y up, each -1, 0 or +1 (diagonals too).
void hat_pan(ViewParameters& p, int x, int y, double dt_s);
/// Back to the rest (looking ahead, a little down).
void centre_head(ViewParameters& p);

/// The view matrix of a camera at `eye` whose axes right, up and back (unit, orthogonal, ENU) are
/// the columns of `cam`.
osg::Matrixd view_matrix(const Eigen::Matrix3d& cam, const osg::Vec3d& eye);

}  // namespace flightsim::scene
