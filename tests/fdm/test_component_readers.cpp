// The vehicle-file sections of the component models (fdm/src/component_readers.cpp,
// docs/file-formats.md): tests/data/component_vehicle.xml holds every element; the vehicle read
// from it behaves as the same components built in code (forces, state derivatives, a simulated
// run), units convert, and malformed sections are rejected with the line and element.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fdm/file_error.h"
#include "fdm/fuselage.h"
#include "fdm/half_wing.h"
#include "fdm/landing_gear.h"
#include "fdm/propulsion_unit.h"
#include "fdm/simulation.h"
#include "fdm/stabilizer.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"
#include "support/c172_propulsion.h"
#include "support/refdata.h"

namespace {

using Eigen::Vector3d;
using fdm::Coefficient;
using fdm::Table1D;

constexpr double kDeg = fdm::units::deg_rad;
constexpr double kLbfPerFt = fdm::units::lbf_N / fdm::units::ft_m;
constexpr double kRpm = 2.0 * 3.14159265358979323846 / 60.0;

// ---- the components of tests/data/component_vehicle.xml, built in code ------------------------

Table1D deg_table(std::vector<double> x_deg, std::vector<double> y) {
  for (double& x : x_deg) x *= kDeg;
  return Table1D(x_deg, y);
}

fdm::HalfWingData left_wing() {
  fdm::HalfWingData d;
  d.side = fdm::WingSide::Left;
  d.aerodynamic_centre_body_m = {0.2, -2.5, -0.3};
  d.area_m2 = 8.1;
  d.chord_m = 1.5;
  d.tables.lift = deg_table({-10, 0, 16, 20}, {-0.6, 0.3, 1.5, 1.2});
  d.tables.drag = deg_table({-10, 0, 20}, {0.05, 0.03, 0.2});
  d.tables.pitch = Coefficient::constant(-0.02);
  d.tables.side_force = Table1D({-0.5, 0.5}, {0.1, -0.1});
  d.tables.roll = deg_table({-30, 30}, {0.05, -0.05});
  d.tables.yaw = Coefficient::constant(0.001);
  d.max_flap_rad = 30 * kDeg;
  d.flap_lift = deg_table({0, 10, 30}, {0, 0.2, 0.5});
  d.flap_drag = deg_table({0, 30}, {0, 0.06});
  d.flap_pitch = Coefficient::constant(-0.05);
  d.aileron_lift = fdm::ControlSurface::symmetric(15 * kDeg, 0.5);
  d.aileron_drag_per_rad = 0.0005 / kDeg;
  return d;
}

fdm::HalfWingData right_wing() {
  fdm::HalfWingData d;
  d.side = fdm::WingSide::Right;
  const double ft = fdm::units::ft_m;
  d.aerodynamic_centre_body_m = Vector3d(0.65616797900262467, 8.2020997375328086, -0.98425196850393704) * ft;
  d.area_m2 = 8.1;
  d.chord_m = 1.5;
  d.tables.lift = Table1D({-0.17453292519943295, 0, 0.27925268031909273, 0.3490658503988659}, {-0.6, 0.3, 1.5, 1.2});
  d.tables.drag = Coefficient::constant(0.03);
  d.aileron_lift = fdm::ControlSurface::symmetric(15 * kDeg, 0.5);
  return d;
}

fdm::StabilizerData horizontal_tail() {
  fdm::StabilizerData d;
  d.kind = fdm::StabilizerKind::Horizontal;
  d.aerodynamic_centre_body_m = {-4.6, 0, -0.2};
  d.area_m2 = 3.3;
  d.incidence_rad = -1.5 * kDeg;
  d.downwash_per_alpha = 0.35;
  d.lift = deg_table({-20, 20}, {-1.2, 1.2});
  d.drag = Coefficient::constant(0.01);
  d.elevator = fdm::ControlSurface::symmetric(25 * kDeg, 2.1);
  d.elevator_drag_per_rad = 0.05;
  d.trim = fdm::ControlSurface::symmetric(10 * kDeg, 0.4);
  return d;
}

fdm::StabilizerData vertical_tail() {
  fdm::StabilizerData d;
  d.kind = fdm::StabilizerKind::Vertical;
  d.aerodynamic_centre_body_m = {-4.9, 0, -0.9};
  d.area_m2 = 1.7;
  d.side_force = deg_table({-20, 20}, {1.0, -1.0});
  d.drag = Coefficient::constant(0.012);
  d.rudder = fdm::ControlSurface::symmetric(16 * kDeg, 1.3);
  return d;
}

fdm::FuselageData fuselage() {
  fdm::FuselageData d;
  d.reference_point_body_m = {0.5, 0, 0.2};
  d.area_m2 = 2;
  d.length_m = 6;
  d.tables.lift = Coefficient::constant(0.05);
  d.tables.drag = deg_table({-10, 0, 10}, {0.05, 0.03, 0.05});
  d.tables.pitch = Coefficient::constant(-0.03);
  d.tables.side_force = Coefficient::constant(0.2);
  d.tables.roll = Coefficient::constant(0.01);
  d.tables.yaw = Coefficient::constant(0.02);
  return d;
}

std::vector<fdm::LandingGearParams> legs() {
  fdm::LandingGearParams nose;
  nose.attachment_body_m = {1.2, 0, 0.5};
  nose.contact_body_m = {1.2, 0, 1.0};
  nose.spring_N_per_m = 1800 * kLbfPerFt;
  nose.damping_N_s_per_m = 600 * kLbfPerFt;
  nose.max_steer_rad = 10 * kDeg;
  fdm::LandingGearParams left;
  left.attachment_body_m = {-0.4, -1.1, 0.4};
  left.contact_body_m = {-0.4, -1.1, 0.9};
  left.spring_N_per_m = 5400 * kLbfPerFt;
  left.damping_N_s_per_m = 1600 * kLbfPerFt;
  left.rebound_damping_N_s_per_m = 1000 * kLbfPerFt;
  left.friction = fdm::surface_friction(fdm::Surface::Grass, true);
  left.brake = fdm::BrakeGroup::Left;
  left.max_brake_fraction = 0.8;
  left.breakaway_m = 0.02;
  left.bristle_damping_ratio = 0.5;
  left.stick_speed_mps = 0.1;
  fdm::LandingGearParams right;
  right.attachment_body_m = {-0.4, 1.1, 0.4};
  right.contact_body_m = {-0.4, 1.1, 0.9};
  right.spring_N_per_m = 78810;
  right.damping_N_s_per_m = 23350;
  right.friction = fdm::TyreFriction{0.8, 0.6, 0.02};
  right.brake = fdm::BrakeGroup::Right;
  return {nose, left, right};
}

std::unique_ptr<fdm::ForceModel> engine() {
  fdm::PropulsionUnitParameters p;
  p.hub_body_m = {1.5, 0.0, 0.2};
  p.shaft_inertia_kgm2 = 1.67;
  p.propeller_inertia_kgm2 = 1.4;
  p.catch_omega_rad_s = 300 * kRpm;
  p.stall_omega_rad_s = 200 * kRpm;
  p.initial_omega_rad_s = 2000 * kRpm;
  p.initially_running = true;
  return std::make_unique<fdm::PropulsionUnit>(fdm::PistonEngine(flightsim::test::io320_parameters()),
                                               flightsim::test::prop_75in2f(), p);
}

std::vector<fdm::MassElement> airframe() {
  fdm::MassElement e;
  e.name = "airframe";
  e.mass_kg = 1000;
  e.inertia_cm_kgm2 = fdm::inertia_tensor(1300, 1800, 2700, 0, 0, 0);
  return {e};
}

std::shared_ptr<const fdm::Vehicle> built_in_code() {
  std::vector<std::unique_ptr<fdm::ForceModel>> m;
  m.push_back(std::make_unique<fdm::HalfWing>(left_wing()));
  m.push_back(std::make_unique<fdm::HalfWing>(right_wing()));
  m.push_back(std::make_unique<fdm::Stabilizer>(horizontal_tail()));
  m.push_back(std::make_unique<fdm::Stabilizer>(vertical_tail()));
  m.push_back(std::make_unique<fdm::Fuselage>(fuselage()));
  for (const auto& p : legs()) m.push_back(std::make_unique<fdm::LandingGearLeg>(p));
  m.push_back(engine());
  return std::make_shared<const fdm::Vehicle>("code", airframe(), std::move(m));
}

std::shared_ptr<const fdm::Vehicle> from_file() {
  return fdm::load_vehicle(flightsim::test::test_data_dir() / "component_vehicle.xml");
}

// ---- comparing ---------------------------------------------------------------------------------

// FlightConditions point to the environment's terrain: one environment for the whole program.
const fdm::Environment& environment() {
  static const fdm::Environment env = [] {
    fdm::Environment e;
    e.earth = fdm::EarthModel::make(fdm::EarthKind::Wgs84NonRotating);
    e.terrain = std::make_shared<fdm::FlatTerrain>(100.0);
    return e;
  }();
  return env;
}

fdm::Controls controls(double k) {
  fdm::Controls c;
  c.pitch = 0.3 * k;
  c.roll = -0.5 * k;
  c.yaw = 0.7 * k;
  c.flaps = 0.4 * k;
  c.pitch_trim = -0.2 * k;
  c.throttle = 0.8;
  c.brake_left = 0.3;
  c.brake_right = 1.0;
  return c;
}

// A few flight conditions: in the air at several alpha, beta and rates, and on the ground (height
// 100 m + 0.9 m puts the wheels into the ground).
std::vector<fdm::FlightConditions> conditions() {
  std::vector<fdm::FlightConditions> out;
  const fdm::Environment& env = environment();
  struct Case {
    double height, tas, alpha_deg, beta_deg, k;
    Vector3d omega;
  };
  for (const Case& c : {Case{1000, 50, 4, 0, 0, Vector3d::Zero()}, Case{1000, 60, -7, 5, 1, Vector3d(0.3, -0.1, 0.2)},
                        Case{1500, 35, 17, -12, -1, Vector3d(-0.2, 0.4, -0.1)}, Case{100.85, 12, 2, 3, 0.5, Vector3d(0, 0.05, 0.1)}}) {
    fdm::InitialConditions ic;
    ic.position.height_m = c.height;
    ic.airspeed_mps = c.tas;
    ic.airspeed_angles = {c.alpha_deg * kDeg, c.beta_deg * kDeg};
    ic.omega_body_rps = c.omega;
    out.push_back(fdm::flight_conditions(fdm::initial_state(ic, env), env, controls(c.k)));
  }
  return out;
}

void expect_close(const Vector3d& got, const Vector3d& want, double rel, const std::string& what) {
  const double tol = rel * std::max(1.0, want.norm());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tol) << what << " component " << i;
}

struct Evaluation {
  fdm::ForcesMoments f;
  fdm::ComponentStates x_dot;
};

Evaluation evaluate(const fdm::Vehicle& v, const fdm::FlightConditions& c, std::vector<double> discrete = {}) {
  Evaluation e;
  if (discrete.empty()) discrete = v.initial_discrete_states();
  e.f = v.forces(c, v.initial_continuous_states(), discrete, e.x_dot);
  return e;
}

TEST(ComponentReaders, TheFileBehavesAsTheComponentsBuiltInCode) {
  const auto file = from_file();
  const auto code = built_in_code();
  EXPECT_EQ(file->name(), "component test aircraft");
  ASSERT_EQ(file->continuous_state_count(), code->continuous_state_count());
  ASSERT_EQ(file->discrete_state_count(), code->discrete_state_count());
  EXPECT_EQ(file->initial_continuous_states(), code->initial_continuous_states());
  EXPECT_EQ(file->initial_discrete_states(), code->initial_discrete_states());
  int n = 0;
  for (const auto& c : conditions()) {
    const Evaluation a = evaluate(*file, c), b = evaluate(*code, c);
    const std::string what = "condition " + std::to_string(n++);
    expect_close(a.f.force_body_N, b.f.force_body_N, 1e-12, what + " force");
    expect_close(a.f.moment_body_Nm, b.f.moment_body_Nm, 1e-12, what + " moment");
    ASSERT_EQ(a.x_dot.size(), 1);
    EXPECT_NEAR(a.x_dot[0], b.x_dot[0], 1e-12 * std::max(1.0, std::abs(b.x_dot[0]))) << what;
    EXPECT_GT(a.f.force_body_N.norm(), 0.0) << what;
  }
}

TEST(ComponentReaders, ASimulationOfTheFileFollowsTheCodeBuiltOne) {
  // Landing on the gear with the engine running: every component with its states, 2 s of RK4.
  const fdm::Environment& env = environment();
  fdm::InitialConditions ic;
  ic.position.height_m = 101.0;
  ic.airspeed_mps = 20.0;
  ic.airspeed_angles = {0.05, 0.0};
  fdm::Simulation a(from_file(), env, ic, 0.002), b(built_in_code(), env, ic, 0.002);
  const fdm::Controls c = controls(0.5);
  for (int i = 0; i < 1000; ++i) {
    a.step(c);
    b.step(c);
  }
  expect_close(a.state().pos_ecef_m, b.state().pos_ecef_m, 1e-9, "position");
  expect_close(a.state().vel_body_mps, b.state().vel_body_mps, 1e-9, "velocity");
  EXPECT_NEAR(a.state().components[0], b.state().components[0], 1e-9 * b.state().components[0]);
  EXPECT_EQ(a.discrete_states().size(), b.discrete_states().size());
}

// ---- snippets: one section in a minimal vehicle --------------------------------------------------

// Line 1 and 2 hold the vehicle and its mass; `sections` start on line 3.
std::string vehicle_with(const std::string& sections) {
  return "<vehicle name=\"t\">\n"
         "  <mass_properties><element name=\"a\"><mass>1000</mass><cm>0 0 0</cm><inertia><ixx>1300</ixx>"
         "<iyy>1800</iyy><izz>2700</izz></inertia></element></mass_properties>\n" +
         sections + "</vehicle>\n";
}

std::string fuselage_with_drag(const std::string& table) {
  return vehicle_with(
      "  <aerodynamics>\n"
      "    <fuselage>\n"
      "      <reference_point>0 0 0</reference_point><reference_area>2</reference_area><reference_length>6</reference_length>\n"
      "      <drag_coefficient>\n" +
      table +
      "      </drag_coefficient>\n"
      "    </fuselage>\n"
      "  </aerodynamics>\n");
}

std::string exact(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

TEST(ComponentReaders, AngleTablesInDegreesEqualTablesInRadians) {
  const auto deg = fdm::parse_vehicle(fuselage_with_drag("<table x=\"alpha\" x_unit=\"deg\">\n-10 0.05\n0 0.03\n15 0.08\n</table>\n"), "deg.xml");
  const auto rad = fdm::parse_vehicle(
      fuselage_with_drag("<table x=\"alpha\" x_unit=\"rad\">\n" + exact(-10 * kDeg) + " 0.05\n0 0.03\n" + exact(15 * kDeg) +
                         " 0.08\n</table>\n"),
      "rad.xml");
  // Values in percent (the table's own unit) equal plain numbers.
  const auto pct = fdm::parse_vehicle(
      fuselage_with_drag("<table x=\"alpha\" x_unit=\"deg\" unit=\"%\">\n-10 5\n0 3\n15 8\n</table>\n"), "pct.xml");
  fdm::FuselageData d;
  d.area_m2 = 2;
  d.length_m = 6;
  d.tables.drag = deg_table({-10, 0, 15}, {0.05, 0.03, 0.08});
  const fdm::Fuselage code(d);
  for (const auto& c : conditions()) {
    EXPECT_EQ(deg->forces(c).force_body_N, rad->forces(c).force_body_N);
    EXPECT_EQ(deg->forces(c).force_body_N, code.compute(c).force_body_N);
    expect_close(pct->forces(c).force_body_N, code.compute(c).force_body_N, 1e-12, "percent");
  }
  // A constant is a table of one row.
  const auto k = fdm::parse_vehicle(fuselage_with_drag("0.03\n"), "k.xml");
  const auto k1 = fdm::parse_vehicle(fuselage_with_drag("<table x=\"alpha\" x_unit=\"deg\">0 0.03</table>\n"), "k1.xml");
  for (const auto& c : conditions()) EXPECT_EQ(k->forces(c).force_body_N, k1->forces(c).force_body_N);
}

struct BadCase {
  const char* what;
  std::string xml;
  std::vector<std::string> parts;
};

std::string error_of(const std::string& xml) {
  try {
    fdm::parse_vehicle(xml, "bad.xml");
  } catch (const fdm::FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << xml;
  return {};
}

const std::string kLeg =
    "  <landing_gear>\n"                                                   // 3
    "    <leg name=\"nose\">\n"                                            // 4
    "      <attachment>1 0 0.5</attachment>\n"                             // 5
    "      <contact>1 0 1</contact>\n"                                     // 6
    "      <spring unit=\"lbf/ft\">1800</spring>\n"                        // 7
    "      <damping unit=\"lbf*s/ft\">600</damping>\n"                     // 8
    "      <friction surface=\"concrete\"/>\n"                             // 9
    "    </leg>\n"
    "  </landing_gear>\n";

const std::string kEngine =
    "  <propulsion>\n"                                                                  // 3
    "    <engine_propeller name=\"engine\">\n"                                          // 4
    "      <hub>1.5 0 0.2</hub>\n"                                                      // 5
    "      <shaft_inertia>1.67</shaft_inertia><propeller_inertia>1.4</propeller_inertia>\n"  // 6
    "      <catch_speed unit=\"rpm\">300</catch_speed><stall_speed unit=\"rpm\">200</stall_speed>\n"  // 7
    "      <piston_engine>\n"                                                           // 8
    "        <max_power unit=\"hp\">160</max_power><rated_speed unit=\"rpm\">2700</rated_speed>\n"  // 9
    "        <min_manifold_pressure unit=\"inHg\">10</min_manifold_pressure>\n"         // 10
    "        <max_manifold_pressure unit=\"inHg\">28.5</max_manifold_pressure>\n"       // 11
    "        <bsfc unit=\"lb/(hp*h)\">0.32</bsfc>\n"                                    // 12
    "      </piston_engine>\n"                                                          // 13
    "      <propeller>\n"                                                               // 14
    "        <diameter unit=\"in\">75</diameter>\n"                                     // 15
    "        <thrust_coefficient><table x=\"J\">0 0.07\n1 0.0</table></thrust_coefficient>\n"  // 16, 17
    "        <power_coefficient>0.04</power_coefficient>\n"                             // 18
    "      </propeller>\n"
    "    </engine_propeller>\n"
    "  </propulsion>\n";

std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  return text.replace(at, from.size(), to);
}

TEST(ComponentReaders, TheSnippetsOfTheErrorTestsAreValid) {
  // A leg's discrete states: the friction anchor (3), set, slipping, the ground's plane (7).
  EXPECT_EQ(fdm::parse_vehicle(vehicle_with(kLeg), "leg.xml")->discrete_state_count(), 12u);
  EXPECT_EQ(fdm::parse_vehicle(vehicle_with(kEngine), "engine.xml")->continuous_state_count(), 1u);
  fdm::parse_vehicle(fuselage_with_drag("<table x=\"alpha\" x_unit=\"deg\">\n-10 0.05\n0 0.03\n</table>\n"), "f.xml");
}

TEST(ComponentReaders, RejectMalformedSectionsWithAPreciseMessage) {
  const auto table = [](const std::string& t) { return fuselage_with_drag(t); };  // <table> on line 7
  const std::vector<BadCase> cases{
      {"missing required element", edit(vehicle_with(kLeg), "<spring unit=\"lbf/ft\">1800</spring>", ""),
       {"bad.xml:4:", "<leg>", "a child element <spring>", "none"}},
      {"misspelt element", edit(vehicle_with(kLeg), "<damping unit=\"lbf*s/ft\">600</damping>", "<dampin>600</dampin>"),
       {"bad.xml:8:", "<dampin>", "one of <attachment>", "inside <leg>"}},
      {"negative spring", edit(vehicle_with(kLeg), ">1800</spring>", ">-1800</spring>"),
       {"bad.xml:7:", "<spring>", "a positive stiffness", "found -26269.02529 N/m"}},
      {"spring in the wrong unit", edit(vehicle_with(kLeg), "unit=\"lbf/ft\"", "unit=\"lbf\""),
       {"bad.xml:7:", "<spring>", "a unit of stiffness", "unit='lbf'"}},
      {"unknown surface", edit(vehicle_with(kLeg), "concrete", "asphalt"),
       {"bad.xml:9:", "<friction>", "surface=\"concrete\", \"tarmac\"", "surface='asphalt'"}},
      {"zero-length strut", edit(vehicle_with(kLeg), "1 0 1<", "1 0 0.5<"),
       {"bad.xml:6:", "<contact>", "more than 1 um from the attachment"}},
      {"stroke longer than the strut", edit(vehicle_with(kLeg), "      <friction", "<stroke unit=\"in\">20</stroke>\n      <friction"),
       {"bad.xml:9:", "<stroke>", "a stroke no longer than the strut (0.5 m)", "0.508 m"}},
      {"duplicate leg", edit(vehicle_with(kLeg), "    </leg>\n", "    </leg>\n<leg name=\"nose\"/>\n"),
       {"bad.xml:11:", "<leg>", "a leg name not used before", "'nose'"}},
      {"brake group", edit(vehicle_with(kLeg), "<friction surface=\"concrete\"/>", "<brake group=\"middle\"/>"),
       {"bad.xml:9:", "<brake>", "group=\"left\" or group=\"right\"", "'middle'"}},
      {"steering beyond 90 deg", edit(vehicle_with(kLeg), "<friction surface=\"concrete\"/>", "<max_steer unit=\"deg\">95</max_steer>"),
       {"bad.xml:9:", "<max_steer>", "below 90 deg"}},
      {"odd number count", table("<table x=\"alpha\" x_unit=\"deg\">\n-10 0.05\n0\n</table>\n"),
       {"bad.xml:9:", "<table>", "a row of two numbers x y", "1 number: '0'"}},
      {"three numbers in a row", table("<table x=\"alpha\" x_unit=\"deg\">\n-10 0.05 7\n</table>\n"),
       {"bad.xml:8:", "<table>", "a row of two numbers x y", "3 numbers"}},
      {"non-increasing breakpoints", table("<table x=\"alpha\" x_unit=\"deg\">\n-10 0.05\n0 0.03\n\n0 0.04\n</table>\n"),
       {"bad.xml:11:", "<table>", "strictly increasing", "x = 0 after 0"}},
      {"no rows", table("<table x=\"alpha\" x_unit=\"deg\">\n</table>\n"), {"bad.xml:7:", "<table>", "at least one row"}},
      {"not a number", table("<table x=\"alpha\" x_unit=\"deg\">\n-10 0.05\n0 zero\n</table>\n"),
       {"bad.xml:7:", "<table>", "a finite number", "'zero'"}},
      {"wrong variable", table("<table x=\"beta\" x_unit=\"deg\">0 0.03</table>\n"),
       {"bad.xml:7:", "<table>", "x=\"alpha\"", "x=\"beta\""}},
      {"no breakpoint unit", table("<table x=\"alpha\">0 0.03</table>\n"),
       {"bad.xml:7:", "<table>", "x_unit=\"...\" (rad, deg)", "none"}},
      {"breakpoint unit of another kind", table("<table x=\"alpha\" x_unit=\"ft\">0 0.03</table>\n"),
       {"bad.xml:7:", "<table>", "x_unit of angle", "x_unit='ft'"}},
      {"comment inside a table", table("<table x=\"alpha\" x_unit=\"deg\">0 0.03<!-- c -->\n1 0.04</table>\n"),
       {"bad.xml:7:", "<table>", "only rows of numbers"}},
      {"number and table", table("0.1 <table x=\"alpha\" x_unit=\"deg\">0 0.03</table>\n"),
       {"bad.xml:6:", "<drag_coefficient>", "either a number or a <table>"}},
      {"unknown table element", table("<tabel x=\"alpha\" x_unit=\"deg\">0 0.03</tabel>\n"),
       {"bad.xml:7:", "<tabel>", "one of <table>"}},
      {"unknown aerodynamic component", vehicle_with("  <aerodynamics>\n    <canard/>\n  </aerodynamics>\n"),
       {"bad.xml:4:", "<canard>", "<half_wing>"}},
      {"half-wing side", vehicle_with("  <aerodynamics>\n    <half_wing side=\"middle\"/>\n  </aerodynamics>\n"),
       {"bad.xml:4:", "<half_wing>", "side=\"left\" or side=\"right\""}},
      {"stabilizer without area",
       vehicle_with("  <aerodynamics>\n    <vertical_stabilizer><aerodynamic_centre>-5 0 -1</aerodynamic_centre>"
                    "</vertical_stabilizer>\n  </aerodynamics>\n"),
       {"bad.xml:4:", "<vertical_stabilizer>", "a child element <area>"}},
      {"elevator beyond 90 deg",
       vehicle_with("  <aerodynamics>\n    <horizontal_stabilizer><aerodynamic_centre>-5 0 0</aerodynamic_centre><area>3</area>\n"
                    "      <elevator><max_deflection unit=\"deg\">120</max_deflection><lift_per_deflection>2</lift_per_deflection>"
                    "</elevator>\n    </horizontal_stabilizer>\n  </aerodynamics>\n"),
       {"bad.xml:5:", "<max_deflection>", "a deflection from 0 to 90 deg"}},
      {"engine: missing propeller", edit(edit(vehicle_with(kEngine), "<propeller>", "<!--propeller>"), "</propeller>", "</propeller-->"), {"bad.xml:4:", "<engine_propeller>", "<propeller>"}},
      {"engine: min above max pressure", edit(vehicle_with(kEngine), ">28.5<", ">8<"),
       {"bad.xml:11:", "<max_manifold_pressure>", "not below the minimum"}},
      {"engine: bsfc unit", edit(vehicle_with(kEngine), "lb/(hp*h)", "kg/h"),
       {"bad.xml:12:", "<bsfc>", "specific fuel consumption", "unit='kg/h'"}},
      {"engine: bsfc not a number", edit(vehicle_with(kEngine), ">0.32<", ">0.3x2<"),
       {"bad.xml:12:", "<bsfc>", "one finite number", "'0.3x2'"}},
      {"engine: zero shaft inertia", edit(vehicle_with(kEngine), ">1.67<", ">0<"),
       {"bad.xml:6:", "<shaft_inertia>", "a positive moment of inertia"}},
      {"engine: rotation", edit(vehicle_with(kEngine), "name=\"engine\"", "name=\"engine\" rotation=\"left\""),
       {"bad.xml:4:", "<engine_propeller>", "rotation=\"clockwise\" or"}},
      {"engine: zero axis", edit(vehicle_with(kEngine), "<hub>", "<axis>0 0 0</axis><hub>"),
       {"bad.xml:5:", "<axis>", "a non-zero direction"}},
      {"propeller table rows", edit(vehicle_with(kEngine), "1 0.0</table>", "0 0.0</table>"),
       {"bad.xml:17:", "<table>", "strictly increasing", "x = 0 after 0"}},
      {"propeller variable", edit(vehicle_with(kEngine), "x=\"J\"", "x=\"alpha\""), {"bad.xml:16:", "<table>", "x=\"J\""}},
      {"empty propulsion", vehicle_with("  <propulsion/>\n"), {"bad.xml:3:", "<propulsion>", "at least one <engine_propeller>"}},
      {"empty landing gear", vehicle_with("  <landing_gear/>\n"), {"bad.xml:3:", "<landing_gear>", "at least one <leg>"}},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(c.xml);
    for (const auto& part : c.parts) EXPECT_NE(msg.find(part), std::string::npos) << c.what << ": " << msg;
  }
}

TEST(ComponentReaders, TooManyEnginesIsAnErrorOfTheEngine) {
  std::string units;
  const std::string one = kEngine.substr(kEngine.find("    <engine_propeller"),
                                         kEngine.find("  </propulsion>") - kEngine.find("    <engine_propeller"));
  for (int i = 0; i <= fdm::kMaxComponentStates; ++i) units += edit(one, "name=\"engine\"", "name=\"e" + std::to_string(i) + "\"");
  const std::string msg = error_of(vehicle_with("  <propulsion>\n" + units + "  </propulsion>\n"));
  EXPECT_NE(msg.find("<engine_propeller>: expected at most 32 continuous component states"), std::string::npos) << msg;
}

}  // namespace
