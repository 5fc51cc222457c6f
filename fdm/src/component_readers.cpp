#include "component_readers.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fdm/aero_surface.h"
#include "fdm/fuselage.h"
#include "fdm/half_wing.h"
#include "fdm/landing_gear.h"
#include "fdm/propulsion_unit.h"
#include "fdm/stabilizer.h"
#include "fdm/table.h"

namespace fdm {
namespace {

constexpr double kRightAngle = std::numbers::pi / 2.0;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  while (!(s = trim(s)).empty()) {
    const auto end = s.find_first_of(" \t\r\n");
    out.push_back(s.substr(0, end));
    s = end == std::string_view::npos ? std::string_view() : s.substr(end);
  }
  return out;
}

bool parse_double(std::string_view token, double& v) {
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  return ec == std::errc() && ptr == token.data() + token.size() && std::isfinite(v);
}

std::string excerpt(std::string_view s) {
  constexpr std::size_t kMax = 40;
  return "'" + std::string(s.substr(0, kMax)) + (s.size() > kMax ? "...'" : "'");
}

// Turns a constructor's std::invalid_argument into a FileError naming the element.
template <class F>
auto construct(const XmlDocument& doc, const XmlElement& e, F&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& err) {
    doc.fail(e, "a valid <" + std::string(e.Name()) + ">", err.what());
  }
}

// ---- 1-D tables and coefficients -----------------------------------------------------------

struct Variable {
  const char* name;  // the x="..." of the table
  Quantity quantity;
};
constexpr Variable kAlpha{"alpha", Quantity::Angle};
constexpr Variable kBeta{"beta", Quantity::Angle};
constexpr Variable kDeflection{"deflection", Quantity::Angle};
constexpr Variable kAdvanceRatio{"J", Quantity::Dimensionless};
constexpr Variable kTipMach{"tip_mach", Quantity::Dimensionless};
constexpr Variable kHeightOverSpan{"h_over_b", Quantity::Dimensionless};

std::string unit_list(Quantity q) {
  std::string out;
  for (const auto& n : unit_names(q)) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// <table x="alpha" x_unit="deg"> rows "x y", one row per line.
Table1D read_table(const XmlDocument& doc, const XmlElement& t, const Variable& var) {
  const std::string x = doc.attribute(t, "x");
  if (x != var.name) doc.fail(t, "x=\"" + std::string(var.name) + "\"", "x=\"" + x + "\"");
  const auto x_unit = doc.optional_attribute(t, "x_unit");
  if (!x_unit && var.quantity != Quantity::Dimensionless)
    doc.fail(t, "an attribute x_unit=\"...\" (" + unit_list(var.quantity) + ")", "none");
  const auto conv = find_unit(var.quantity, x_unit.value_or(""));
  if (!conv)
    doc.fail(t, "x_unit of " + std::string(quantity_name(var.quantity)) + " (" + unit_list(var.quantity) + ")",
             "x_unit=" + excerpt(*x_unit));
  int nodes = 0;
  for (const tinyxml2::XMLNode* n = t.FirstChild(); n; n = n->NextSibling()) {
    if (!n->ToText() && !n->ToElement()) doc.fail(t, "only rows of numbers inside <table>", "a comment or other node");
    if (n->ToText() && ++nodes > 1) doc.fail(t, "only rows of numbers inside <table>", "text in several pieces (CDATA)");
  }
  // Every token: a finite number, y in the (inherited) dimensionless unit, converted to SI.
  const std::vector<double> all = doc.numbers(t, Quantity::Dimensionless);
  if (all.empty()) doc.fail(t, "at least one row x y", "none");
  const tinyxml2::XMLText* text = t.FirstChild()->ToText();
  std::vector<double> xs, ys;
  std::string_view rest = text->Value();
  // tinyxml2 gives a text node the line of its first non-blank character.
  const std::string_view leading = rest.substr(0, rest.find_first_not_of(" \t\r\n"));
  int line = text->GetLineNum() - static_cast<int>(std::count(leading.begin(), leading.end(), '\n'));
  std::string_view previous;
  for (; !rest.empty(); ++line) {
    const auto nl = rest.find('\n');
    const std::string_view row = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    const auto tok = tokens(row);
    if (tok.empty()) continue;
    if (tok.size() != 2)
      throw FileError(doc.path(), line, t.Name(), "a row of two numbers x y",
                      std::to_string(tok.size()) + (tok.size() == 1 ? " number" : " numbers") + ": " + excerpt(trim(row)));
    double raw = 0.0;
    if (!parse_double(tok[0], raw))  // already checked by numbers(); kept for safety
      throw FileError(doc.path(), line, t.Name(), "a finite number", excerpt(tok[0]));
    const double xsi = conv->to_si(raw);
    if (!std::isfinite(xsi))
      throw FileError(doc.path(), line, t.Name(), "a breakpoint that is finite in SI units", excerpt(tok[0]));
    if (!xs.empty() && !(xsi > xs.back()))
      throw FileError(doc.path(), line, t.Name(), "breakpoints x in strictly increasing order",
                      "x = " + std::string(tok[0]) + " after " + std::string(previous));
    previous = tok[0];
    xs.push_back(xsi);
    const std::size_t iy = 2 * (xs.size() - 1) + 1;
    if (iy >= all.size()) throw FileError(doc.path(), line, t.Name(), "rows of two numbers x y", "fewer numbers");
    ys.push_back(all[iy]);
  }
  return construct(doc, t, [&] { return Table1D(std::move(xs), std::move(ys)); });
}

// A coefficient element: a number (a constant) or a <table>.
Table1D read_table_or_constant(const XmlDocument& doc, const XmlElement& c, const Variable& var) {
  if (!c.FirstChildElement()) return Table1D({0.0}, {doc.number(c, Quantity::Dimensionless)});
  doc.allow_only(c, {"table"});
  for (const tinyxml2::XMLNode* n = c.FirstChild(); n; n = n->NextSibling())
    if (n->ToText() && !trim(n->Value()).empty())
      doc.fail(c, "either a number or a <table>", "both, text " + excerpt(trim(n->Value())));
  return read_table(doc, doc.child(c, "table"), var);
}

Coefficient optional_coefficient(const XmlDocument& doc, const XmlElement& parent, const char* name, const Variable& var) {
  const XmlElement* c = doc.optional_child(parent, name);
  if (!c) return {};
  return Coefficient(read_table_or_constant(doc, *c, var));
}

// ---- numbers with checks ---------------------------------------------------------------------

// A value in SI for a message: "-26269.02529 N/m".
std::string si(double v, Quantity q) {
  const std::string unit = unit_names(q).front();
  return format_number(v) + (unit == "1" ? "" : " " + unit);
}

double positive(const XmlDocument& doc, const XmlElement& parent, const char* name, Quantity q) {
  const double v = doc.child_number(parent, name, q);
  if (!(v > 0.0)) doc.fail(doc.child(parent, name), "a positive " + std::string(quantity_name(q)), si(v, q));
  return v;
}

double non_negative(const XmlDocument& doc, const XmlElement& e, double v, Quantity q) {
  if (!(v >= 0.0)) doc.fail(e, "a non-negative " + std::string(quantity_name(q)), si(v, q));
  return v;
}

double non_negative(const XmlDocument& doc, const XmlElement& parent, const char* name, Quantity q) {
  return non_negative(doc, doc.child(parent, name), doc.child_number(parent, name, q), q);
}

std::optional<double> optional_non_negative(const XmlDocument& doc, const XmlElement& parent, const char* name,
                                            Quantity q) {
  const XmlElement* c = doc.optional_child(parent, name);
  if (!c) return std::nullopt;
  return non_negative(doc, *c, doc.number(*c, q), q);
}

bool boolean(const XmlDocument& doc, const XmlElement& e) {
  const std::string t = doc.text(e);
  if (t != "true" && t != "false") doc.fail(e, "true or false", excerpt(t));
  return t == "true";
}

// A maximum deflection: 0 to 90 deg.
double deflection_limit(const XmlDocument& doc, const XmlElement& e) {
  const double v = doc.number(e, Quantity::Angle);
  if (!(v >= 0.0 && v <= kRightAngle)) doc.fail(e, "a deflection from 0 to 90 deg", format_number(v) + " rad");
  return v;
}
double max_deflection(const XmlDocument& doc, const XmlElement& parent) {
  return deflection_limit(doc, doc.child(parent, "max_deflection"));
}

// <elevator>, <ailerons>, ...: the maximum deflection (the negative one may differ) and one
// effect per radian (required).
ControlSurface read_control(const XmlDocument& doc, const XmlElement& e, const char* effect) {
  ControlSurface s;
  s.max_deflection_rad = max_deflection(doc, e);
  const XmlElement* negative = doc.optional_child(e, "max_negative_deflection");
  s.max_negative_deflection_rad = negative ? deflection_limit(doc, *negative) : s.max_deflection_rad;
  s.effect_per_rad = doc.child_number(e, effect, Quantity::PerAngle);
  return s;
}

AngleTables read_angle_tables(const XmlDocument& doc, const XmlElement& e) {
  AngleTables t;
  t.lift = optional_coefficient(doc, e, "lift_coefficient", kAlpha);
  t.drag = optional_coefficient(doc, e, "drag_coefficient", kAlpha);
  t.pitch = optional_coefficient(doc, e, "pitch_coefficient", kAlpha);
  t.side_force = optional_coefficient(doc, e, "side_force_coefficient", kBeta);
  t.roll = optional_coefficient(doc, e, "roll_coefficient", kBeta);
  t.yaw = optional_coefficient(doc, e, "yaw_coefficient", kBeta);
  return t;
}

// The specific fuel consumption has no unit kind of its own in units.h; its units are read here,
// with the same inheritance rule.
double specific_fuel_consumption(const XmlDocument& doc, const XmlElement& e) {
  struct U {
    const char* name;
    double scale;
  };
  static constexpr U kUnits[] = {{"kg/J", 1.0},
                                 {"g/kWh", 1e-3 / 3.6e6},
                                 {"lb/(hp*h)", 0.45359237 / (745.69987158227022 * 3600.0)}};
  const XmlElement* holder = &e;
  while (holder && !holder->Attribute("unit")) {
    const tinyxml2::XMLNode* p = holder->Parent();
    holder = p ? p->ToElement() : nullptr;
  }
  const std::string unit = holder ? std::string(trim(holder->Attribute("unit"))) : std::string();
  double scale = 0.0;
  for (const U& u : kUnits)
    if (unit == u.name || (unit.empty() && u.scale == 1.0)) scale = u.scale;
  if (scale == 0.0)
    doc.fail(e, "a unit of specific fuel consumption (kg/J, g/kWh, lb/(hp*h))",
             "unit=" + excerpt(unit) + (holder == &e ? "" : " (inherited from <" + std::string(holder->Name()) + ">)"));
  const std::string text = doc.text(e);  // the tokens view it
  const auto t = tokens(text);
  double v = 0.0;
  if (t.size() != 1 || !parse_double(t[0], v))
    doc.fail(e, "one finite number (specific fuel consumption)", t.size() == 1 ? excerpt(t[0]) : std::to_string(t.size()) + " numbers");
  const double si = v * scale;
  if (!(si >= 0.0) || !std::isfinite(si)) doc.fail(e, "a non-negative specific fuel consumption", excerpt(t[0]));
  return si;
}

}  // namespace

// ---- aerodynamics --------------------------------------------------------------------------

namespace {

// <ground_effect>: the span, the zero-lift drag, and the lift and drag factors of h/b.
HalfWingData::GroundEffect read_ground_effect(const XmlDocument& doc, const XmlElement& g) {
  doc.allow_only(g, {"span", "zero_lift_drag", "lift_factor", "drag_factor"});
  HalfWingData::GroundEffect ge;
  ge.span_m = positive(doc, g, "span", Quantity::Length);
  ge.zero_lift_drag = doc.optional_child_number(g, "zero_lift_drag", Quantity::Dimensionless).value_or(0.0);
  ge.lift_factor = Coefficient(read_table_or_constant(doc, doc.child(g, "lift_factor"), kHeightOverSpan));
  ge.drag_factor = optional_coefficient(doc, g, "drag_factor", kHeightOverSpan);
  return ge;
}

}  // namespace

std::unique_ptr<ForceModel> read_half_wing(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"aerodynamic_centre", "area", "chord", "lift_coefficient", "drag_coefficient",
                     "pitch_coefficient", "side_force_coefficient", "roll_coefficient", "yaw_coefficient", "flaps",
                     "ailerons", "ground_effect"});
  HalfWingData d;
  const std::string side = doc.attribute(e, "side");
  if (side != "left" && side != "right") doc.fail(e, "side=\"left\" or side=\"right\"", "side=\"" + side + "\"");
  d.side = side == "left" ? WingSide::Left : WingSide::Right;
  d.aerodynamic_centre_body_m = doc.vector3(doc.child(e, "aerodynamic_centre"), Quantity::Length);
  d.area_m2 = positive(doc, e, "area", Quantity::Area);
  d.chord_m = positive(doc, e, "chord", Quantity::Length);
  d.tables = read_angle_tables(doc, e);
  if (const XmlElement* f = doc.optional_child(e, "flaps")) {
    doc.allow_only(*f, {"max_deflection", "lift_coefficient", "drag_coefficient", "pitch_coefficient"});
    d.max_flap_rad = max_deflection(doc, *f);
    d.flap_lift = optional_coefficient(doc, *f, "lift_coefficient", kDeflection);
    d.flap_drag = optional_coefficient(doc, *f, "drag_coefficient", kDeflection);
    d.flap_pitch = optional_coefficient(doc, *f, "pitch_coefficient", kDeflection);
  }
  if (const XmlElement* a = doc.optional_child(e, "ailerons")) {
    doc.allow_only(*a, {"max_deflection", "max_negative_deflection", "lift_per_deflection", "drag_per_deflection"});
    d.aileron_lift = read_control(doc, *a, "lift_per_deflection");
    d.aileron_drag_per_rad = doc.optional_child_number(*a, "drag_per_deflection", Quantity::PerAngle).value_or(0.0);
  }
  if (const XmlElement* g = doc.optional_child(e, "ground_effect")) d.ground_effect = read_ground_effect(doc, *g);
  return construct(doc, e, [&] { return std::make_unique<HalfWing>(std::move(d)); });
}

std::unique_ptr<ForceModel> read_horizontal_stabilizer(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"aerodynamic_centre", "area", "incidence", "downwash_gradient", "lift_coefficient",
                     "drag_coefficient", "elevator", "trim_tab"});
  StabilizerData d;
  d.kind = StabilizerKind::Horizontal;
  d.aerodynamic_centre_body_m = doc.vector3(doc.child(e, "aerodynamic_centre"), Quantity::Length);
  d.area_m2 = positive(doc, e, "area", Quantity::Area);
  d.incidence_rad = doc.optional_child_number(e, "incidence", Quantity::Angle).value_or(0.0);
  if (!(std::abs(d.incidence_rad) <= kRightAngle))
    doc.fail(doc.child(e, "incidence"), "an incidence within +-90 deg", format_number(d.incidence_rad) + " rad");
  d.downwash_per_alpha = doc.optional_child_number(e, "downwash_gradient", Quantity::Dimensionless).value_or(0.0);
  d.lift = optional_coefficient(doc, e, "lift_coefficient", kAlpha);
  d.drag = optional_coefficient(doc, e, "drag_coefficient", kAlpha);
  if (const XmlElement* el = doc.optional_child(e, "elevator")) {
    doc.allow_only(*el, {"max_deflection", "max_negative_deflection", "lift_per_deflection", "drag_per_deflection"});
    d.elevator = read_control(doc, *el, "lift_per_deflection");
    d.elevator_drag_per_rad = doc.optional_child_number(*el, "drag_per_deflection", Quantity::PerAngle).value_or(0.0);
  }
  if (const XmlElement* t = doc.optional_child(e, "trim_tab")) {
    doc.allow_only(*t, {"max_deflection", "max_negative_deflection", "lift_per_deflection"});
    d.trim = read_control(doc, *t, "lift_per_deflection");
  }
  return construct(doc, e, [&] { return std::make_unique<Stabilizer>(std::move(d)); });
}

std::unique_ptr<ForceModel> read_vertical_stabilizer(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"aerodynamic_centre", "area", "side_force_coefficient", "drag_coefficient", "rudder"});
  StabilizerData d;
  d.kind = StabilizerKind::Vertical;
  d.aerodynamic_centre_body_m = doc.vector3(doc.child(e, "aerodynamic_centre"), Quantity::Length);
  d.area_m2 = positive(doc, e, "area", Quantity::Area);
  d.side_force = optional_coefficient(doc, e, "side_force_coefficient", kBeta);
  d.drag = optional_coefficient(doc, e, "drag_coefficient", kBeta);
  if (const XmlElement* r = doc.optional_child(e, "rudder")) {
    doc.allow_only(*r, {"max_deflection", "max_negative_deflection", "side_force_per_deflection"});
    d.rudder = read_control(doc, *r, "side_force_per_deflection");
  }
  return construct(doc, e, [&] { return std::make_unique<Stabilizer>(std::move(d)); });
}

std::unique_ptr<ForceModel> read_fuselage(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"reference_point", "reference_area", "reference_length", "lift_coefficient", "drag_coefficient",
                     "pitch_coefficient", "side_force_coefficient", "roll_coefficient", "yaw_coefficient"});
  FuselageData d;
  d.reference_point_body_m = doc.vector3(doc.child(e, "reference_point"), Quantity::Length);
  d.area_m2 = positive(doc, e, "reference_area", Quantity::Area);
  d.length_m = positive(doc, e, "reference_length", Quantity::Length);
  d.tables = read_angle_tables(doc, e);
  return construct(doc, e, [&] { return std::make_unique<Fuselage>(std::move(d)); });
}

// ---- landing gear ----------------------------------------------------------------------------

std::unique_ptr<ForceModel> read_landing_gear_leg(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"attachment", "contact", "spring", "damping", "rebound_damping", "stroke", "friction", "brake",
                     "max_steer", "breakaway", "bristle_damping_ratio", "stick_speed"});
  doc.attribute(e, "name");
  LandingGearParams p;
  p.attachment_body_m = doc.vector3(doc.child(e, "attachment"), Quantity::Length);
  p.contact_body_m = doc.vector3(doc.child(e, "contact"), Quantity::Length);
  const double strut = (p.contact_body_m - p.attachment_body_m).stableNorm();
  if (!(strut > 1e-6) || !std::isfinite(strut))
    doc.fail(doc.child(e, "contact"), "a contact point at a finite distance of more than 1 um from the attachment",
             format_number(strut) + " m");
  p.spring_N_per_m = positive(doc, e, "spring", Quantity::Stiffness);
  p.damping_N_s_per_m = non_negative(doc, e, "damping", Quantity::Damping);
  p.rebound_damping_N_s_per_m = optional_non_negative(doc, e, "rebound_damping", Quantity::Damping);
  if (doc.optional_child(e, "stroke")) {
    p.stroke_m = positive(doc, e, "stroke", Quantity::Length);
    if (*p.stroke_m > strut)
      doc.fail(doc.child(e, "stroke"), "a stroke no longer than the strut (" + format_number(strut) + " m)",
               format_number(*p.stroke_m) + " m");
  }
  if (const XmlElement* f = doc.optional_child(e, "friction")) {
    if (const auto surface = doc.optional_attribute(*f, "surface")) {
      if (const XmlElement* c = f->FirstChildElement())
        doc.fail(*c, "no child elements in <friction surface=\"...\">", "<" + std::string(c->Name()) + ">");
      static constexpr std::pair<const char*, Surface> kSurfaces[] = {
          {"concrete", Surface::Concrete}, {"tarmac", Surface::Tarmac}, {"dirt", Surface::Dirt},
          {"grass", Surface::Grass},       {"snow", Surface::Snow},     {"ice", Surface::Ice}};
      const Surface* s = nullptr;
      for (const auto& [name, value] : kSurfaces)
        if (*surface == name) s = &value;
      if (!s)
        doc.fail(*f, "surface=\"concrete\", \"tarmac\", \"dirt\", \"grass\", \"snow\" or \"ice\"",
                 "surface=" + excerpt(*surface));
      const std::string wet = doc.optional_attribute(*f, "wet").value_or("false");
      if (wet != "true" && wet != "false") doc.fail(*f, "wet=\"true\" or wet=\"false\"", "wet=" + excerpt(wet));
      p.friction = surface_friction(*s, wet == "true");
    } else {
      if (f->Attribute("wet")) doc.fail(*f, "wet=\"...\" only with surface=\"...\"", "wet without a surface");
      doc.allow_only(*f, {"static", "kinetic", "rolling"});
      TyreFriction mu;
      mu.mu_static = non_negative(doc, *f, "static", Quantity::Dimensionless);
      mu.mu_kinetic = non_negative(doc, *f, "kinetic", Quantity::Dimensionless);
      mu.mu_rolling = non_negative(doc, *f, "rolling", Quantity::Dimensionless);
      if (!(mu.mu_kinetic <= mu.mu_static))
        doc.fail(*f, "a kinetic coefficient not above the static one", format_number(mu.mu_kinetic) + " > " +
                                                                             format_number(mu.mu_static));
      p.friction = mu;
    }
  }
  if (const XmlElement* b = doc.optional_child(e, "brake")) {
    doc.allow_only(*b, {"max_fraction"});
    const std::string group = doc.attribute(*b, "group");
    if (group != "left" && group != "right") doc.fail(*b, "group=\"left\" or group=\"right\"", "group=" + excerpt(group));
    p.brake = group == "left" ? BrakeGroup::Left : BrakeGroup::Right;
    p.max_brake_fraction = doc.optional_child_number(*b, "max_fraction", Quantity::Dimensionless).value_or(1.0);
    if (!(p.max_brake_fraction >= 0.0 && p.max_brake_fraction <= 1.0))
      doc.fail(doc.child(*b, "max_fraction"), "a fraction from 0 to 1", format_number(p.max_brake_fraction));
  }
  p.max_steer_rad = doc.optional_child_number(e, "max_steer", Quantity::Angle).value_or(0.0);
  if (!(std::abs(p.max_steer_rad) < kRightAngle))
    doc.fail(doc.child(e, "max_steer"), "a steering angle below 90 deg", format_number(p.max_steer_rad) + " rad");
  if (doc.optional_child(e, "breakaway")) p.breakaway_m = positive(doc, e, "breakaway", Quantity::Length);
  if (const auto z = optional_non_negative(doc, e, "bristle_damping_ratio", Quantity::Dimensionless))
    p.bristle_damping_ratio = *z;
  if (doc.optional_child(e, "stick_speed")) p.stick_speed_mps = positive(doc, e, "stick_speed", Quantity::Velocity);
  return construct(doc, e, [&] { return std::make_unique<LandingGearLeg>(std::move(p)); });
}

// ---- propulsion ------------------------------------------------------------------------------

namespace {

PistonEngine read_piston_engine(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"max_power", "rated_speed", "min_manifold_pressure", "max_manifold_pressure", "bsfc",
                     "full_rich_fuel_air_ratio", "single_magneto_loss", "starter"});
  PistonEngineParameters p;
  p.max_power_W = positive(doc, e, "max_power", Quantity::Power);
  p.rated_omega_rad_s = positive(doc, e, "rated_speed", Quantity::AngularRate);
  p.min_manifold_pressure_Pa = positive(doc, e, "min_manifold_pressure", Quantity::Pressure);
  p.max_manifold_pressure_Pa = positive(doc, e, "max_manifold_pressure", Quantity::Pressure);
  if (!(p.min_manifold_pressure_Pa <= p.max_manifold_pressure_Pa))
    doc.fail(doc.child(e, "max_manifold_pressure"), "a maximum manifold pressure not below the minimum",
             format_number(p.max_manifold_pressure_Pa) + " Pa < " + format_number(p.min_manifold_pressure_Pa) + " Pa");
  p.bsfc_kg_per_J = specific_fuel_consumption(doc, doc.child(e, "bsfc"));
  if (const auto far = doc.optional_child_number(e, "full_rich_fuel_air_ratio", Quantity::Dimensionless)) {
    if (!(*far > PistonEngine::kLeanLimitFar && *far < 1.0))
      doc.fail(doc.child(e, "full_rich_fuel_air_ratio"), "a fuel-air ratio above the lean limit 0.05 and below 1",
               format_number(*far));
    p.full_rich_fuel_air_ratio = *far;
  }
  if (const auto loss = optional_non_negative(doc, e, "single_magneto_loss", Quantity::Dimensionless)) {
    if (!(*loss <= 1.0)) doc.fail(doc.child(e, "single_magneto_loss"), "a fraction from 0 to 1", format_number(*loss));
    p.single_magneto_loss = *loss;
  }
  if (const XmlElement* s = doc.optional_child(e, "starter")) {
    doc.allow_only(*s, {"stall_torque", "free_speed"});
    p.starter_stall_torque_Nm = non_negative(doc, *s, "stall_torque", Quantity::Moment);
    p.starter_free_omega_rad_s = non_negative(doc, *s, "free_speed", Quantity::AngularRate);
  }
  return construct(doc, e, [&] { return PistonEngine(p); });
}

FixedPitchPropeller read_propeller(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"diameter", "thrust_coefficient", "power_coefficient", "thrust_factor", "power_factor"});
  const double diameter = positive(doc, e, "diameter", Quantity::Length);
  Table1D ct = read_table_or_constant(doc, doc.child(e, "thrust_coefficient"), kAdvanceRatio);
  Table1D cp = read_table_or_constant(doc, doc.child(e, "power_coefficient"), kAdvanceRatio);
  std::optional<Table1D> ct_mach, cp_mach;
  if (const XmlElement* f = doc.optional_child(e, "thrust_factor")) ct_mach = read_table_or_constant(doc, *f, kTipMach);
  if (const XmlElement* f = doc.optional_child(e, "power_factor")) cp_mach = read_table_or_constant(doc, *f, kTipMach);
  return construct(doc, e, [&] {
    return FixedPitchPropeller(diameter, std::move(ct), std::move(cp), std::move(ct_mach), std::move(cp_mach));
  });
}

}  // namespace

std::unique_ptr<ForceModel> read_engine_propeller(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"hub", "axis", "gear_ratio", "shaft_inertia", "propeller_inertia", "catch_speed", "stall_speed",
                     "initial_speed", "initially_running", "piston_engine", "propeller"});
  doc.attribute(e, "name");
  PropulsionUnitParameters p;
  p.hub_body_m = doc.vector3(doc.child(e, "hub"), Quantity::Length);
  if (const XmlElement* a = doc.optional_child(e, "axis")) {
    p.axis_body = doc.vector3(*a, Quantity::Dimensionless);
    const double n2 = p.axis_body.squaredNorm();
    if (!(n2 > 0.0) || !std::isfinite(n2)) doc.fail(*a, "a non-zero direction of finite length", "length^2 " + format_number(n2));
  }
  const std::string rotation = doc.optional_attribute(e, "rotation").value_or("clockwise");
  if (rotation != "clockwise" && rotation != "anticlockwise")
    doc.fail(e, "rotation=\"clockwise\" or rotation=\"anticlockwise\"", "rotation=" + excerpt(rotation));
  p.rotation_sense = rotation == "clockwise" ? 1.0 : -1.0;
  if (doc.optional_child(e, "gear_ratio")) p.gear_ratio = positive(doc, e, "gear_ratio", Quantity::Dimensionless);
  p.shaft_inertia_kgm2 = positive(doc, e, "shaft_inertia", Quantity::Inertia);
  p.propeller_inertia_kgm2 = non_negative(doc, e, "propeller_inertia", Quantity::Inertia);
  p.catch_omega_rad_s = non_negative(doc, e, "catch_speed", Quantity::AngularRate);
  p.stall_omega_rad_s = non_negative(doc, e, "stall_speed", Quantity::AngularRate);
  p.initial_omega_rad_s = optional_non_negative(doc, e, "initial_speed", Quantity::AngularRate).value_or(0.0);
  if (const XmlElement* r = doc.optional_child(e, "initially_running")) p.initially_running = boolean(doc, *r);
  PistonEngine engine = read_piston_engine(doc, doc.child(e, "piston_engine"));
  FixedPitchPropeller propeller = read_propeller(doc, doc.child(e, "propeller"));
  return construct(doc, e, [&] {
    return std::make_unique<PropulsionUnit>(std::move(engine), std::move(propeller), p);
  });
}

namespace readers {
double positive(const XmlDocument& doc, const XmlElement& parent, const char* name, Quantity q) {
  return fdm::positive(doc, parent, name, q);
}
double non_negative(const XmlDocument& doc, const XmlElement& parent, const char* name, Quantity q) {
  return fdm::non_negative(doc, parent, name, q);
}
bool boolean(const XmlDocument& doc, const XmlElement& e) { return fdm::boolean(doc, e); }
PistonEngine piston_engine(const XmlDocument& doc, const XmlElement& e) { return read_piston_engine(doc, e); }
Table1D table(const XmlDocument& doc, const XmlElement& t, const char* x_name, Quantity x_quantity) {
  return read_table(doc, t, Variable{x_name, x_quantity});
}
}  // namespace readers

void read_landing_gear(const XmlDocument& doc, const XmlElement& e, std::vector<std::unique_ptr<ForceModel>>& models) {
  doc.allow_only(e, {"leg"});
  std::set<std::string> names;
  for (const XmlElement* leg : doc.children(e, "leg")) {
    if (!names.insert(doc.attribute(*leg, "name")).second)
      doc.fail(*leg, "a leg name not used before", "name=" + excerpt(doc.attribute(*leg, "name")));
    models.push_back(read_landing_gear_leg(doc, *leg));
  }
  if (names.empty()) doc.fail(e, "at least one <leg>", "none");
}

void read_propulsion(const XmlDocument& doc, const XmlElement& e, std::vector<std::unique_ptr<ForceModel>>& models) {
  doc.allow_only(e, {"engine_propeller"});
  std::set<std::string> names;
  for (const XmlElement* u : doc.children(e, "engine_propeller")) {
    if (!names.insert(doc.attribute(*u, "name")).second)
      doc.fail(*u, "an engine name not used before", "name=" + excerpt(doc.attribute(*u, "name")));
    models.push_back(read_engine_propeller(doc, *u));
    std::size_t states = 0;
    for (const auto& m : models) states += m->continuous_state_count();
    if (states > static_cast<std::size_t>(kMaxComponentStates))
      doc.fail(*u, "at most " + std::to_string(kMaxComponentStates) + " continuous component states in a vehicle",
               "one more (this unit's shaft speed)");
  }
  if (names.empty()) doc.fail(e, "at least one <engine_propeller>", "none");
}

}  // namespace fdm
