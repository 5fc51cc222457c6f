#pragma once
// The views: where the camera is and where it looks, in double precision, for a vehicle pose.
#include <optional>
#include <string>

#include <osg/Matrixd>

#include "scene/local_frame.h"

namespace flightsim::scene {

enum class View { Cockpit, Chase, Orbit, Tower };
std::optional<View> view_from_name(const std::string& name);
const char* view_name(View v);

struct ViewParameters {
  double cockpit_yaw_deg = 0.0;     // head turned right positive
  double cockpit_pitch_deg = -8.0;  // head tilted up positive (a pilot looks a little down the nose)
  osg::Vec3d eye_body_m{0.10, -0.36, -0.50};  // left seat, eye point relative to the body origin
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

/// The view matrix of a camera at `eye` whose axes right, up and back (unit, orthogonal, ENU) are
/// the columns of `cam`.
osg::Matrixd view_matrix(const Eigen::Matrix3d& cam, const osg::Vec3d& eye);

}  // namespace flightsim::scene
