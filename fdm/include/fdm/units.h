#pragma once
// Unit conversion at the file boundary: every number read from a file may carry a unit,
// and is converted to SI here. Inside the FDM everything is SI (spec 1.1).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fdm {

enum class Quantity {
  Dimensionless, Length, Area, Volume, Mass, Inertia, FirstMoment, Time, Velocity,
  Acceleration, Angle, AngularRate, PerAngle, Force, Moment, Pressure, Density,
  TemperatureDifference, Temperature, Power, Stiffness, Damping
};

/// An affine conversion to SI: si = value * scale + offset.
struct UnitConversion {
  double scale = 1.0;
  double offset = 0.0;
  double to_si(double value) const { return value * scale + offset; }
};

/// The conversion of `unit` for a quantity of kind `q`, or nullopt if `unit` is not a unit
/// of that kind. An empty unit string means the SI unit.
std::optional<UnitConversion> find_unit(Quantity q, std::string_view unit);

/// Names of the accepted units of a quantity, for error messages.
std::vector<std::string> unit_names(Quantity q);

/// Human-readable name of a quantity kind ("length", "angle", ...).
const char* quantity_name(Quantity q);

namespace units {
inline constexpr double ft_m = 0.3048;                  // exact (international foot)
inline constexpr double slug_kg = 14.5939029372063648;  // lbf*s^2/ft = 4.4482216152605 / 0.3048
inline constexpr double lbf_N = 4.4482216152605;        // exact
inline constexpr double deg_rad = 0.017453292519943295769;
inline constexpr double kt_mps = 1852.0 / 3600.0;       // exact
inline constexpr double rpm_rad_s = 0.10471975511965977462;  // 2 pi / 60
inline constexpr double fpm_mps = 0.00508;               // ft/min, exact
inline constexpr double hp_W = 745.69987158227022;       // mechanical horsepower, 550 ft lbf/s
inline constexpr double lb_kg = 0.45359237;              // exact
}  // namespace units

}  // namespace fdm
