#pragma once
// A vehicle is data: its mass elements and the force models built from its file.
#include <memory>
#include <string>
#include <vector>

#include "fdm/force_model.h"
#include "fdm/mass.h"

namespace fdm {

class Vehicle {
 public:
  Vehicle(std::string name, std::vector<MassElement> mass_elements,
          std::vector<std::unique_ptr<ForceModel>> force_models);

  const std::string& name() const { return name_; }
  const MassProperties& mass() const { return mass_; }
  const std::vector<MassElement>& mass_elements() const { return mass_elements_; }

  /// Sum of all force models (gravity excluded). Pure.
  ForcesMoments forces(const FlightConditions& c) const;

 private:
  std::string name_;
  std::vector<MassElement> mass_elements_;
  MassProperties mass_;
  std::vector<std::unique_ptr<ForceModel>> force_models_;
};

}  // namespace fdm
