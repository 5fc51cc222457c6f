#include "flightsim/input/mapping_file.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <type_traits>

#include "fdm/file_error.h"

namespace flightsim::input {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

constexpr int kVersion = 1;

std::string in_quotes(std::string_view s) { return "\"" + std::string(s) + "\""; }

// Reads the attributes of one element, each checked; errors name the file, line and element.
class ElementReader {
 public:
  ElementReader(const fs::path& file, const XMLElement& e) : file_(file), e_(e) {}

  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw fdm::FileError(file_, e_.GetLineNum(), e_.Name(), expected, found);
  }

  /// Every attribute must be one of `known`.
  void only(std::initializer_list<std::string_view> known) const {
    for (const auto* a = e_.FirstAttribute(); a; a = a->Next())
      if (std::find(known.begin(), known.end(), std::string_view(a->Name())) == known.end())
        fail("one of the attributes " + list(known), "attribute " + in_quotes(a->Name()));
  }

  const char* raw(const char* attr) const { return e_.Attribute(attr); }

  std::string_view text(const char* attr) const {
    const char* v = e_.Attribute(attr);
    if (!v) fail(std::string("attribute ") + attr, "none");
    return v;
  }

  int integer(const char* attr, int lo, int hi, int fallback) const { return ranged(attr, lo, hi, fallback); }
  double number(const char* attr, double lo, double hi, double fallback) const { return ranged(attr, lo, hi, fallback); }

  bool boolean(const char* attr, bool fallback) const {
    const char* v = e_.Attribute(attr);
    if (!v) return fallback;
    const std::string_view s(v);
    if (s == "true") return true;
    if (s == "false") return false;
    fail(std::string(attr) + " = true or false", in_quotes(s));
  }

  template <class T, class F>
  T named(const char* attr, F&& lookup, const char* what) const {
    const std::string_view s = text(attr);
    if (auto x = lookup(s)) return *x;
    fail(std::string(attr) + " = " + what, in_quotes(s));
  }

 private:
  // A number in [lo, hi] (finite), or the fallback when the attribute is absent.
  template <class T>
  T ranged(const char* attr, T lo, T hi, T fallback) const {
    const char* v = e_.Attribute(attr);
    if (!v) return fallback;
    const std::string_view s(v);
    T x{};
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (ec == std::errc() && end == s.data() + s.size() && std::isfinite(double(x)) && x >= lo && x <= hi) return x;
    std::ostringstream range;
    range << attr << (std::is_integral_v<T> ? " = a whole number from " : " = a number from ") << lo << " to " << hi;
    fail(range.str(), in_quotes(s));
  }

  static std::string list(std::initializer_list<std::string_view> names) {
    std::string out;
    for (auto n : names) out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
  }

  const fs::path& file_;
  const XMLElement& e_;
};

// A device name for people: control characters (which XML would not keep as they are) become
// spaces, so a name reads back exactly as written.
std::string printable(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return s;
}

// The input an element refers to: index="N" (joystick) or name="leftx" (controller).
int input_index(const ElementReader& r, DeviceKind kind, bool axis) {
  if (kind == DeviceKind::Joystick) {
    if (r.raw("name")) r.fail("index=\"N\" (a joystick's inputs are numbered)", "a name attribute");
    if (!r.raw("index")) r.fail("attribute index", "none");
    return r.integer("index", 0, kMaxJoystickInput, 0);
  }
  if (r.raw("index")) r.fail("name=\"...\" (a controller's inputs are named, e.g. leftx or a)", "an index attribute");
  return axis ? r.named<int>("name", controller_axis_from_name, "a controller axis name (leftx, lefty, rightx, righty, lefttrigger, righttrigger)")
              : r.named<int>("name", controller_button_from_name, "a controller button name (a, b, x, y, back, start, dpup, ...)");
}

AxisBinding read_axis(const ElementReader& r, DeviceKind kind) {
  r.only({"index", "name", "action", "invert", "dead_zone", "expo", "min", "centre", "max"});
  AxisBinding b;
  b.axis = input_index(r, kind, true);
  b.action = r.named<AxisAction>("action", axis_action_from_name,
                                 "an axis action (pitch, roll, yaw, throttle, mixture, collective, brake_left, brake_right)");
  b.curve.invert = r.boolean("invert", false);
  b.curve.dead_zone = r.number("dead_zone", 0.0, kMaxDeadZone, 0.0);
  b.curve.expo = r.number("expo", 0.0, 1.0, 0.0);
  const AxisCalibration d;
  b.calibration.raw_min = r.integer("min", kRawAxisMin, kRawAxisMax, d.raw_min);
  b.calibration.raw_centre = r.integer("centre", kRawAxisMin, kRawAxisMax, d.raw_centre);
  b.calibration.raw_max = r.integer("max", kRawAxisMin, kRawAxisMax, d.raw_max);
  const AxisCalibration& c = b.calibration;
  if (!(c.raw_min < c.raw_max))
    r.fail("min < max", std::to_string(c.raw_min) + " and " + std::to_string(c.raw_max));
  if (is_bipolar(b.action) && !(c.raw_min < c.raw_centre && c.raw_centre < c.raw_max))
    r.fail("min < centre < max for a centred action", std::to_string(c.raw_min) + ", " +
                                                          std::to_string(c.raw_centre) + ", " + std::to_string(c.raw_max));
  return b;
}

ButtonAction read_button_action(const ElementReader& r) {
  return r.named<ButtonAction>("action", button_action_from_name,
                               "a button action (brakes, flaps_down, trim_up, pause, view_next, ...)");
}

ButtonBinding read_button(const ElementReader& r, DeviceKind kind) {
  r.only({"index", "name", "action"});
  ButtonBinding b;
  b.button = input_index(r, kind, false);
  b.action = read_button_action(r);
  return b;
}

HatBinding read_hat(const ElementReader& r, DeviceKind kind) {
  r.only({"index", "direction", "action"});
  if (kind == DeviceKind::Controller) r.fail("axis or button (a controller's d-pad is buttons dpup ...)", "hat");
  HatBinding b;
  b.hat = input_index(r, kind, false);
  b.direction = r.named<HatDirection>("direction", hat_direction_from_name, "up, right, down or left");
  b.action = read_button_action(r);
  return b;
}

DeviceMapping read_device(const fs::path& file, const XMLElement& e) {
  const ElementReader r(file, e);
  r.only({"guid", "name", "kind"});
  DeviceMapping m;
  m.guid = std::string(r.text("guid"));
  if (!is_valid_guid(m.guid)) r.fail("guid = 32 hexadecimal digits (an SDL joystick GUID)", in_quotes(m.guid));
  std::transform(m.guid.begin(), m.guid.end(), m.guid.begin(), [](unsigned char c) { return std::tolower(c); });
  if (const char* n = r.raw("name")) m.name = printable(n);
  m.kind = r.named<DeviceKind>(
      "kind",
      [](std::string_view s) -> std::optional<DeviceKind> {
        if (s == "joystick") return DeviceKind::Joystick;
        if (s == "controller") return DeviceKind::Controller;
        return std::nullopt;
      },
      "joystick or controller");
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    const ElementReader cr(file, *c);
    const std::string_view tag = c->Name();
    if (const XMLElement* inner = c->FirstChildElement())
      cr.fail("an empty element (settings are attributes)", "<" + std::string(inner->Name()) + "> inside it");
    if (tag == "axis") m.axes.push_back(read_axis(cr, m.kind));
    else if (tag == "button") m.buttons.push_back(read_button(cr, m.kind));
    else if (tag == "hat") m.hats.push_back(read_hat(cr, m.kind));
    else throw fdm::FileError(file, c->GetLineNum(), c->Name(), "axis, button or hat inside <device>", "<" + std::string(tag) + ">");
  }
  return m;
}

std::string utc_stamp() {
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  const auto day = std::chrono::floor<std::chrono::days>(now);
  const std::chrono::year_month_day ymd(day);
  const std::chrono::hh_mm_ss hms(now - day);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d%02u%02uT%02ld%02ld%02ldZ", int(ymd.year()), unsigned(ymd.month()),
                unsigned(ymd.day()), long(hms.hours().count()), long(hms.minutes().count()),
                long(hms.seconds().count()));
  return buf;
}

// A new name beside `file` for its corrupt copy: never one that exists.
fs::path aside_name(const fs::path& file) {
  const std::string base = file.string() + ".corrupt-" + utc_stamp();
  fs::path p = base;
  for (int n = 2; fs::exists(p); ++n) p = base + "-" + std::to_string(n);
  return p;
}

}  // namespace

const DeviceMapping* MappingSet::find(std::string_view guid) const {
  auto it = std::find_if(devices_.begin(), devices_.end(), [&](const DeviceMapping& m) { return m.guid == guid; });
  return it == devices_.end() ? nullptr : &*it;
}

void MappingSet::set(DeviceMapping m) {
  auto it = std::find_if(devices_.begin(), devices_.end(), [&](const DeviceMapping& d) { return d.guid == m.guid; });
  if (it == devices_.end()) devices_.push_back(std::move(m));
  else *it = std::move(m);
}

bool MappingSet::reset(std::string_view guid) {
  return std::erase_if(devices_, [&](const DeviceMapping& d) { return d.guid == guid; }) > 0;
}

DeviceMapping MappingSet::mapping_for(const DeviceInfo& device) const {
  if (const DeviceMapping* m = find(device.guid); m && m->kind == device.kind) return *m;
  return default_mapping(device);
}

MappingSet parse_mappings(std::string_view xml, const fs::path& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw fdm::FileError(file, doc.ErrorLineNum(), "", "well-formed XML", doc.ErrorStr() ? doc.ErrorStr() : "an XML error");
  const XMLElement* root = doc.RootElement();
  if (!root) throw fdm::FileError(file, 0, "", "an <input> element", "no element");
  const ElementReader r(file, *root);
  if (std::string_view(root->Name()) != "input") r.fail("<input> as the root element", "<" + std::string(root->Name()) + ">");
  r.only({"version"});
  if (!r.raw("version")) r.fail("attribute version", "none");
  r.integer("version", kVersion, kVersion, kVersion);
  MappingSet set;
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "device")
      throw fdm::FileError(file, e->GetLineNum(), e->Name(), "<device> inside <input>", "<" + std::string(e->Name()) + ">");
    DeviceMapping m = read_device(file, *e);
    if (set.find(m.guid)) ElementReader(file, *e).fail("each guid once", "guid " + m.guid + " a second time");
    set.set(std::move(m));
  }
  return set;
}

std::string format_mappings(const MappingSet& set) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  XMLElement* root = doc.NewElement("input");
  root->SetAttribute("version", kVersion);
  doc.InsertEndChild(root);
  for (const DeviceMapping& m : set.devices()) {
    XMLElement* d = root->InsertNewChildElement("device");
    d->SetAttribute("guid", m.guid.c_str());
    if (!m.name.empty()) d->SetAttribute("name", printable(m.name).c_str());
    d->SetAttribute("kind", std::string(name(m.kind)).c_str());
    const bool ctl = m.kind == DeviceKind::Controller;
    for (const AxisBinding& b : m.axes) {
      XMLElement* x = d->InsertNewChildElement("axis");
      if (ctl) x->SetAttribute("name", std::string(controller_axis_name(b.axis)).c_str());
      else x->SetAttribute("index", b.axis);
      x->SetAttribute("action", std::string(name(b.action)).c_str());
      x->SetAttribute("invert", b.curve.invert);
      x->SetAttribute("dead_zone", b.curve.dead_zone);
      x->SetAttribute("expo", b.curve.expo);
      x->SetAttribute("min", b.calibration.raw_min);
      x->SetAttribute("centre", b.calibration.raw_centre);
      x->SetAttribute("max", b.calibration.raw_max);
    }
    for (const ButtonBinding& b : m.buttons) {
      XMLElement* x = d->InsertNewChildElement("button");
      if (ctl) x->SetAttribute("name", std::string(controller_button_name(b.button)).c_str());
      else x->SetAttribute("index", b.button);
      x->SetAttribute("action", std::string(name(b.action)).c_str());
    }
    for (const HatBinding& b : m.hats) {
      XMLElement* x = d->InsertNewChildElement("hat");
      x->SetAttribute("index", b.hat);
      x->SetAttribute("direction", std::string(name(b.direction)).c_str());
      x->SetAttribute("action", std::string(name(b.action)).c_str());
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

fs::path default_mapping_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  fs::path base;
  if (xdg && fs::path(xdg).is_absolute()) base = xdg;
  else if (const char* home = std::getenv("HOME")) base = fs::path(home) / ".config";
  else base = ".config";
  return base / "flightsim" / "input.xml";
}

LoadResult load_mappings(const fs::path& file) {
  LoadResult out;
  std::ifstream in(file, std::ios::binary);
  if (!in) return out;  // no file yet: all defaults
  std::ostringstream text;
  text << in.rdbuf();
  in.close();
  try {
    out.mappings = parse_mappings(text.str(), file);
  } catch (const fdm::FileError& e) {
    out.error = e.what();
    std::error_code ec;
    out.set_aside = aside_name(file);
    fs::rename(file, out.set_aside, ec);
    if (ec) {
      out.error += " (could not move it aside: " + ec.message() + ")";
      out.set_aside.clear();
    }
  }
  return out;
}

void save_mappings(const MappingSet& set, const fs::path& file) {
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create " + file.parent_path().string() + ": " + ec.message());
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << format_mappings(set);
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
}

}  // namespace flightsim::input
