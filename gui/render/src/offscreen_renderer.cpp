#include "render/offscreen_renderer.h"

#include <cstring>
#include <stdexcept>
#include <vector>

#include <GL/osmesa.h>

#include "scene/shader_warm_up.h"

namespace flightsim::render {

struct OffscreenRenderer::Context {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // RGBA, bottom row first
};

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : width_(width), height_(height), context_(std::make_unique<Context>()) {
  if (width <= 0 || height <= 0) throw std::runtime_error("render size must be positive");
  // A compatibility-profile context (Debian's OSG is a GL2 build), 24-bit depth, 8-bit stencil.
  context_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context_->ctx) throw std::runtime_error("OSMesaCreateContextExt failed");
  context_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(context_->ctx, context_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesaMakeCurrent failed");
  viewer_ = new osgViewer::Viewer;
  viewer_->setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer_->setUpViewerAsEmbeddedInWindow(0, 0, width, height);
  osg::Camera* cam = viewer_->getCamera();
  cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  cam->setClearColor(osg::Vec4(0, 0, 0, 1));
  cam->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  viewer_->realize();
}

OffscreenRenderer::~OffscreenRenderer() {
  viewer_ = nullptr;  // releases the GL objects while the context is still current
  if (context_->ctx) OSMesaDestroyContext(context_->ctx);
}

void OffscreenRenderer::attach(scene::Scene& scene) {
  // The viewer holds the root it draws, so a new scene's root never has the address of the one
  // drawn last (a Scene's own address could be reused after it is destroyed).
  if (viewer_->getSceneData() == scene.root()) return;
  viewer_->setSceneData(scene.root());
  scene.shaders().check(*viewer_->getCamera()->getGraphicsContext()->getState());
}

void OffscreenRenderer::warm_up(scene::Scene& scene, const fdm::rt::Snapshot& s, scene::FrameRequest r) {
  attach(scene);
  r.aspect = static_cast<double>(width_) / height_;
  scene::warm_up_shaders(*viewer_, scene, s, r);
  glFinish();
}

scene::FrameCamera OffscreenRenderer::draw(scene::Scene& scene, const fdm::rt::Snapshot& s, scene::FrameRequest r) {
  attach(scene);
  r.aspect = static_cast<double>(width_) / height_;
  const scene::FrameCamera fc = scene.update(s, r);
  osg::Camera* cam = viewer_->getCamera();
  cam->setViewMatrix(fc.view);
  cam->setProjectionMatrix(fc.projection);
  cam->setCullMask(fc.cull_mask);
  cam->setLODScale(fc.lod_scale);
  viewer_->frame(s.time_s);
  glFinish();
  return fc;
}

osg::ref_ptr<osg::Image> OffscreenRenderer::render(scene::Scene& scene, const fdm::rt::Snapshot& s,
                                                    const scene::FrameRequest& r) {
  draw(scene, s, r);
  osg::ref_ptr<osg::Image> img = new osg::Image;
  img->allocateImage(width_, height_, 1, GL_RGBA, GL_UNSIGNED_BYTE);
  std::memcpy(img->data(), context_->buffer.data(), context_->buffer.size());
  // Opaque: blending (a rotor disc) and vertex colours' alpha (hangar doors) leave the buffer's
  // alpha below 1, and a viewer would show the page through the PNG there.
  for (std::size_t k = 3; k < context_->buffer.size(); k += 4) img->data()[k] = 255;
  img->setOrigin(osg::Image::BOTTOM_LEFT);
  return img;
}

}  // namespace flightsim::render
