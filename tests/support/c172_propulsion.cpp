#include "support/c172_propulsion.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "support/refdata.h"

namespace flightsim::test {
namespace {

constexpr double kHp_W = 745.69987158227022;  // 550 ft lbf/s
constexpr double kInHg_Pa = 3386.389;
constexpr double kLb_kg = 0.45359237;
constexpr double kIn_m = 0.0254;
constexpr double kLbfFt_Nm = 1.3558179483314004;

double engine_value(const CsvTable& csv, const std::string& name, const std::string& unit) {
  for (std::size_t i = 0; i < csv.rows(); ++i)
    if (csv.text(i, "parameter") == name) {
      if (csv.text(i, "unit") != unit) throw std::runtime_error(name + ": expected unit " + unit);
      return csv.number(i, "value");
    }
  throw std::runtime_error(name + " not found in engine_eng_io320.csv");
}

fdm::Table1D table(const std::string& file, const std::string& x, const std::string& y) {
  const CsvTable t = CsvTable::read(refdata_dir() / "propeller" / file);
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    xs.push_back(t.number(i, x));
    ys.push_back(t.number(i, y));
  }
  return fdm::Table1D(xs, ys);
}

double diameter_75in2f_m() {
  const CsvTable s = CsvTable::read(refdata_dir() / "propeller" / "jsbsim_propellers_summary.csv");
  for (std::size_t i = 0; i < s.rows(); ++i)
    if (s.text(i, "file") == "prop_75in2f") {
      if (s.text(i, "diameter_unit") != "IN") throw std::runtime_error("prop_75in2f: diameter not in inches");
      return s.number(i, "diameter") * kIn_m;
    }
  throw std::runtime_error("prop_75in2f not in jsbsim_propellers_summary.csv");
}

}  // namespace

fdm::PistonEngineParameters io320_parameters() {
  const CsvTable csv = CsvTable::read(refdata_dir() / "c172" / "jsbsim_c172p" / "engine_eng_io320.csv");
  fdm::PistonEngineParameters p;
  p.max_power_W = engine_value(csv, "maxhp", "hp") * kHp_W;
  p.rated_omega_rad_s = rad_s(engine_value(csv, "maxrpm", "rpm"));
  p.min_manifold_pressure_Pa = engine_value(csv, "minmp", "inHg") * kInHg_Pa;
  p.max_manifold_pressure_Pa = engine_value(csv, "maxmp", "inHg") * kInHg_Pa;
  p.bsfc_kg_per_J = engine_value(csv, "bsfc", "lb/(hp*h)") * kLb_kg / (kHp_W * 3600.0);
  p.single_magneto_loss = engine_value(csv, "sparkfaildrop", "-");
  p.starter_stall_torque_Nm = 0.4 * engine_value(csv, "maxhp", "hp") * kLbfFt_Nm;
  p.starter_free_omega_rad_s = rad_s(2.0 * engine_value(csv, "idlerpm", "rpm"));
  return p;
}

fdm::FixedPitchPropeller prop_75in2f(bool tip_mach) {
  fdm::Table1D ct = table("prop_75in2f_C_THRUST.csv", "J", "C_THRUST");
  fdm::Table1D cp = table("prop_75in2f_C_POWER.csv", "J", "C_POWER");
  if (!tip_mach) return {diameter_75in2f_m(), ct, cp};
  return {diameter_75in2f_m(), ct, cp, table("prop_75in2f_CT_MACH.csv", "tip_mach", "CT_MACH"),
          table("prop_75in2f_CP_MACH.csv", "tip_mach", "CP_MACH")};
}

}  // namespace flightsim::test
