#include "scene/aircraft_visual.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <tinyxml2.h>

#include "fdm/file_error.h"

namespace flightsim::scene {
namespace {

using tinyxml2::XMLElement;

struct Reader {
  std::filesystem::path file;

  [[noreturn]] void fail(const XMLElement* e, const std::string& expected, const std::string& found) const {
    throw fdm::FileError(file, e ? e->GetLineNum() : 0, e ? e->Name() : "visual", expected, found);
  }
  const XMLElement& child(const XMLElement& parent, const char* name) const {
    const XMLElement* c = parent.FirstChildElement(name);
    if (!c) fail(&parent, std::string("a <") + name + "> element", "none");
    return *c;
  }
  std::string text(const XMLElement& e) const { return e.GetText() ? e.GetText() : ""; }
  double positive(const XMLElement& e) const {
    std::istringstream in(text(e));
    double v = 0.0;
    std::string rest;
    if (!(in >> v) || (in >> rest) || !(v > 0.0) || v > 1e3) fail(&e, "a positive number up to 1000", "'" + text(e) + "'");
    return v;
  }
  // An element's unit attribute, where it has one, must be the one the reader converts from.
  void unit(const XMLElement& e, const char* expected) const {
    const char* u = e.Attribute("unit");
    if (u && std::string(u) != expected) fail(&e, std::string("unit=\"") + expected + "\"", std::string("unit=\"") + u + "\"");
  }
  double number(const XMLElement& e, double lo, double hi, const char* unit_name) const {
    unit(e, unit_name);
    std::istringstream in(text(e));
    double v = 0.0;
    std::string rest;
    if (!(in >> v) || (in >> rest) || !(v >= lo && v <= hi))
      fail(&e, "a number from " + std::to_string(lo) + " to " + std::to_string(hi) + " " + unit_name, "'" + text(e) + "'");
    return v;
  }
  osg::Vec3d vector(const XMLElement& e) const {
    unit(e, "m");
    std::istringstream in(text(e));
    double x = 0, y = 0, z = 0;
    std::string rest;
    if (!(in >> x >> y >> z) || (in >> rest) || std::abs(x) > 1e3 || std::abs(y) > 1e3 || std::abs(z) > 1e3)
      fail(&e, "three numbers 'x y z' in metres (body axes)", "'" + text(e) + "'");
    return {x, y, z};
  }
  RotorVisual rotor(const XMLElement& e, bool geared) const {
    RotorVisual r;
    r.hub_body_m = vector(child(e, "hub"));
    r.radius_m = positive(child(e, "radius"));
    const XMLElement& b = child(e, "blades");
    if (b.QueryIntText(&r.blades) != tinyxml2::XML_SUCCESS || r.blades < 2 || r.blades > 8)
      fail(&b, "a blade count from 2 to 8", "'" + text(b) + "'");
    if (geared) r.gear_ratio = positive(child(e, "gear_ratio"));
    return r;
  }
  // <cockpit>: every element optional, the defaults the C172's.
  CockpitVisual cockpit(const XMLElement& e) const {
    CockpitVisual c;
    if (const XMLElement* eye = e.FirstChildElement("eye")) c.eye_body_m = vector(*eye);
    if (const XMLElement* h = e.FirstChildElement("head_pitch")) c.head_pitch_deg = number(*h, -60.0, 60.0, "deg");
    if (const XMLElement* p = e.FirstChildElement("panel")) {
      if (const XMLElement* f = p->FirstChildElement("first_centre")) c.panel.first_centre_body_m = vector(*f);
      if (const XMLElement* sp = p->FirstChildElement("spacing")) c.panel.spacing_m = number(*sp, 0.02, 0.5, "m");
      if (const XMLElement* r = p->FirstChildElement("dial_radius")) c.panel.dial_radius_m = number(*r, 0.005, 0.2, "m");
      if (const XMLElement* t = p->FirstChildElement("tilt")) c.panel.tilt_deg = number(*t, -80.0, 80.0, "deg");
    }
    return c;
  }
};

}  // namespace

AircraftVisual read_aircraft_visual(const std::filesystem::path& aircraft_dir) {
  const std::filesystem::path file = aircraft_dir / "visual.xml";
  if (!std::filesystem::exists(file)) {
    if (!std::filesystem::is_directory(aircraft_dir))
      throw fdm::FileError(aircraft_dir, 0, "aircraft", "an aircraft folder", "no such folder");
    return {};
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw fdm::FileError(file, 0, "visual", "a readable file", "it cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_aircraft_visual(text.str(), file);
}

AircraftVisual parse_aircraft_visual(std::string_view xml, const std::filesystem::path& file) {
  const Reader r{file};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw fdm::FileError(file, doc.ErrorLineNum(), "visual", "well-formed XML", doc.ErrorStr() ? doc.ErrorStr() : "?");
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "visual")
    r.fail(root, "a <visual> root element", root ? std::string("<") + root->Name() + ">" : "none");
  const char* model = root->Attribute("model");
  const std::string kind = model ? model : "";
  AircraftVisual v;
  if (const XMLElement* c = root->FirstChildElement("cockpit")) v.cockpit = r.cockpit(*c);
  if (kind == "airplane") return v;
  if (kind != "rotorcraft") r.fail(root, "model=\"airplane\" or model=\"rotorcraft\"", "'" + kind + "'");
  v.kind = AircraftVisual::Kind::Rotorcraft;
  v.main_rotor = r.rotor(r.child(*root, "main_rotor"), false);
  v.tail_rotor = r.rotor(r.child(*root, "tail_rotor"), true);
  return v;
}

}  // namespace flightsim::scene
