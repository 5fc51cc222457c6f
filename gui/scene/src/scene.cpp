#include "scene/scene.h"

#include <cmath>

#include <osg/CullFace>

#include "scene/airfield_model.h"
#include "scene/airfield_objects.h"
#include "scene/noise_texture.h"
#include "scene/runway_lights.h"
#include "scene/sun.h"
#include "scene/terrain_mesh.h"

namespace flightsim::scene {
namespace {

void use_program(osg::Node* n, osg::Program* p) {
  n->getOrCreateStateSet()->setAttributeAndModes(p, osg::StateAttribute::ON);
}

// The aircraft's panel.xml, the basic flight instruments without one (as the 2-D panel).
instruments::PanelSpec panel_of(const std::filesystem::path& aircraft_dir) {
  const std::filesystem::path file = aircraft_dir / "panel.xml";
  if (std::filesystem::exists(file)) return instruments::read_panel(file);
  return instruments::parse_panel(instruments::kDefaultPanelXml, "default panel");
}

}  // namespace

osg::ref_ptr<osg::Uniform> Scene::uniform(const char* name, const osg::Vec3& v) {
  osg::ref_ptr<osg::Uniform> u = new osg::Uniform(name, v);
  root_->getOrCreateStateSet()->addUniform(u.get());
  return u;
}

Scene::Scene(const SceneOptions& o)
    : terrain_(std::make_shared<const fdm::HeightfieldTerrain>(o.terrain)),
      frame_(o.terrain.airfield.reference),
      shaders_(o.shader_dir),
      root_(new osg::Group) {
  osg::StateSet* ss = root_->getOrCreateStateSet();
  ss->setTextureAttributeAndModes(0, make_noise_texture().get());
  ss->addUniform(new osg::Uniform("u_noise", 0));
  ss->addUniform(new osg::Uniform("u_emissive", 0.0f));
  ss->addUniform(new osg::Uniform("u_noiseAmount", 0.0f));
  ss->addUniform(new osg::Uniform("u_shininess", 0.0f));
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  sun_level_ = uniform("u_sunLevel", {0, 0, 1});
  sun_eye_ = uniform("u_sunEye", {0, 0, 1});
  up_eye_ = uniform("u_upEye", {0, 1, 0});
  sun_colour_ = uniform("u_sunColour", {1, 1, 1});
  ambient_ = uniform("u_ambient", {0.3f, 0.3f, 0.3f});
  zenith_ = uniform("u_zenith", {0.2f, 0.4f, 0.8f});
  horizon_sun_ = uniform("u_horizonSun", {0.8f, 0.8f, 0.9f});
  horizon_away_ = uniform("u_horizonAway", {0.7f, 0.8f, 0.9f});
  ground_haze_ = uniform("u_groundHaze", {0.4f, 0.4f, 0.4f});
  fog_density_ = new osg::Uniform("u_fogDensity", 1e-4f);
  night_ = new osg::Uniform("u_night", 0.0f);
  ss->addUniform(fog_density_.get());
  ss->addUniform(night_.get());

  use_program(sky_.node(), shaders_.program("sky").get());
  root_->addChild(sky_.node());

  terrain_node_ = make_terrain_mesh(*terrain_, frame_);
  use_program(terrain_node_.get(), shaders_.program("terrain").get());
  terrain_node_->getOrCreateStateSet()->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
  // After the opaque objects and the paving (bins up to 0): the most costly shader runs only where
  // nothing in front of the ground hides it.
  terrain_node_->getOrCreateStateSet()->setRenderBinDetails(1, "RenderBin");
  root_->addChild(terrain_node_.get());

  osg::ref_ptr<osg::Group> objects = new osg::Group;
  use_program(objects.get(), shaders_.program("object").get());
  osg::ref_ptr<osg::Group> airfield = make_airfield(*terrain_, frame_);
  airfield->getOrCreateStateSet()->addUniform(new osg::Uniform("u_noiseAmount", 1.0f));
  airfield->getOrCreateStateSet()->setDefine("PAVING");  // shaders/object.frag
  objects->addChild(airfield.get());
  if (o.buildings) {
    osg::ref_ptr<osg::Group> buildings = make_buildings(*terrain_, frame_);
    buildings->getOrCreateStateSet()->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
    objects->addChild(buildings.get());
  }
  if (o.trees) {
    osg::ref_ptr<osg::Group> trees = make_trees(*terrain_, frame_);
    trees->getOrCreateStateSet()->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
    objects->addChild(trees.get());
  }
  runway_lights_ = make_runway_lights(*terrain_, frame_);
  objects->addChild(runway_lights_.get());
  vehicle_ = new osg::Group;
  vehicle_->setName("vehicle");
  vehicle_->getOrCreateStateSet()->addUniform(new osg::Uniform("u_shininess", 1.0f));
  vehicle_->addChild(aircraft_.node());
  objects->addChild(vehicle_.get());
  cockpit_ = new osg::MatrixTransform;
  cockpit_->setName("cockpit");
  panel_ = std::make_unique<CockpitPanel>(panel_of({}), seat_.panel);
  cockpit_->addChild(panel_->node());
  objects->addChild(cockpit_.get());
  // The aircraft and its cockpit first (before the paint, bin -3): in the cockpit view the panel
  // and the cabin hide a third of the screen, and the depth test then rejects the runway and the
  // terrain behind them before they are shaded.
  for (osg::Node* n : {static_cast<osg::Node*>(vehicle_.get()), static_cast<osg::Node*>(cockpit_.get())})
    n->getOrCreateStateSet()->setRenderBinDetails(-10, "RenderBin");
  root_->addChild(objects.get());
  tower_eye_ = tower_eye(*terrain_, frame_);
}

void Scene::set_aircraft(const std::filesystem::path& aircraft_dir) {
  const AircraftVisual v = read_aircraft_visual(aircraft_dir);
  auto panel = std::make_unique<CockpitPanel>(panel_of(aircraft_dir), v.cockpit.panel);
  cockpit_->removeChildren(0, cockpit_->getNumChildren());
  panel_ = std::move(panel);
  cockpit_->addChild(panel_->node());
  seat_ = v.cockpit;
  vehicle_->removeChildren(0, vehicle_->getNumChildren());
  rotorcraft_.reset();
  if (v.kind == AircraftVisual::Kind::Rotorcraft) {
    rotorcraft_ = std::make_unique<RotorcraftModel>(v);
    vehicle_->addChild(rotorcraft_->node());
  } else {
    vehicle_->addChild(aircraft_.node());
  }
}

void Scene::set_light(const osg::Vec3d& sun_level, const Pose& pose, const osg::Matrixd& view, double visibility_m) {
  const SkyLight L = sky_light(sun_level);
  // From the vehicle's level frame to the eye's.
  auto to_eye = [&](const osg::Vec3d& d) {
    const Eigen::Vector3d enu = pose.enu_from_level * Eigen::Vector3d(d.x(), d.y(), d.z());
    osg::Vec3 e = osg::Matrixd::transform3x3(osg::Vec3d(enu.x(), enu.y(), enu.z()), view);
    e.normalize();
    return e;
  };
  sun_level_->set(osg::Vec3(sun_level));
  sun_eye_->set(to_eye(sun_level));
  up_eye_->set(to_eye(osg::Vec3d(0, 0, 1)));
  sun_colour_->set(L.sun_colour);
  ambient_->set(L.ambient);
  zenith_->set(L.zenith);
  horizon_sun_->set(L.horizon_sun);
  horizon_away_->set(L.horizon_away);
  ground_haze_->set(L.ground_haze);
  night_->set(L.night);
  osg::StateSet* sky = sky_.node()->getOrCreateStateSet();
  if (L.night > 0.3f)  // the stars (shaders/sky.frag)
    sky->setDefine("STARS");
  else
    sky->removeDefine("STARS");
  runway_lights_->setValue(0, L.night > 0.0f);  // on from about 1 deg of sun elevation down
  // Koschmieder: the visibility is where the contrast has fallen to 2 %, exp(-3.912).
  fog_density_->set(static_cast<float>(3.912 / visibility_m));
}

FrameCamera Scene::update(const fdm::rt::Snapshot& s, const FrameRequest& r) {
  const Pose pose = frame_.pose(s);
  if (rotorcraft_)
    rotorcraft_->update(pose, s.instruments.rotor_rpm, s.time_s);
  else
    aircraft_.update(pose, s.surfaces, s.instruments.engine_rpm);
  cockpit_->setMatrix(LocalFrame::model_matrix(pose));
  panel_->update(s);
  ViewParameters vp = r.view_parameters;
  if (!vp.seat) vp.seat = seat_;
  vp.tower_eye = tower_eye_;
  FrameCamera fc;
  fc.setup = camera_for(r.view, pose, vp);
  fc.view = fc.setup.view;
  fc.projection = osg::Matrixd::perspective(fc.setup.vfov_deg, r.aspect, fc.setup.near_m, fc.setup.far_m);
  fc.lod_scale = static_cast<float>(std::tan(0.5 * osg::DegreesToRadians(fc.setup.vfov_deg)) /
                                    std::tan(0.5 * osg::DegreesToRadians(55.0)));
  fc.cull_mask = r.view == View::Cockpit ? ~0u : ~kMaskCockpitInterior;
  if (!r.show_aircraft) fc.cull_mask &= ~(kMaskCockpitInterior | kMaskExterior);
  sky_.follow(fc.setup.eye, pose.enu_from_level);
  const fdm::Geodetic& g = pose.geodetic;
  const double utc_h = r.local_time_h - terrain_->parameters().airfield.utc_offset_h;
  set_light(sun_direction_enu(g.latitude_rad, g.longitude_rad, r.day_of_year, utc_h), pose, fc.view, r.visibility_m);
  return fc;
}

}  // namespace flightsim::scene
