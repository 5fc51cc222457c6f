#pragma once
// Steady wind that may vary linearly with altitude (NASA check cases 7 and 8).
#include <vector>

#include <Eigen/Core>

namespace fdm {

/// Wind velocity (the velocity of the air mass relative to the Earth, "blowing toward") in NED
/// axes, as a function of geodetic altitude: linear between the given layers, constant above the
/// highest and below the lowest. No layers means still air.
class WindProfile {
 public:
  struct Layer {
    double altitude_m;
    Eigen::Vector3d wind_ned_mps;
  };

  WindProfile() = default;
  /// Layers must have strictly increasing altitudes (throws std::invalid_argument).
  explicit WindProfile(std::vector<Layer> layers);
  static WindProfile steady(const Eigen::Vector3d& wind_ned_mps) { return WindProfile({{0.0, wind_ned_mps}}); }

  Eigen::Vector3d wind_ned_mps(double altitude_m) const;
  const std::vector<Layer>& layers() const { return layers_; }

 private:
  std::vector<Layer> layers_;
};

}  // namespace fdm
