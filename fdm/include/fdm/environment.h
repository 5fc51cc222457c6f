#pragma once
// Everything outside the vehicle: the planet, the air and the wind.
#include "fdm/atmosphere.h"
#include "fdm/earth_model.h"
#include "fdm/wind.h"

namespace fdm {

struct Environment {
  EarthModel earth = EarthModel::make(EarthKind::Wgs84Rotating);
  Atmosphere atmosphere;
  WindProfile wind;
};

}  // namespace fdm
