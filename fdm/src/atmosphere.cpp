#include "fdm/atmosphere.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fdm {
namespace {

constexpr double kG0 = 9.80665;          // m/s^2, standard gravity [13]
constexpr double kM0 = 28.9644;          // kg/kmol, sea-level mean molecular weight [13]
constexpr double kRstar = 8314.32;       // J/(kmol K), gas constant of US76 [13]
constexpr double kGamma = 1.4;           // ratio of specific heats of air
constexpr double kSutherlandBeta = 1.458e-6;  // kg/(s m K^0.5), (2.43)
constexpr double kSutherlandS = 110.4;   // K, Sutherland constant
constexpr double kGMR = kG0 * kM0 / kRstar;  // hydrostatic constant, K/m

struct Layer {
  double base_geopotential_m;
  double lapse_K_per_m;  // dT/dH, Table 2-1
  double base_temperature_K;
  double base_pressure_Pa;
};

constexpr std::array<double, 8> kBaseH_m{0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0};
constexpr std::array<double, 7> kLapse{-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3};

double pressure_in_layer(const Layer& l, double h) {
  const double dh = h - l.base_geopotential_m;
  if (l.lapse_K_per_m == 0.0) return l.base_pressure_Pa * std::exp(-kGMR * dh / l.base_temperature_K);  // (2.40)
  const double t = l.base_temperature_K + l.lapse_K_per_m * dh;                                       // (2.38)
  return l.base_pressure_Pa * std::pow(l.base_temperature_K / t, kGMR / l.lapse_K_per_m);             // (2.39)
}

// Base temperatures and pressures of the seven layers by integrating up from sea level, once.
std::array<Layer, 7> make_layers() {
  std::array<Layer, 7> layers{};
  double t = 288.15, p = 101325.0;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    layers[i] = Layer{kBaseH_m[i], kLapse[i], t, p};
    const double dh = kBaseH_m[i + 1] - kBaseH_m[i];
    p = pressure_in_layer(layers[i], kBaseH_m[i + 1]);
    t += kLapse[i] * dh;
  }
  return layers;
}

const std::array<Layer, 7> kLayers = make_layers();

}  // namespace

double Atmosphere::geopotential_from_geometric(double z) {
  return kEarthRadiusForGeopotential_m * z / (kEarthRadiusForGeopotential_m + z);
}

double Atmosphere::geometric_from_geopotential(double h) {
  return kEarthRadiusForGeopotential_m * h / (kEarthRadiusForGeopotential_m - h);
}

AtmosphereState Atmosphere::at_geometric(double z) const {
  return at_geopotential(geopotential_from_geometric(std::min(z, kMaxGeometricAltitude_m)));
}

namespace {

// Layers are few; the last one whose base is below h (the first for h below sea level), found
// from the bottom: aircraft fly in the first one or two (a NaN h gives NaN in any layer).
const Layer& layer_at(double h) {
  std::size_t i = 0;
  while (i + 1 < kLayers.size() && h >= kLayers[i + 1].base_geopotential_m) ++i;
  return kLayers[i];
}

}  // namespace

AtmosphereState Atmosphere::at_geopotential(double h) const {
  h = std::min(h, geopotential_from_geometric(kMaxGeometricAltitude_m));
  const Layer& l = layer_at(h);
  const double t_std = l.base_temperature_K + l.lapse_K_per_m * (h - l.base_geopotential_m);
  AtmosphereState s;
  s.temperature_K = t_std + isa_offset_K_;
  s.pressure_Pa = pressure_in_layer(l, h);
  s.density_kg_m3 = s.pressure_Pa * kM0 / (kRstar * s.temperature_K);             // (2.41)
  s.speed_of_sound_mps = std::sqrt(kGamma * kRstar * s.temperature_K / kM0);      // (2.42)
  s.dynamic_viscosity_Pa_s =
      kSutherlandBeta * s.temperature_K * std::sqrt(s.temperature_K) / (s.temperature_K + kSutherlandS);  // (2.43)
  s.kinematic_viscosity_m2_s = s.dynamic_viscosity_Pa_s / s.density_kg_m3;      // (2.44)
  return s;
}

AtmosphereState Atmosphere::vertical_gradient_at(const AtmosphereState& s, double z) const {
  // Above 86 km at_geometric holds its values: no gradient.
  if (!(z < kMaxGeometricAltitude_m)) return AtmosphereState{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double r0_over_r = kEarthRadiusForGeopotential_m / (kEarthRadiusForGeopotential_m + z);
  const double dH_dz = r0_over_r * r0_over_r;  // of (2.37)
  const Layer& l = layer_at(geopotential_from_geometric(z));
  const double t = s.temperature_K, t_std = t - isa_offset_K_;  // the pressure follows the standard day
  AtmosphereState d;
  d.temperature_K = l.lapse_K_per_m * dH_dz;                             // (2.38)
  d.pressure_Pa = -kGMR * s.pressure_Pa / t_std * dH_dz;                  // dp/dH of (2.39), (2.40)
  const double dlnT = d.temperature_K / t;
  d.density_kg_m3 = s.density_kg_m3 * (d.pressure_Pa / s.pressure_Pa - dlnT);  // (2.41)
  d.speed_of_sound_mps = 0.5 * s.speed_of_sound_mps * dlnT;                    // (2.42)
  const double dln_mu = (1.5 - t / (t + kSutherlandS)) * dlnT;                 // (2.43)
  d.dynamic_viscosity_Pa_s = s.dynamic_viscosity_Pa_s * dln_mu;
  d.kinematic_viscosity_m2_s = s.kinematic_viscosity_m2_s * (dln_mu - d.density_kg_m3 / s.density_kg_m3);  // (2.44)
  return d;
}

double Atmosphere::pressure_altitude_m(double p) {
  std::size_t i = kLayers.size() - 1;
  while (i > 0 && p > kLayers[i].base_pressure_Pa) --i;
  const Layer& l = kLayers[i];
  if (l.lapse_K_per_m == 0.0) return l.base_geopotential_m - l.base_temperature_K / kGMR * std::log(p / l.base_pressure_Pa);
  const double t = l.base_temperature_K * std::pow(l.base_pressure_Pa / p, l.lapse_K_per_m / kGMR);
  return l.base_geopotential_m + (t - l.base_temperature_K) / l.lapse_K_per_m;
}

}  // namespace fdm
