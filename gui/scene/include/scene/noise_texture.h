#pragma once
// A tileable 256 x 256 RGBA value-noise texture made in code (deterministic): the shaders build
// grass, crops, forest, rock, water and asphalt from it at several scales. Channel r has 4
// cells across, g 16, b 64, a 128: coarse to fine.
#include <osg/Texture2D>

namespace flightsim::scene {

osg::ref_ptr<osg::Texture2D> make_noise_texture();

}  // namespace flightsim::scene
