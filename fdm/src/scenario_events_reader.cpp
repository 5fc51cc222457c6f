#include "scenario_events_reader.h"

#include <array>
#include <string>
#include <utility>

namespace fdm {
namespace {

template <typename T, std::size_t N>
T lookup(const XmlDocument& doc, const XmlElement& e, const char* attribute,
         const std::array<std::pair<const char*, T>, N>& names) {
  const std::string given = doc.attribute(e, attribute);
  std::string expected;
  for (const auto& [name, value] : names) {
    if (given == name) return value;
    if (!expected.empty()) expected += ", ";
    expected += name;
  }
  doc.fail(e, std::string(attribute) + "= one of " + expected, attribute + std::string("=\"") + given + "\"");
}

constexpr std::array<std::pair<const char*, ControlChannel>, 12> kChannels{{
    {"pitch", ControlChannel::Pitch},       {"roll", ControlChannel::Roll},
    {"yaw", ControlChannel::Yaw},           {"throttle", ControlChannel::Throttle},
    {"mixture", ControlChannel::Mixture},   {"collective", ControlChannel::Collective},   {"flaps", ControlChannel::Flaps},
    {"brakes", ControlChannel::Brakes},     {"parking_brake", ControlChannel::ParkingBrake},
    {"pitch_trim", ControlChannel::PitchTrim}, {"magnetos", ControlChannel::Magnetos},
    {"starter", ControlChannel::Starter},
}};
constexpr std::array<std::pair<const char*, HoldKind>, 4> kHolds{{
    {"wings_level", HoldKind::WingsLevel}, {"pitch_attitude", HoldKind::PitchAttitude}, {"airspeed", HoldKind::Airspeed},
    {"heading", HoldKind::Heading},
}};
struct VariableInfo {
  EventVariable variable;
  Quantity quantity;
};
constexpr std::array<std::pair<const char*, VariableInfo>, 4> kVariables{{
    {"calibrated_airspeed", {EventVariable::CalibratedAirspeed, Quantity::Velocity}},
    {"altitude", {EventVariable::Altitude, Quantity::Length}},
    {"on_ground", {EventVariable::OnGround, Quantity::Dimensionless}},
    {"alpha", {EventVariable::AngleOfAttack, Quantity::Angle}},
}};

// <when variable="calibrated_airspeed"><below unit="kt">45</below></when> (or <above>).
EventCondition read_condition(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"below", "above"});
  const VariableInfo v = lookup(doc, e, "variable", kVariables);
  const XmlElement* below = doc.optional_child(e, "below");
  const XmlElement* above = doc.optional_child(e, "above");
  if ((below != nullptr) == (above != nullptr)) doc.fail(e, "one of <below> and <above>", below ? "both" : "neither");
  return {v.variable, below != nullptr, doc.number(below ? *below : *above, v.quantity)};
}

// <set control="throttle"><value>1</value><ramp unit="s">2</ramp></set>
ControlSetting read_setting(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"value", "ramp"});
  ControlSetting s;
  s.channel = lookup(doc, e, "control", kChannels);
  s.value = doc.child_number(e, "value", Quantity::Dimensionless);
  s.ramp_s = doc.optional_child_number(e, "ramp", Quantity::Time).value_or(0.0);
  if (!(s.ramp_s >= 0.0 && s.ramp_s < 1e6)) doc.fail(doc.child(e, "ramp"), "a ramp time from 0 to 1e6 s", format_number(s.ramp_s) + " s");
  return s;
}

// <hold kind="airspeed"><target unit="kt">45</target><rate unit="kt/s">1</rate></hold>
HoldSetting read_hold(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"target", "rate"});
  HoldSetting h;
  h.kind = lookup(doc, e, "kind", kHolds);
  if (h.kind == HoldKind::WingsLevel) {
    doc.allow_only(e, {});
    return h;
  }
  h.target = doc.child_number(e, "target", h.kind == HoldKind::Airspeed ? Quantity::Velocity : Quantity::Angle);
  if (h.kind == HoldKind::Airspeed) {
    h.rate = doc.optional_child_number(e, "rate", Quantity::Acceleration).value_or(0.0);
    if (!(h.rate >= 0.0 && h.rate < 100.0)) doc.fail(doc.child(e, "rate"), "a rate from 0 to 100 m/s2", format_number(h.rate));
  } else {
    doc.allow_only(e, {"target"});
  }
  return h;
}

ScenarioEvent read_event(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"at_time", "when", "set", "hold", "release"});
  ScenarioEvent ev;
  ev.at_time_s = doc.optional_child_number(e, "at_time", Quantity::Time);
  if (const XmlElement* w = doc.optional_child(e, "when")) ev.when = read_condition(doc, *w);
  if (!ev.at_time_s && !ev.when) doc.fail(e, "an <at_time> or a <when>", "neither");
  for (const XmlElement* s : doc.children(e, "set")) ev.sets.push_back(read_setting(doc, *s));
  for (const XmlElement* h : doc.children(e, "hold")) ev.holds.push_back(read_hold(doc, *h));
  for (const XmlElement* r : doc.children(e, "release")) ev.releases.push_back(lookup(doc, *r, "kind", kHolds));
  return ev;
}

}  // namespace

std::vector<ScenarioEvent> read_events(const XmlDocument& doc, const XmlElement& events) {
  doc.allow_only(events, {"event"});
  std::vector<ScenarioEvent> out;
  for (const XmlElement* e : doc.children(events, "event")) out.push_back(read_event(doc, *e));
  return out;
}

}  // namespace fdm
