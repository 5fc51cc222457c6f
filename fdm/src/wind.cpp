#include "fdm/wind.h"

#include <stdexcept>
#include <string>

namespace fdm {

WindProfile::WindProfile(std::vector<Layer> layers) : layers_(std::move(layers)) {
  for (std::size_t i = 1; i < layers_.size(); ++i)
    if (!(layers_[i].altitude_m > layers_[i - 1].altitude_m))
      throw std::invalid_argument("wind layers must have strictly increasing altitudes, but layer " +
                                  std::to_string(i + 1) + " is not above layer " + std::to_string(i));
}

Eigen::Vector3d WindProfile::wind_ned_mps(double h) const {
  if (layers_.empty()) return Eigen::Vector3d::Zero();
  if (!(h > layers_.front().altitude_m)) return layers_.front().wind_ned_mps;
  if (h >= layers_.back().altitude_m) return layers_.back().wind_ned_mps;
  std::size_t i = 1;
  while (layers_[i].altitude_m < h) ++i;  // a handful of layers: a linear scan is the fastest
  const Layer& lo = layers_[i - 1];
  const Layer& hi = layers_[i];
  const double t = (h - lo.altitude_m) / (hi.altitude_m - lo.altitude_m);
  return lo.wind_ned_mps + t * (hi.wind_ned_mps - lo.wind_ned_mps);
}

}  // namespace fdm
