#include "fdm/vehicle_reader.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "component_readers.h"
#include "fdm/constant_coefficient_body.h"
#include "flight_controls_reader.h"
#include "xml_document.h"

namespace fdm {
namespace {

Eigen::Matrix3d read_inertia(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
  const double ixx = doc.child_number(e, "ixx", Quantity::Inertia);
  const double iyy = doc.child_number(e, "iyy", Quantity::Inertia);
  const double izz = doc.child_number(e, "izz", Quantity::Inertia);
  // Products of inertia are zero for a body symmetric about the planes concerned; they may be omitted.
  const double ixy = doc.optional_child_number(e, "ixy", Quantity::Inertia).value_or(0.0);
  const double ixz = doc.optional_child_number(e, "ixz", Quantity::Inertia).value_or(0.0);
  const double iyz = doc.optional_child_number(e, "iyz", Quantity::Inertia).value_or(0.0);
  if (ixx < 0.0 || iyy < 0.0 || izz < 0.0)
    doc.fail(e, "non-negative moments of inertia", "a negative one");
  // Any real body satisfies the triangle inequalities in any axes: Ixx + Iyy - Izz = 2 int z^2 dm >= 0.
  if (ixx + iyy < izz || iyy + izz < ixx || izz + ixx < iyy)
    doc.fail(e, "moments satisfying the triangle inequality (Ixx + Iyy >= Izz, ...)", "moments that violate it");
  // With products of inertia the same must hold of the principal moments (the eigenvalues), which
  // also makes the tensor positive semi-definite. Sorted p0 <= p1 <= p2, p0 + p1 >= p2 implies the
  // other two inequalities and p0 >= 0. The tolerance absorbs the rounding of the eigen solver.
  const Eigen::Matrix3d tensor = inertia_tensor(ixx, iyy, izz, ixy, ixz, iyz);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor, Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success || !eig.eigenvalues().allFinite())
    doc.fail(e, "an inertia tensor with computable principal moments", "one whose eigenvalues could not be found");
  const Eigen::Vector3d p = eig.eigenvalues();
  const double tol = 1e-9 * p.cwiseAbs().sum();
  if (p[0] + p[1] < p[2] - tol)
    doc.fail(e, "a physical inertia tensor (positive semi-definite, principal moments satisfying the triangle inequality)",
             "principal moments " + format_number(p[0]) + ", " + format_number(p[1]) + ", " + format_number(p[2]) + " kg*m2");
  return tensor;
}

MassElement read_mass_element(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"mass", "cm", "inertia"});
  MassElement m;
  m.name = doc.attribute(e, "name");
  m.mass_kg = doc.child_number(e, "mass", Quantity::Mass);
  if (!(m.mass_kg > 0.0)) doc.fail(doc.child(e, "mass"), "a positive mass", format_number(m.mass_kg) + " kg");
  m.cm_body_m = doc.vector3(doc.child(e, "cm"), Quantity::Length);
  if (const XmlElement* i = doc.optional_child(e, "inertia")) m.inertia_cm_kgm2 = read_inertia(doc, *i);
  // Finite inputs can still overflow in the first moment m r or in Steiner's term m r^2.
  if (!(m.mass_kg * m.cm_body_m).allFinite() || !inertia_about_origin(m).allFinite())
    doc.fail(e, "a mass element whose first moment and inertia about the body origin are finite",
             "mass " + format_number(m.mass_kg) + " kg at " + format_number(m.cm_body_m.stableNorm()) + " m from the origin, which overflow");
  return m;
}

// <fuel_tank name="...">: a variable point mass, 0 <= contents <= capacity.
FuelTank read_fuel_tank(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"cm", "capacity", "contents"});
  FuelTank t;
  t.name = doc.attribute(e, "name");
  t.cm_body_m = doc.vector3(doc.child(e, "cm"), Quantity::Length);
  t.capacity_kg = doc.child_number(e, "capacity", Quantity::Mass);
  if (!(t.capacity_kg > 0.0 && t.capacity_kg < 1e9))
    doc.fail(doc.child(e, "capacity"), "a positive capacity below 1e9 kg", format_number(t.capacity_kg) + " kg");
  t.initial_kg = doc.child_number(e, "contents", Quantity::Mass);
  if (!(t.initial_kg >= 0.0 && t.initial_kg <= t.capacity_kg))
    doc.fail(doc.child(e, "contents"), "contents from 0 to the capacity (" + format_number(t.capacity_kg) + " kg)",
             format_number(t.initial_kg) + " kg");
  if (!(t.capacity_kg * t.cm_body_m.squaredNorm() < 1e300))
    doc.fail(e, "a tank whose first moment and inertia about the body origin are finite", "values that overflow");
  return t;
}

std::unique_ptr<ForceModel> read_constant_coefficient_body(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"reference_area", "span", "chord", "drag_coefficient", "roll_damping", "pitch_damping",
                     "yaw_damping", "min_airspeed", "reference_point"});
  ConstantCoefficients c;
  c.reference_area_m2 = doc.child_number(e, "reference_area", Quantity::Area);
  c.span_m = doc.child_number(e, "span", Quantity::Length);
  c.chord_m = doc.child_number(e, "chord", Quantity::Length);
  if (!(c.reference_area_m2 > 0.0) || !(c.span_m > 0.0) || !(c.chord_m > 0.0))
    doc.fail(e, "a positive reference area, span and chord", "a value that is zero or negative");
  c.drag = doc.child_number(e, "drag_coefficient", Quantity::Dimensionless);
  // An absent damping derivative is an undamped axis (the NASA sphere).
  c.roll_damping_per_rad = doc.optional_child_number(e, "roll_damping", Quantity::PerAngle).value_or(0.0);
  c.pitch_damping_per_rad = doc.optional_child_number(e, "pitch_damping", Quantity::PerAngle).value_or(0.0);
  c.yaw_damping_per_rad = doc.optional_child_number(e, "yaw_damping", Quantity::PerAngle).value_or(0.0);
  c.min_airspeed_mps = doc.optional_child_number(e, "min_airspeed", Quantity::Velocity).value_or(0.0);
  if (c.min_airspeed_mps < 0.0) doc.fail(doc.child(e, "min_airspeed"), "a non-negative airspeed", "a negative one");
  const std::string rates = doc.optional_attribute(e, "damping_rates").value_or("air");
  if (rates != "air" && rates != "inertial")
    doc.fail(e, "damping_rates=\"air\" or damping_rates=\"inertial\"", "damping_rates=\"" + rates + "\"");
  c.damping_rates = rates == "air" ? DampingRates::Air : DampingRates::Inertial;
  if (const XmlElement* r = doc.optional_child(e, "reference_point"))
    c.reference_point_body_m = doc.vector3(*r, Quantity::Length);
  return std::make_unique<ConstantCoefficientBody>(c);
}

Limits read_limits(const XmlDocument& doc, const XmlElement& e) {
  doc.allow_only(e, {"max_load_factor", "min_load_factor", "never_exceed_speed", "max_touchdown_sink_rate"});
  Limits l;
  l.max_load_factor = doc.optional_child_number(e, "max_load_factor", Quantity::Dimensionless);
  l.min_load_factor = doc.optional_child_number(e, "min_load_factor", Quantity::Dimensionless);
  l.never_exceed_ias_mps = doc.optional_child_number(e, "never_exceed_speed", Quantity::Velocity);
  l.max_touchdown_sink_mps = doc.optional_child_number(e, "max_touchdown_sink_rate", Quantity::Velocity);
  if (l.max_touchdown_sink_mps && !(*l.max_touchdown_sink_mps > 0.0))
    doc.fail(doc.child(e, "max_touchdown_sink_rate"), "a positive sink rate", format_number(*l.max_touchdown_sink_mps));
  if (l.max_load_factor && !(*l.max_load_factor > 0.0))
    doc.fail(doc.child(e, "max_load_factor"), "a positive load factor", format_number(*l.max_load_factor));
  if (l.min_load_factor && !(*l.min_load_factor < 0.0))
    doc.fail(doc.child(e, "min_load_factor"), "a negative load factor", format_number(*l.min_load_factor));
  if (l.never_exceed_ias_mps && !(*l.never_exceed_ias_mps > 0.0))
    doc.fail(doc.child(e, "never_exceed_speed"), "a positive airspeed", format_number(*l.never_exceed_ias_mps));
  return l;
}

std::shared_ptr<const Vehicle> read_vehicle(const XmlDocument& doc) {
  const XmlElement& root = doc.root("vehicle");
  doc.allow_only(root, {"description", "mass_properties", "aerodynamics", "landing_gear", "propulsion", "rotors", "limits",
                        "flight_controls"});
  const std::string name = doc.attribute(root, "name");

  const XmlElement& mp = doc.child(root, "mass_properties");
  doc.allow_only(mp, {"element", "fuel_tank", "station", "load_limits"});
  std::vector<MassElement> elements;
  for (const XmlElement* e : doc.children(mp, "element")) elements.push_back(read_mass_element(doc, *e));
  if (elements.empty()) doc.fail(mp, "at least one <element>", "none");
  std::vector<FuelTank> tanks;
  for (const XmlElement* e : doc.children(mp, "fuel_tank")) tanks.push_back(read_fuel_tank(doc, *e));
  std::vector<Station> stations;
  for (const XmlElement* e : doc.children(mp, "station")) stations.push_back(read_station(doc, *e));
  LoadLimits load_limits;
  if (const XmlElement* l = doc.optional_child(mp, "load_limits")) load_limits = read_load_limits(doc, *l);

  std::vector<std::unique_ptr<ForceModel>> models;
  if (const XmlElement* aero = doc.optional_child(root, "aerodynamics")) {
    doc.allow_only(*aero, {"constant_coefficient_body", "half_wing", "horizontal_stabilizer", "vertical_stabilizer",
                           "fuselage"});
    for (const XmlElement* b = aero->FirstChildElement(); b; b = b->NextSiblingElement()) {
      const std::string_view kind = b->Name();
      if (kind == "constant_coefficient_body") models.push_back(read_constant_coefficient_body(doc, *b));
      else if (kind == "half_wing") models.push_back(read_half_wing(doc, *b));
      else if (kind == "horizontal_stabilizer") models.push_back(read_horizontal_stabilizer(doc, *b));
      else if (kind == "vertical_stabilizer") models.push_back(read_vertical_stabilizer(doc, *b));
      else models.push_back(read_fuselage(doc, *b));
    }
  }
  if (const XmlElement* gear = doc.optional_child(root, "landing_gear")) read_landing_gear(doc, *gear, models);
  if (const XmlElement* prop = doc.optional_child(root, "propulsion")) read_propulsion(doc, *prop, models);
  if (const XmlElement* rotors = doc.optional_child(root, "rotors")) models.push_back(read_rotor_system(doc, *rotors));
  const XmlElement* limits = doc.optional_child(root, "limits");
  const Limits l = limits ? read_limits(doc, *limits) : Limits{};
  const XmlElement* fcs = doc.optional_child(root, "flight_controls");
  FlightControls flight_controls = fcs ? read_flight_controls(doc, *fcs) : FlightControls{};
  std::shared_ptr<const Vehicle> vehicle;
  try {
    vehicle = std::make_shared<const Vehicle>(name, std::move(elements), std::move(models), l, std::move(tanks),
                                              std::move(stations), std::move(load_limits), std::move(flight_controls));
  } catch (const std::invalid_argument& err) {
    doc.fail(mp, "a physical mass distribution", err.what());
  }
  // The sums over the elements may overflow, and a nearly singular mass matrix may have no finite inverse.
  const MassProperties& p = vehicle->mass();
  if (!std::isfinite(p.mass_kg) || !p.first_moment_kgm.allFinite() || !p.inertia_kgm2.allFinite())
    doc.fail(mp, "a mass distribution with finite totals",
             "totals that overflow (total mass " + format_number(p.mass_kg) + " kg)");
  if (!p.generalized_mass_inverse.allFinite())
    doc.fail(mp, "a mass distribution with an invertible generalized mass matrix", "one too close to singular");
  try {
    check_load_limits(vehicle->load_limits(), p);
  } catch (const LoadingError& err) {
    doc.fail(mp, "a default loading within the <load_limits>", err.what());
  }
  return vehicle;
}

}  // namespace

std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& file) {
  return read_vehicle(XmlDocument(file));
}

std::shared_ptr<const Vehicle> parse_vehicle(std::string_view xml, const std::filesystem::path& name) {
  return read_vehicle(XmlDocument(xml, name));
}

}  // namespace fdm
