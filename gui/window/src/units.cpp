#include "flightsim/window/units.h"

#include <cmath>
#include <cstdio>

namespace flightsim::window {
namespace {

constexpr double kKnotMps = 1852.0 / 3600.0;  // exact, by the definition of the nautical mile
constexpr double kFootM = 0.3048;             // exact, the international foot
constexpr double kKmhMps = 1.0 / 3.6;

}  // namespace

Shown speed(double mps, Units u) {
  return u == Units::Metric ? Shown{mps / kKmhMps, "km/h"} : Shown{mps / kKnotMps, "kt"};
}

Shown altitude(double m, Units u) { return u == Units::Metric ? Shown{m, "m"} : Shown{m / kFootM, "ft"}; }

Shown vertical_speed(double mps, Units u) {
  return u == Units::Metric ? Shown{mps, "m/s"} : Shown{mps / kFootM * 60.0, "ft/min"};
}

std::string_view units_name(Units u) { return u == Units::Metric ? "metric" : "aviation"; }

std::optional<Units> units_from_name(std::string_view s) {
  if (s == "aviation") return Units::Aviation;
  if (s == "metric") return Units::Metric;
  return std::nullopt;
}

std::string air_data_text(const fdm::rt::Snapshot& s, Units u) {
  const fdm::InstrumentData& in = s.instruments;
  const Shown v = speed(in.indicated_airspeed_mps, u), h = altitude(in.pressure_altitude_m, u),
              vs = vertical_speed(in.vertical_speed_mps, u);
  // A metric climb rate needs its tenths (1 m/s is 200 ft/min); feet per minute do not.
  const int vs_digits = u == Units::Metric ? 1 : 0;
  // Rounded first, so that a sink too small to show reads "+0", not "-0" (-0.0 + 0.0 is +0.0).
  const double scale = u == Units::Metric ? 10.0 : 1.0;
  const double vs_rounded = std::round(vs.value * scale) / scale + 0.0;
  char buf[96];
  std::snprintf(buf, sizeof buf, "IAS %.0f %s · %.0f %s · VS %+.*f %s", v.value, v.unit, h.value, h.unit, vs_digits,
                vs_rounded, vs.unit);
  return buf;
}

}  // namespace flightsim::window
