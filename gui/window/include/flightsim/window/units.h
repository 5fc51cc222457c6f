#pragma once
// The units the window shows flight data in (View > Units, kept in QSettings as view/units):
// the pilot's knots, feet and feet per minute, or metric km/h, metres and metres per second.
// Inside everything stays SI; this is only how a value is written. No Qt.
#include <optional>
#include <string>
#include <string_view>

#include "fdm/rt/snapshot.h"

namespace flightsim::window {

enum class Units { Aviation, Metric };

/// A value in display units and the unit's symbol.
struct Shown {
  double value;
  const char* unit;
};

Shown speed(double mps, Units u);          // kt or km/h
Shown altitude(double m, Units u);         // ft or m
Shown vertical_speed(double mps, Units u); // ft/min or m/s

/// "aviation" or "metric", and back (nullopt for anything else).
std::string_view units_name(Units u);
std::optional<Units> units_from_name(std::string_view s);

/// The status bar's air data: "IAS 95 kt · 1200 ft · VS +300 ft/min".
std::string air_data_text(const fdm::rt::Snapshot& s, Units u);

}  // namespace flightsim::window
