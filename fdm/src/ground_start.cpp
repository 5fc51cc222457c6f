#include "fdm/ground_start.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fdm {
namespace {

// The body's downward acceleration at rest at a height: positive when it would fall.
double sink_acceleration(const std::shared_ptr<const Vehicle>& v, const Environment& env, InitialConditions ic,
                         double height_m) {
  ic.position.height_m = height_m;
  Simulation sim(v, env, ic, 0.001);
  return sim.derivative(sim.state()).vel_body_dot.z();
}

}  // namespace

InitialConditions ground_start(std::shared_ptr<const Vehicle> vehicle, const Environment& env, const GroundStart& g) {
  if (!env.terrain) throw std::runtime_error("a start on the ground needs a terrain");
  const double ground_m = env.terrain->at(g.position).elevation_m;
  InitialConditions ic;
  ic.position = g.position;
  ic.attitude.heading_rad = g.heading_rad;
  // Falling freely 10 m up; held up (or pushed out) at the ground's height minus 10 m.
  double lo = ground_m - 10.0, hi = ground_m + 10.0;
  if (!(sink_acceleration(vehicle, env, ic, hi) > 0.0) || !(sink_acceleration(vehicle, env, ic, lo) < 0.0))
    throw std::runtime_error("the landing gear of " + vehicle->name() + " does not carry it within 10 m of the ground");
  for (int i = 0; i < 50; ++i) {  // 20 m / 2^50: far below a millimetre
    const double mid = 0.5 * (lo + hi);
    (sink_acceleration(vehicle, env, ic, mid) > 0.0 ? hi : lo) = mid;
  }
  ic.position.height_m = 0.5 * (lo + hi);

  // Settle in pitch and roll with the brakes on (the bisection held the attitude level).
  constexpr double kStep_s = 0.002;
  Simulation sim(vehicle, env, ic, kStep_s);
  Controls brakes;
  brakes.parking_brake = true;
  for (int i = 0; i < static_cast<int>(g.settle_s / kStep_s); ++i) sim.step(brakes);
  const FlightConditions c = sim.conditions();
  ic.position = c.position.geodetic();
  ic.attitude = euler_from_dcm(c.T_body_from_ned);
  ic.vel_ned_mps.setZero();
  ic.airspeed_mps.reset();
  ic.omega_body_rps = c.T_ecef_from_body.transpose() * env.earth.omega_ecef_rps();  // at rest on the Earth
  return ic;
}

std::optional<GroundStart> runway_position(const HeightfieldTerrain& terrain, std::string_view end, double distance_m) {
  const Airfield& field = terrain.parameters().airfield;
  const PavedArea& rwy = field.runway;
  // The runway's designators: the heading along which runway 1 is landed, magnetic, in tens of
  // degrees; the other end is the reciprocal.
  const double magnetic_deg =
      (rwy.heading_rad - field.magnetic_variation_rad) * 180.0 / std::numbers::pi;
  auto designator = [](double deg) {
    int d = static_cast<int>(std::lround(std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0) / 10.0));
    if (d == 0) d = 36;
    return (d < 10 ? "0" : "") + std::to_string(d);
  };
  double heading = rwy.heading_rad;
  if (end == designator(magnetic_deg + 180.0)) heading += std::numbers::pi;
  else if (end != designator(magnetic_deg)) return std::nullopt;
  const Eigen::Vector2d along(std::sin(heading), std::cos(heading));  // east, north
  const Eigen::Vector2d en = rwy.centre_en_m + (distance_m - 0.5 * rwy.length_m) * along;
  GroundStart g;
  g.position = terrain.geodetic_from_local(en, field.reference.height_m);
  g.heading_rad = std::remainder(heading, 2.0 * std::numbers::pi);
  return g;
}

}  // namespace fdm
