#pragma once
// Everything outside the vehicle: the planet, the air, the wind and the ground.
#include <memory>

#include "fdm/atmosphere.h"
#include "fdm/earth_model.h"
#include "fdm/terrain.h"
#include "fdm/wind.h"

namespace fdm {

struct Environment {
  EarthModel earth = EarthModel::make(EarthKind::Wgs84Rotating);
  Atmosphere atmosphere;
  WindProfile wind;
  std::shared_ptr<const Terrain> terrain = std::make_shared<const FlatTerrain>();
};

}  // namespace fdm
