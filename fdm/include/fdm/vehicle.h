#pragma once
// A vehicle is data: its mass elements and the force models built from its file.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdm/force_model.h"
#include "fdm/mass.h"

namespace fdm {

/// Structural and speed limits; exceeding one is reported as an event (not enforced).
struct Limits {
  std::optional<double> max_load_factor;       // positive g limit, body -z
  std::optional<double> min_load_factor;       // negative g limit
  std::optional<double> never_exceed_ias_mps;  // V_NE, indicated
};

class Vehicle {
 public:
  Vehicle(std::string name, std::vector<MassElement> mass_elements,
          std::vector<std::unique_ptr<ForceModel>> force_models, Limits limits = {});

  const std::string& name() const { return name_; }
  const MassProperties& mass() const { return mass_; }
  const std::vector<MassElement>& mass_elements() const { return mass_elements_; }
  const Limits& limits() const { return limits_; }

  /// Sum of all force models (gravity excluded). Pure.
  ForcesMoments forces(const FlightConditions& c) const;

 private:
  std::string name_;
  std::vector<MassElement> mass_elements_;
  MassProperties mass_;
  std::vector<std::unique_ptr<ForceModel>> force_models_;
  Limits limits_;
};

}  // namespace fdm
