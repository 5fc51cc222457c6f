#pragma once
// The whole world for one frame: terrain, airfield, buildings, trees, sky and the aircraft,
// lit by the sun of the date and time, seen from one of the views. Single-threaded: build it,
// then call update() before each frame with the snapshot to show.
#include <filesystem>
#include <memory>

#include <osg/Group>
#include <osg/Switch>
#include <osg/Uniform>

#include "fdm/heightfield_terrain.h"
#include "fdm/rt/snapshot.h"
#include "scene/aircraft_model.h"
#include "scene/camera_rig.h"
#include "scene/cockpit_panel.h"
#include "scene/local_frame.h"
#include "scene/rotorcraft_model.h"
#include "scene/shader_library.h"
#include "scene/sky_dome.h"

namespace flightsim::scene {

struct SceneOptions {
  fdm::HeightfieldParameters terrain = fdm::default_heightfield();
  std::filesystem::path shader_dir = FLIGHTSIM_SHADER_DIR;
  bool trees = true;
  bool buildings = true;
};

struct FrameRequest {
  View view = View::Chase;
  ViewParameters view_parameters;
  int day_of_year = 172;        // 21 June
  double local_time_h = 12.0;   // civil time at the airfield (UTC + its offset)
  double visibility_m = 40000.0;
  double aspect = 4.0 / 3.0;    // width / height of the viewport
  bool show_aircraft = true;    // false: the camera geometry alone (tests)
};

/// What the renderer applies to its camera.
struct FrameCamera {
  osg::Matrixd view, projection;
  unsigned cull_mask = ~0u;
  /// For osg::Camera::setLODScale: the levels of detail are chosen for a 55 deg field of view; a
  /// narrower one (the tower's zoom) magnifies, so it scales the distances down.
  float lod_scale = 1.0f;
  CameraSetup setup;
};

class Scene {
 public:
  explicit Scene(const SceneOptions& options = {});

  osg::Group* root() { return root_.get(); }
  osg::Node* terrain_node() { return terrain_node_.get(); }
  const fdm::HeightfieldTerrain& terrain() const { return *terrain_; }
  std::shared_ptr<const fdm::HeightfieldTerrain> shared_terrain() const { return terrain_; }
  const LocalFrame& frame() const { return frame_; }
  ShaderLibrary& shaders() { return shaders_; }

  /// Draws the aircraft of this folder (data/aircraft/<name>): the model its visual.xml names, the
  /// fixed-wing one without a visual.xml. Throws fdm::FileError for a malformed visual.xml (the
  /// scene keeps its aircraft). The default is the C172.
  void set_aircraft(const std::filesystem::path& aircraft_dir);

  /// The cockpit of the aircraft drawn: its seat (eye point, head's rest) and panel.
  const CockpitVisual& seat() const { return seat_; }
  const CockpitPanel& panel() const { return *panel_; }

  /// Places the aircraft and the camera and sets the light for a snapshot.
  FrameCamera update(const fdm::rt::Snapshot& s, const FrameRequest& r);

 private:
  /// The sun in the vehicle's level frame (its east, north, up), the vehicle and the view.
  void set_light(const osg::Vec3d& sun_level, const Pose& pose, const osg::Matrixd& view, double visibility_m);
  osg::ref_ptr<osg::Uniform> uniform(const char* name, const osg::Vec3& v);

  std::shared_ptr<const fdm::HeightfieldTerrain> terrain_;
  LocalFrame frame_;
  ShaderLibrary shaders_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::Node> terrain_node_;
  SkyDome sky_;
  AircraftModel aircraft_;
  std::unique_ptr<RotorcraftModel> rotorcraft_;  // when set, drawn instead of aircraft_
  osg::ref_ptr<osg::Group> vehicle_;             // holds the one drawn
  CockpitVisual seat_;
  std::unique_ptr<CockpitPanel> panel_;
  osg::ref_ptr<osg::MatrixTransform> cockpit_;   // the panel, placed in body axes
  osg::ref_ptr<osg::Switch> runway_lights_;      // on at dusk
  osg::Vec3d tower_eye_;
  osg::ref_ptr<osg::Uniform> sun_level_, sun_eye_, up_eye_, sun_colour_, ambient_, zenith_, horizon_sun_,
      horizon_away_, ground_haze_, fog_density_, night_;
};

}  // namespace flightsim::scene
