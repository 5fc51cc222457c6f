#pragma once
// U.S. Standard Atmosphere 1976 [13], spec 2.4.1, from -5 km to 86 km geometric altitude
// (the seven layers up to 84.852 km geopotential). Above 86 km the values of 86 km are
// returned: the model there needs the molecular-diffusion equations, and an aircraft never
// goes there. Below -5 km the lowest layer is extrapolated.
//
// Where the spec's summary differs from the standard we follow the standard [13]:
//  - M0 = 28.9644 kg/kmol and R* = 8314.32 J/(kmol K) (the spec computes 28.9645 from Table 2-2);
//  - the layer base pressures are derived from the hydrostatic equation rather than taken from
//    the rounded Table 2-1 (22632.0 there is 22632.06 in the standard);
//  - (2.40) lacks its minus sign: p = p_j exp(-g0 M0 (H - H_j) / (R* T_j));
//  - h in (2.38)-(2.40) is the geopotential altitude H = r0 Z / (r0 + Z), r0 = 6356.766 km.
// A non-standard day adds a constant offset to the temperature at every altitude; the pressure
// stays that of the standard day at the same geopotential altitude (so pressure altitude equals
// geopotential altitude) and density follows from the gas law.

namespace fdm {

struct AtmosphereState {
  double temperature_K;
  double pressure_Pa;
  double density_kg_m3;
  double speed_of_sound_mps;
  double dynamic_viscosity_Pa_s;
  double kinematic_viscosity_m2_s;
};

class Atmosphere {
 public:
  static constexpr double kEarthRadiusForGeopotential_m = 6356766.0;
  static constexpr double kMinAltitude_m = -5000.0;
  static constexpr double kMaxGeometricAltitude_m = 86000.0;

  Atmosphere() = default;  // the standard day
  explicit Atmosphere(double isa_offset_K) : isa_offset_K_(isa_offset_K) {}

  double isa_offset_K() const { return isa_offset_K_; }

  static double geopotential_from_geometric(double z_m);
  static double geometric_from_geopotential(double h_m);

  AtmosphereState at_geometric(double z_m) const;
  AtmosphereState at_geopotential(double h_m) const;
  /// d/dz of each quantity of `s` = at_geometric(z), per metre of geometric height: the layer's
  /// lapse, the hydrostatic equation and (2.41)-(2.44) differentiated (what an RK4 step's later
  /// stages need to find their air from the step's start: step_neighbourhood.h). Zero above 86 km.
  AtmosphereState vertical_gradient_at(const AtmosphereState& s, double z_m) const;

  /// Pressure altitude: the geopotential altitude at which the standard day has pressure p
  /// (the inverse of (2.39), (2.40)); what an altimeter set to 1013.25 hPa reads.
  static double pressure_altitude_m(double pressure_Pa);
  static constexpr double kSeaLevelPressure_Pa = 101325.0;
  static constexpr double kSeaLevelDensity_kg_m3 = 1.225;  // 101325 M0 / (R* 288.15), rounded as tabulated
  static constexpr double kSeaLevelSpeedOfSound_mps = 340.294;

 private:
  double isa_offset_K_ = 0.0;
};

}  // namespace fdm
