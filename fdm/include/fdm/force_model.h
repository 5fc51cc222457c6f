#pragma once
// A physical component that produces forces and moments (a body, a wing, a gear leg, ...).
// compute() is const and has no side effects: it is called four times per RK4 step.
#include "fdm/flight_conditions.h"
#include "fdm/rigid_body.h"

namespace fdm {

class ForceModel {
 public:
  virtual ~ForceModel() = default;
  /// Forces and moments about the body origin, in body axes.
  virtual ForcesMoments compute(const FlightConditions& c) const = 0;
};

}  // namespace fdm
