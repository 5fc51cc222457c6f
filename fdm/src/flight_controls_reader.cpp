#include "flight_controls_reader.h"

#include <array>
#include <string>
#include <utility>

#include "component_readers.h"

namespace fdm {

namespace {

constexpr std::array kAxes{ControlAxis::Pitch, ControlAxis::Roll, ControlAxis::Yaw, ControlAxis::Flaps,
                           ControlAxis::PitchTrim};

ControlAxis read_axis(const XmlDocument& doc, const XmlElement& e) {
  const std::string name = doc.attribute(e, "input");
  for (ControlAxis a : kAxes)
    if (name == to_string(a)) return a;
  doc.fail(e, "input=\"pitch\", \"roll\", \"yaw\", \"flaps\" or \"pitch_trim\"", "input=\"" + name + "\"");
}

// A position is a fraction of the surface's travel: -1..1, or 0..1 for flaps (they move one way).
Table1D read_gearing(const XmlDocument& doc, const XmlElement& g, ControlAxis axis) {
  doc.allow_only(g, {"table"});
  const XmlElement& t = doc.child(g, "table");
  Table1D table = readers::table(doc, t, "input", Quantity::Dimensionless);
  const double low = axis == ControlAxis::Flaps ? 0.0 : -1.0;
  for (double x : table.x().values()) {
    const double y = table(x);
    if (!(y >= low && y <= 1.0))
      doc.fail(t, "positions within the surface's travel, " + format_number(low) + " to 1",
               format_number(y) + " at input " + format_number(x));
  }
  return table;
}

SurfaceChannel read_channel(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"gearing", "full_travel_time"});
  SurfaceChannel ch;
  ch.axis = read_axis(doc, e);
  if (const XmlElement* g = doc.optional_child(e, "gearing")) ch.gearing = read_gearing(doc, *g, ch.axis);
  if (doc.optional_child(e, "full_travel_time"))
    ch.full_travel_s = readers::positive(doc, e, "full_travel_time", Quantity::Time);
  return ch;
}

}  // namespace

FlightControls read_flight_controls(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"channel"});
  std::vector<SurfaceChannel> channels;
  for (const XmlElement* c : doc.children(e, "channel")) {
    SurfaceChannel ch = read_channel(doc, *c);
    for (const auto& other : channels)
      if (other.axis == ch.axis) doc.fail(*c, "one <channel> per input", "a second one for \"" + std::string(to_string(ch.axis)) + "\"");
    channels.push_back(std::move(ch));
  }
  return FlightControls(std::move(channels));
}

}  // namespace fdm
