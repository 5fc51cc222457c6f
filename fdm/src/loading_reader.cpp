// The mass-and-balance parts of <mass_properties>: <station> and <load_limits>
// (docs/file-formats.md).
#include "component_readers.h"

namespace fdm {

namespace {

double mass_in_range(const XmlDocument& doc, const XmlElement& parent, const char* name) {
  const double kg = doc.child_number(parent, name, Quantity::Mass);
  if (!(kg >= 0.0 && kg < 1e9)) doc.fail(doc.child(parent, name), "a mass from 0 to 1e9 kg", format_number(kg) + " kg");
  return kg;
}

CgEnvelopePoint read_envelope_point(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"mass", "forward_limit", "aft_limit"});
  CgEnvelopePoint p;
  p.mass_kg = mass_in_range(doc, e, "mass");
  p.forward_limit_x_m = doc.child_number(e, "forward_limit", Quantity::Length);
  p.aft_limit_x_m = doc.child_number(e, "aft_limit", Quantity::Length);
  if (!(p.aft_limit_x_m <= p.forward_limit_x_m))
    doc.fail(e, "an aft limit behind the forward limit (body x forward: aft_limit <= forward_limit)",
             "aft " + format_number(p.aft_limit_x_m) + " m, forward " + format_number(p.forward_limit_x_m) + " m");
  return p;
}

}  // namespace

Station read_station(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"cm", "mass", "max_mass"});
  Station st;
  st.name = doc.attribute(e, "name");
  st.cm_body_m = doc.vector3(doc.child(e, "cm"), Quantity::Length);
  if (!(st.cm_body_m.norm() < 1e6)) doc.fail(doc.child(e, "cm"), "a position within 1000 km", "one beyond it");
  st.mass_kg = mass_in_range(doc, e, "mass");
  if (doc.optional_child(e, "max_mass")) {
    st.max_mass_kg = mass_in_range(doc, e, "max_mass");
    if (st.mass_kg > *st.max_mass_kg)
      doc.fail(doc.child(e, "mass"), "a mass up to the station's max_mass (" + format_number(*st.max_mass_kg) + " kg)",
               format_number(st.mass_kg) + " kg");
  }
  return st;
}

LoadLimits read_load_limits(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"max_total_mass", "cg_envelope"});
  LoadLimits l;
  if (doc.optional_child(e, "max_total_mass")) l.max_total_mass_kg = mass_in_range(doc, e, "max_total_mass");
  if (const XmlElement* env = doc.optional_child(e, "cg_envelope")) {
    doc.allow_only(*env, {"point"});
    for (const XmlElement* p : doc.children(*env, "point")) {
      l.cg_envelope.push_back(read_envelope_point(doc, *p));
      if (l.cg_envelope.size() > 1 && !(l.cg_envelope.back().mass_kg > l.cg_envelope[l.cg_envelope.size() - 2].mass_kg))
        doc.fail(*p, "envelope points by increasing mass", format_number(l.cg_envelope.back().mass_kg) + " kg after " +
                                                              format_number(l.cg_envelope[l.cg_envelope.size() - 2].mass_kg) + " kg");
    }
    if (l.cg_envelope.empty()) doc.fail(*env, "at least one <point>", "none");
  }
  return l;
}

}  // namespace fdm
