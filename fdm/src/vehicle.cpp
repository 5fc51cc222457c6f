#include "fdm/vehicle.h"

namespace fdm {

Vehicle::Vehicle(std::string name, std::vector<MassElement> mass_elements,
                 std::vector<std::unique_ptr<ForceModel>> force_models, Limits limits)
    : name_(std::move(name)),
      mass_elements_(std::move(mass_elements)),
      mass_(MassProperties::from_elements(mass_elements_)),
      force_models_(std::move(force_models)),
      limits_(limits) {}

ForcesMoments Vehicle::forces(const FlightConditions& c) const {
  ForcesMoments total;
  for (const auto& m : force_models_) total += m->compute(c);
  return total;
}

}  // namespace fdm
