#pragma once
// The variables a user can plot: name, unit and how to read it from a snapshot. No Qt. The live
// plots (plot_dock.h) list exactly these. Speeds, altitudes and the vertical speed are read in SI
// and shown in the window's units (View > Units: kt, ft, ft/min or km/h, m, m/s); the others are
// read and shown in their own unit.
#include <span>
#include <string_view>

#include "fdm/rt/snapshot.h"

namespace flightsim::instruments {

/// The window's choice of units for flight data (the window's own Units, mapped by gui/window).
enum class PlotUnits { Aviation, Metric };

/// What a variable measures, for the quantities whose display unit follows PlotUnits.
enum class Quantity { Other, Speed, Altitude, VerticalSpeed };

struct PlotVariable {
  std::string_view name;
  std::string_view unit;  // the unit read() returns: m/s or m for the quantities above
  double (*read)(const fdm::rt::Snapshot&);
  Quantity quantity = Quantity::Other;
};

/// How a variable is shown: its read() value times `per_read_unit` is in `symbol`.
struct DisplayUnit {
  double per_read_unit;
  std::string_view symbol;
};

DisplayUnit display_unit(const PlotVariable& v, PlotUnits units);

std::span<const PlotVariable> plot_variables();
/// The variable of that name, or nullptr.
const PlotVariable* find_plot_variable(std::string_view name);

}  // namespace flightsim::instruments
