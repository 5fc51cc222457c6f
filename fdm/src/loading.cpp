#include "fdm/loading.h"

#include <algorithm>

#include "fdm/vehicle.h"
#include "xml_document.h"

namespace fdm {

namespace {

std::string kg_text(double kg) { return format_number(kg) + " kg"; }

template <class Item>
Item& find_named(std::vector<Item>& items, const std::string& name, const char* what) {
  for (Item& item : items)
    if (item.name == name) return item;
  std::string names;
  for (const Item& item : items) names += (names.empty() ? "'" : ", '") + item.name + "'";
  throw LoadingError(std::string("a ") + what + " named " + (names.empty() ? "(the vehicle has none)" : "one of " + names) +
                     ", found '" + name + "'");
}

void check_mass(const std::string& what, double kg, double max_kg) {
  if (!(kg >= 0.0 && kg <= max_kg))
    throw LoadingError(what + ": expected a mass from 0 to " + kg_text(max_kg) + ", found " + kg_text(kg));
}

}  // namespace

std::pair<double, double> cg_limits_at(const std::vector<CgEnvelopePoint>& envelope, double mass_kg) {
  const auto above = std::find_if(envelope.begin(), envelope.end(), [&](const auto& p) { return p.mass_kg > mass_kg; });
  if (above == envelope.begin()) return {above->forward_limit_x_m, above->aft_limit_x_m};
  if (above == envelope.end()) return {envelope.back().forward_limit_x_m, envelope.back().aft_limit_x_m};
  const CgEnvelopePoint& below = *(above - 1);
  const double f = (mass_kg - below.mass_kg) / (above->mass_kg - below.mass_kg);
  return {below.forward_limit_x_m + f * (above->forward_limit_x_m - below.forward_limit_x_m),
          below.aft_limit_x_m + f * (above->aft_limit_x_m - below.aft_limit_x_m)};
}

void check_load_limits(const LoadLimits& limits, const MassProperties& mass) {
  if (limits.max_total_mass_kg && mass.mass_kg > *limits.max_total_mass_kg)
    throw LoadingError("the total mass: expected at most " + kg_text(*limits.max_total_mass_kg) + ", found " +
                       kg_text(mass.mass_kg));
  if (limits.cg_envelope.empty()) return;
  const auto [forward_m, aft_m] = cg_limits_at(limits.cg_envelope, mass.mass_kg);
  const double x_m = mass.cm_body_m().x();
  if (!(x_m <= forward_m && x_m >= aft_m))
    throw LoadingError("the centre of mass at " + kg_text(mass.mass_kg) + ": expected body x from " +
                       format_number(aft_m) + " m (aft limit) to " + format_number(forward_m) +
                       " m (forward limit), found " + format_number(x_m) + " m");
}

Vehicle Vehicle::with_loading(const Loading& loading) const {
  Vehicle v = *this;
  for (const auto& [name, kg] : loading.station_mass_kg) {
    Station& st = find_named(v.stations_, name, "station");
    check_mass("station '" + name + "'", kg, st.max_mass_kg.value_or(1e9));
    st.mass_kg = kg;
  }
  for (const auto& [name, kg] : loading.fuel_mass_kg) {
    FuelTank& tank = find_named(v.tanks_, name, "fuel tank");
    check_mass("fuel tank '" + name + "' (its capacity)", kg, tank.capacity_kg);
    tank.initial_kg = kg;
  }
  Vehicle loaded = v.with_mass_elements(v.mass_elements_);
  check_load_limits(loaded.load_limits_, loaded.mass());
  return loaded;
}

}  // namespace fdm
