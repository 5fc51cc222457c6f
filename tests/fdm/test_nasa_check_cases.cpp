// NASA TM-2015-218675 (NESC-RP-12-00770) atmospheric six-degree-of-freedom check cases 1 to 10.
// Each scenario in data/scenarios/nasa is run and its whole trajectory (every 0.1 s) compared
// with the NESC reference simulation in ../shared/refdata/nesc_check_cases.
//
// Tolerances: where the issue or the reference README gives one (cases 1, 2, 3) we use it. For the
// other cases a variable may differ from the reference by the largest disagreement between the
// reference (sim_01) and any other NASA simulation over the run (the *_spread_1s.csv files) plus
// the accuracy the issue asks of us against a reference: 0.01 ft in altitude and 1e-5 deg in
// attitude (case 1), 0.001 ft/s in velocity (case 1 V_D), and for air data the US76 tolerances of
// the atmosphere tables (1e-4 relative in density, 0.01 m/s in the speed of sound). That floor is
// needed: sim_01 interpolates its atmosphere in a table (its sea-level density is the 5-digit
// 0.0023769 slug/ft^3 and at 968 ft it is 7.5e-4 above US76), so an exact US76 model sits up to
// 0.2 % beyond the other tools' spread about sim_01 in the drag-driven cases 9 and 10.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fdm/scenario.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

using flightsim::test::CsvTable;
using flightsim::test::data_dir;
using flightsim::test::refdata_dir;
using fdm::TrajectoryPoint;

constexpr double kFt = fdm::units::ft_m;
constexpr double kSlugPerFt3 = 515.378818;  // kg/m^3, as in the reference file headers

// 0.01 ft along a meridian or the equator, in degrees of latitude or longitude.
constexpr double kDegPer001Ft = 0.01 * kFt / 6378137.0 * 180.0 / 3.14159265358979323846;

// One compared variable: the reference column, our value in the reference's unit, and the accuracy
// floor (see the header comment); the mach floor is 0.01 m/s at the lowest speed of sound, 295 m/s.
struct Variable {
  std::string column;
  std::function<double(const TrajectoryPoint&)> ours;
  double floor;
  bool angle = false;  // compare modulo 360 deg
};

const std::vector<Variable>& variables() {
  static const std::vector<Variable> v{
      {"altitudeMsl_ft", [](const TrajectoryPoint& p) { return p.altitude_m / kFt; }, 0.01},
      {"latitude_deg", [](const TrajectoryPoint& p) { return p.latitude_deg; }, kDegPer001Ft},
      {"longitude_deg", [](const TrajectoryPoint& p) { return p.longitude_deg; }, kDegPer001Ft},
      {"feVelocity_ft_s_X", [](const TrajectoryPoint& p) { return p.vn_mps / kFt; }, 0.001},
      {"feVelocity_ft_s_Y", [](const TrajectoryPoint& p) { return p.ve_mps / kFt; }, 0.001},
      {"feVelocity_ft_s_Z", [](const TrajectoryPoint& p) { return p.vd_mps / kFt; }, 0.001},
      {"eulerAngle_deg_Roll", [](const TrajectoryPoint& p) { return p.roll_deg; }, 1e-5, true},
      {"eulerAngle_deg_Pitch", [](const TrajectoryPoint& p) { return p.pitch_deg; }, 1e-5, true},
      {"eulerAngle_deg_Yaw", [](const TrajectoryPoint& p) { return p.heading_deg; }, 1e-5, true},
      {"bodyAngularRateWrtEi_deg_s_Roll", [](const TrajectoryPoint& p) { return p.p_dps; }, 1e-5},
      {"bodyAngularRateWrtEi_deg_s_Pitch", [](const TrajectoryPoint& p) { return p.q_dps; }, 1e-5},
      {"bodyAngularRateWrtEi_deg_s_Yaw", [](const TrajectoryPoint& p) { return p.r_dps; }, 1e-5},
      {"mach", [](const TrajectoryPoint& p) { return p.mach; }, 0.01 / 295.0},
      {"airDensity_slug_ft3", [](const TrajectoryPoint& p) { return p.density_kg_m3 / kSlugPerFt3; }, 1e-4 * 0.0023769},
      {"speedOfSound_ft_s", [](const TrajectoryPoint& p) { return p.speed_of_sound_mps / kFt; }, 0.01 / kFt},
  };
  return v;
}

double difference(const Variable& v, double ours, double ref) {
  const double d = ours - ref;
  return v.angle ? std::remainder(d, 360.0) : d;
}

std::vector<TrajectoryPoint> run(const std::string& scenario) {
  const fdm::Scenario s = fdm::load_scenario(data_dir() / "scenarios" / "nasa" / scenario);
  std::vector<TrajectoryPoint> out;
  fdm::run_scenario(s, fdm::load_vehicle(s.vehicle_file), [&](const TrajectoryPoint& p) { out.push_back(p); });
  return out;
}

// Largest |ours - reference| of each variable over the run, at the reference's 0.1 s rows.
std::map<std::string, double> max_errors(const std::vector<TrajectoryPoint>& ours, const CsvTable& ref) {
  std::map<std::string, double> err;
  std::size_t matched = 0;
  for (std::size_t row = 0; row < ref.rows(); ++row) {
    const double t = ref.number(row, "time");
    const auto i = static_cast<std::size_t>(std::llround(t / 0.1));
    if (i >= ours.size() || std::abs(ours[i].time_s - t) > 1e-9) continue;
    ++matched;
    for (const auto& v : variables()) {
      if (!ref.has(v.column) || ref.text(row, v.column).empty()) continue;
      const double d = std::abs(difference(v, v.ours(ours[i]), ref.number(row, v.column)));
      err[v.column] = std::max(err[v.column], d);
    }
  }
  EXPECT_GE(matched, 300u) << "the reference rows did not line up with our 0.1 s output";
  return err;
}

// Largest inter-simulation disagreement of each variable over the run.
std::map<std::string, double> spread(const CsvTable& s) {
  std::map<std::string, double> out;
  for (const auto& v : variables()) {
    if (!s.has(v.column + "__maxdev")) continue;
    double m = 0.0;
    for (std::size_t row = 0; row < s.rows(); ++row) {
      const std::string& cell = s.text(row, v.column + "__maxdev");
      if (!cell.empty()) m = std::max(m, std::stod(cell));
    }
    out[v.column] = m;
  }
  return out;
}

// One line per compared variable, the figures of docs/validation.md.
void report(const std::string& scenario, const std::string& column, double error, double spread, double tolerance) {
  std::printf("  %-13s %-33s error %-11.3g spread %-11.3g tolerance %.3g\n", scenario.c_str(), column.c_str(), error,
              spread, tolerance);
}

std::filesystem::path nesc(const std::string& file) { return refdata_dir() / "nesc_check_cases" / file; }

void expect_at_most(const std::map<std::string, double>& errors, const std::string& scenario, const std::string& column,
                    double tolerance) {
  const double e = errors.at(column);
  report(scenario, column, e, std::nan(""), tolerance);
  EXPECT_LE(e, tolerance) << scenario << " " << column;
}

// Euler angles and body rates within the given tolerances, and the altitude within 0.01 ft.
void expect_attitude_and_rates(const std::map<std::string, double>& errors, const std::string& scenario,
                               double euler_deg, double rates_dps) {
  for (const char* c : {"eulerAngle_deg_Roll", "eulerAngle_deg_Pitch", "eulerAngle_deg_Yaw"})
    expect_at_most(errors, scenario, c, euler_deg);
  for (const char* c : {"bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
                        "bodyAngularRateWrtEi_deg_s_Yaw"})
    expect_at_most(errors, scenario, c, rates_dps);
  expect_at_most(errors, scenario, "altitudeMsl_ft", 0.01);
}

void expect_within_spread(const std::string& scenario, const std::string& ref_file, const std::string& spread_file,
                          bool compare_euler_angles = true) {
  const auto errors = max_errors(run(scenario), CsvTable::read(nesc(ref_file)));
  const auto tolerances = spread(CsvTable::read(nesc(spread_file)));
  ASSERT_FALSE(errors.empty());
  for (const auto& v : variables()) {
    if (v.angle && !compare_euler_angles) continue;
    const auto e = errors.find(v.column);
    const auto t = tolerances.find(v.column);
    if (e == errors.end() || t == tolerances.end()) continue;
    report(scenario, v.column, e->second, t->second, t->second + v.floor);
    EXPECT_LE(e->second, t->second + v.floor) << v.column << ": our largest error " << e->second
                                              << " exceeds the NASA inter-simulation spread " << t->second;
  }
}

TEST(NasaCheckCase, Case01DroppedSphereNoDrag) {
  const auto errors = max_errors(run("atmos_01.xml"), CsvTable::read(nesc("case01_Atmos_01_sim_01_ref.csv")));
  // The figures: with exact J2 gravitation the altitude matches to 0.01 ft and the roll
  // angle (which drifts to -0.1254 deg in 30 s from Earth rotation) to 1e-5 deg; V_D to 0.001 ft/s
  // (reference README).
  expect_at_most(errors, "atmos_01.xml", "altitudeMsl_ft", 0.01);
  expect_at_most(errors, "atmos_01.xml", "eulerAngle_deg_Roll", 1e-5);
  expect_at_most(errors, "atmos_01.xml", "feVelocity_ft_s_Z", 0.001);
  expect_within_spread("atmos_01.xml", "case01_Atmos_01_sim_01_ref.csv", "case01_spread_1s.csv");
}

TEST(NasaCheckCase, Case02TumblingBrickNoDamping) {
  const auto ours = run("atmos_02.xml");
  const auto errors = max_errors(ours, CsvTable::read(nesc("case02_Atmos_02_sim_01_ref.csv")));
  // The figures: Euler angles within 0.01 deg and body rates within 0.005 deg/s (the
  // agreement of sim_06 with sim_01; sim_01 and sim_04 agree to 1e-9 deg).
  expect_attitude_and_rates(errors, "atmos_02.xml", 0.01, 0.005);
}

TEST(NasaCheckCase, Case02ConservesRotationalEnergyAndAngularMomentum) {
  // Torque-free rotation: 1/2 w.I.w and |I w| (w relative to inertial space) are invariants.
  // RK4 at 0.01 s with |w| = 0.65 rad/s has a local error of order (w h)^5 ~ 1e-11 per step, so
  // 3000 steps stay well inside the 1e-9 relative.
  const fdm::Scenario s = fdm::load_scenario(data_dir() / "scenarios" / "nasa" / "atmos_02.xml");
  const auto vehicle = fdm::load_vehicle(s.vehicle_file);
  fdm::Simulation sim(vehicle, s.environment(), s.initial, s.step_s);
  const Eigen::Matrix3d& I = vehicle->mass().inertia_kgm2;
  auto energy = [&] { return 0.5 * sim.state().omega_body_rps.dot(I * sim.state().omega_body_rps); };
  auto momentum = [&] { return (I * sim.state().omega_body_rps).norm(); };
  const double e0 = energy(), h0 = momentum();
  for (std::uint64_t i = 0; i < s.step_count(); ++i) {
    sim.step();
    ASSERT_NEAR(energy() / e0, 1.0, 1e-9) << "at t = " << sim.time_s();
    ASSERT_NEAR(momentum() / h0, 1.0, 1e-9) << "at t = " << sim.time_s();
  }
}

TEST(NasaCheckCase, Case03TumblingBrickWithDamping) {
  // Against sim_04, as the reference README advises: sim_01 is the outlier of this case. Sims 02,
  // 04, 05 and 06 agree on body rates to 0.004 deg/s and on Euler angles to 0.09 deg; we hold
  // ourselves to that agreement, tighter than the README's suggested 0.01 deg/s and 0.2 deg.
  const auto errors = max_errors(run("atmos_03.xml"), CsvTable::read(nesc("case03_Atmos_03_sim_04_ref.csv")));
  expect_attitude_and_rates(errors, "atmos_03.xml", 0.09, 0.004);
}

// Cases 4 and 5 are informative in the reference (an 18 ft altitude spread of unknown cause). The
// only reference trajectory is sim_02's, whose Euler angles follow another output convention
// (in case 2 they differ from sim_01 and sim_04 by up to 3.7 deg while its rates agree to
// 0.001 deg/s, reference README), so the attitude is compared through the body rates only.
TEST(NasaCheckCase, Case04RoundNonRotatingEarth) {
  expect_within_spread("atmos_04.xml", "case04_Atmos_04_sim_02_ref.csv", "case04_spread_1s.csv", false);
}
TEST(NasaCheckCase, Case05RoundRotatingEarth) {
  expect_within_spread("atmos_05.xml", "case05_Atmos_05_sim_02_ref.csv", "case05_spread_1s.csv", false);
}

TEST(NasaCheckCase, Case06SphereWithDrag) {
  expect_within_spread("atmos_06.xml", "case06_Atmos_06_sim_01_ref.csv", "case06_spread_1s.csv");
}
TEST(NasaCheckCase, Case07SteadyWind) {
  expect_within_spread("atmos_07.xml", "case07_Atmos_07_sim_01_ref.csv", "case07_spread_1s.csv");
}
TEST(NasaCheckCase, Case08WindShear) {
  expect_within_spread("atmos_08.xml", "case08_Atmos_08_sim_01_ref.csv", "case08_spread_1s.csv");
}
TEST(NasaCheckCase, Case09EastwardCannonball) {
  expect_within_spread("atmos_09.xml", "case09_Atmos_09_sim_01_ref.csv", "case09_spread_1s.csv");
}
TEST(NasaCheckCase, Case10NorthwardCannonball) {
  expect_within_spread("atmos_10.xml", "case10_Atmos_10_sim_01_ref.csv", "case10_spread_1s.csv");
}

}  // namespace
