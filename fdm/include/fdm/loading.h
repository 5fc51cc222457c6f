#pragma once
// Mass and balance: where the payload goes (seats, baggage), what the tanks hold, and the limits
// the aircraft file declares for them (the handbook's weight and balance section).
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "fdm/mass.h"

namespace fdm {

/// A place a load can go, a seat or a baggage area: a point mass at the station (spec 2.7).
struct Station {
  std::string name;
  Eigen::Vector3d cm_body_m = Eigen::Vector3d::Zero();
  double mass_kg = 0.0;                // as the vehicle is loaded now
  std::optional<double> max_mass_kg;   // the placard's limit, when the handbook gives one
};

/// One row of a centre-of-mass envelope: at this total mass the centre of mass must lie between
/// the two body-x limits (x forward, so the forward limit is the larger x).
struct CgEnvelopePoint {
  double mass_kg = 0.0;
  double forward_limit_x_m = 0.0;
  double aft_limit_x_m = 0.0;
};

struct LoadLimits {
  std::optional<double> max_total_mass_kg;   // maximum take-off mass
  std::vector<CgEnvelopePoint> cg_envelope;  // by increasing mass; linear between rows, held beyond
};

/// A loading asked for: masses by station name and fuel by tank name. What it does not name keeps
/// the vehicle's default.
struct Loading {
  std::vector<std::pair<std::string, double>> station_mass_kg;
  std::vector<std::pair<std::string, double>> fuel_mass_kg;
};

/// A loading outside the aircraft's limits; what() says which limit, expected and found.
class LoadingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The centre-of-mass limits at a total mass, interpolated in the envelope: {forward, aft}.
std::pair<double, double> cg_limits_at(const std::vector<CgEnvelopePoint>& envelope, double mass_kg);
/// Throws LoadingError when the mass or its centre is outside the limits.
void check_load_limits(const LoadLimits& limits, const MassProperties& mass);

}  // namespace fdm
