#pragma once
// Renders a Scene into memory with OSMesa (software GL, no display): one context of a fixed size
// for the renderer's life. Single-threaded.
#include <memory>

#include <osg/Image>
#include <osgViewer/Viewer>

#include "fdm/rt/snapshot.h"
#include "scene/scene.h"

namespace flightsim::render {

class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);  // throws std::runtime_error if OSMesa fails
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Draws one frame of `scene` for the snapshot (the first frame of a scene also checks its
  /// shaders: scene::ShaderError if one fails to compile or link).
  scene::FrameCamera draw(scene::Scene& scene, const fdm::rt::Snapshot& s, scene::FrameRequest r);
  /// Compiles every shader variant of `scene` before its first frame (scene::warm_up_shaders), so
  /// that no later frame waits for one; checks its shaders as draw() does.
  void warm_up(scene::Scene& scene, const fdm::rt::Snapshot& s, scene::FrameRequest r);
  /// draw() and read the frame back (top row first in the PNG).
  osg::ref_ptr<osg::Image> render(scene::Scene& scene, const fdm::rt::Snapshot& s, const scene::FrameRequest& r);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void attach(scene::Scene& scene);  // the scene drawn from now on; its shaders checked when it changes
  struct Context;
  int width_, height_;
  std::unique_ptr<Context> context_;
  osg::ref_ptr<osgViewer::Viewer> viewer_;
};

}  // namespace flightsim::render
