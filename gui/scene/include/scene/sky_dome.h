#pragma once
// The sky: a sphere around the eye drawn after the opaque scene, on the far plane, by shaders/sky.*: the gradient
// from zenith to horizon, the glow and disc of the sun, stars at night, haze below the horizon.
#include <Eigen/Core>
#include <osg/MatrixTransform>

namespace flightsim::scene {

class SkyDome {
 public:
  explicit SkyDome(double radius_m = 20000.0);
  osg::MatrixTransform* node() { return transform_.get(); }
  /// Centred on the eye, its axes the level frame there (`enu_from_level`, columns east, north, up
  /// in the scene's ENU): its horizon is the eye's, wherever on the Earth it is.
  void follow(const osg::Vec3d& eye, const Eigen::Matrix3d& enu_from_level);

 private:
  osg::ref_ptr<osg::MatrixTransform> transform_;
};

}  // namespace flightsim::scene
