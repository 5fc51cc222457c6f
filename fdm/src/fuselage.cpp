#include "fdm/fuselage.h"

namespace fdm {

Fuselage::Fuselage(FuselageData d) : d_(std::move(d)) {
  require_non_negative(d_.area_m2, "fuselage area");
  require_non_negative(d_.length_m, "fuselage reference length");
  shared_ = d_.tables.shared_searches();
}

ForcesMoments Fuselage::compute(const FlightConditions& c) const {
  const LocalFlow flow = local_flow(c, d_.reference_point_body_m);
  return surface_forces(flow, d_.tables(d_.tables.angles_read(flow), shared_), d_.area_m2, d_.length_m, d_.reference_point_body_m);
}

}  // namespace fdm
