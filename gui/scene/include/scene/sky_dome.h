#pragma once
// The sky: a sphere around the eye drawn after the opaque scene, on the far plane, by shaders/sky.*: the gradient
// from zenith to horizon, the glow and disc of the sun, stars at night, haze below the horizon.
#include <osg/MatrixTransform>

namespace flightsim::scene {

class SkyDome {
 public:
  explicit SkyDome(double radius_m = 20000.0);
  osg::MatrixTransform* node() { return transform_.get(); }
  void follow(const osg::Vec3d& eye) { transform_->setMatrix(osg::Matrixd::translate(eye)); }

 private:
  osg::ref_ptr<osg::MatrixTransform> transform_;
};

}  // namespace flightsim::scene
