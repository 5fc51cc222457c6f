#include "fdm/units.h"

#include <array>

namespace fdm {
namespace {

using namespace units;

struct UnitEntry {
  Quantity quantity;
  const char* name;
  double scale;
  double offset;
};

constexpr double lbm_kg = 0.45359237;  // exact
constexpr double in_m = 0.0254;        // exact
constexpr double hp_W = 745.69987158227022;  // mechanical horsepower, 550 ft*lbf/s

// One row per accepted spelling. The SI unit of each quantity comes first.
constexpr UnitEntry kUnits[] = {
    {Quantity::Dimensionless, "1", 1.0, 0.0},
    {Quantity::Dimensionless, "nd", 1.0, 0.0},
    {Quantity::Dimensionless, "%", 0.01, 0.0},
    {Quantity::Length, "m", 1.0, 0.0},
    {Quantity::Length, "km", 1000.0, 0.0},
    {Quantity::Length, "cm", 0.01, 0.0},
    {Quantity::Length, "mm", 0.001, 0.0},
    {Quantity::Length, "ft", ft_m, 0.0},
    {Quantity::Length, "in", in_m, 0.0},
    {Quantity::Length, "nmi", 1852.0, 0.0},
    {Quantity::Area, "m2", 1.0, 0.0},
    {Quantity::Area, "ft2", ft_m * ft_m, 0.0},
    {Quantity::Area, "in2", in_m * in_m, 0.0},
    {Quantity::Volume, "m3", 1.0, 0.0},
    {Quantity::Volume, "l", 0.001, 0.0},
    {Quantity::Volume, "gal", 3.785411784e-3, 0.0},  // US gallon, exact
    {Quantity::Mass, "kg", 1.0, 0.0},
    {Quantity::Mass, "slug", slug_kg, 0.0},
    {Quantity::Mass, "lb", lbm_kg, 0.0},
    {Quantity::Mass, "lbm", lbm_kg, 0.0},
    {Quantity::Inertia, "kg*m2", 1.0, 0.0},
    {Quantity::Inertia, "slug*ft2", slug_kg * ft_m * ft_m, 0.0},
    {Quantity::Inertia, "lbm*ft2", lbm_kg * ft_m * ft_m, 0.0},
    {Quantity::FirstMoment, "kg*m", 1.0, 0.0},
    {Quantity::FirstMoment, "slug*ft", slug_kg * ft_m, 0.0},
    {Quantity::Time, "s", 1.0, 0.0},
    {Quantity::Time, "ms", 0.001, 0.0},
    {Quantity::Time, "min", 60.0, 0.0},
    {Quantity::Time, "h", 3600.0, 0.0},
    {Quantity::Velocity, "m/s", 1.0, 0.0},
    {Quantity::Velocity, "km/h", 1.0 / 3.6, 0.0},
    {Quantity::Velocity, "ft/s", ft_m, 0.0},
    {Quantity::Velocity, "ft/min", ft_m / 60.0, 0.0},
    {Quantity::Velocity, "kt", kt_mps, 0.0},
    {Quantity::Acceleration, "m/s2", 1.0, 0.0},
    {Quantity::Acceleration, "ft/s2", ft_m, 0.0},
    {Quantity::Acceleration, "kt/s", kt_mps, 0.0},
    {Quantity::Angle, "rad", 1.0, 0.0},
    {Quantity::Angle, "deg", deg_rad, 0.0},
    {Quantity::AngularRate, "rad/s", 1.0, 0.0},
    {Quantity::AngularRate, "deg/s", deg_rad, 0.0},
    {Quantity::AngularRate, "rpm", 2.0 * 3.14159265358979323846 / 60.0, 0.0},
    {Quantity::PerAngle, "1/rad", 1.0, 0.0},
    {Quantity::PerAngle, "1/deg", 1.0 / deg_rad, 0.0},
    {Quantity::Force, "N", 1.0, 0.0},
    {Quantity::Force, "kN", 1000.0, 0.0},
    {Quantity::Force, "lbf", lbf_N, 0.0},
    {Quantity::Moment, "N*m", 1.0, 0.0},
    {Quantity::Moment, "ft*lbf", ft_m * lbf_N, 0.0},
    {Quantity::Pressure, "Pa", 1.0, 0.0},
    {Quantity::Pressure, "hPa", 100.0, 0.0},
    {Quantity::Pressure, "inHg", 3386.389, 0.0},  // at 0 degC, as altimeter settings are given
    {Quantity::Pressure, "lbf/ft2", lbf_N / (ft_m * ft_m), 0.0},
    {Quantity::Density, "kg/m3", 1.0, 0.0},
    {Quantity::Density, "slug/ft3", slug_kg / (ft_m * ft_m * ft_m), 0.0},
    {Quantity::TemperatureDifference, "K", 1.0, 0.0},
    {Quantity::TemperatureDifference, "degC", 1.0, 0.0},
    {Quantity::TemperatureDifference, "degF", 5.0 / 9.0, 0.0},
    {Quantity::TemperatureDifference, "degR", 5.0 / 9.0, 0.0},
    {Quantity::Temperature, "K", 1.0, 0.0},
    {Quantity::Temperature, "degC", 1.0, 273.15},
    {Quantity::Temperature, "degF", 5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0},
    {Quantity::Temperature, "degR", 5.0 / 9.0, 0.0},
    {Quantity::Power, "W", 1.0, 0.0},
    {Quantity::Power, "kW", 1000.0, 0.0},
    {Quantity::Power, "hp", hp_W, 0.0},
    {Quantity::Stiffness, "N/m", 1.0, 0.0},
    {Quantity::Stiffness, "lbf/ft", lbf_N / ft_m, 0.0},
    {Quantity::Damping, "N*s/m", 1.0, 0.0},
    {Quantity::Damping, "lbf*s/ft", lbf_N / ft_m, 0.0},
};

}  // namespace

std::optional<UnitConversion> find_unit(Quantity q, std::string_view unit) {
  bool first = true;
  for (const auto& e : kUnits) {
    if (e.quantity != q) continue;
    if ((unit.empty() && first) || unit == e.name) return UnitConversion{e.scale, e.offset};
    first = false;
  }
  return std::nullopt;
}

std::vector<std::string> unit_names(Quantity q) {
  std::vector<std::string> names;
  for (const auto& e : kUnits)
    if (e.quantity == q) names.emplace_back(e.name);
  return names;
}

const char* quantity_name(Quantity q) {
  switch (q) {
    case Quantity::Dimensionless: return "dimensionless number";
    case Quantity::Length: return "length";
    case Quantity::Area: return "area";
    case Quantity::Volume: return "volume";
    case Quantity::Mass: return "mass";
    case Quantity::Inertia: return "moment of inertia";
    case Quantity::FirstMoment: return "first moment of mass";
    case Quantity::Time: return "time";
    case Quantity::Velocity: return "velocity";
    case Quantity::Acceleration: return "acceleration";
    case Quantity::Angle: return "angle";
    case Quantity::AngularRate: return "angular rate";
    case Quantity::PerAngle: return "derivative per angle";
    case Quantity::Force: return "force";
    case Quantity::Moment: return "moment";
    case Quantity::Pressure: return "pressure";
    case Quantity::Density: return "density";
    case Quantity::TemperatureDifference: return "temperature difference";
    case Quantity::Temperature: return "temperature";
    case Quantity::Power: return "power";
    case Quantity::Stiffness: return "stiffness";
    case Quantity::Damping: return "damping coefficient";
  }
  return "quantity";
}

}  // namespace fdm
