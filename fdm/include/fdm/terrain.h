#pragma once
// The ground under the vehicle: what the landing gear (and a ground-impact check) asks of the
// world. Flat by default; the renderer's heightfield will answer through the same interface, so
// the wheels touch the ground that is drawn.
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "fdm/geodesy.h"

namespace fdm {

/// Surfaces of the friction tables 2-3 and 2-4 of the spec.
enum class Surface : std::uint8_t { Concrete, Tarmac, Dirt, Grass, Snow, Ice, Water };

struct TerrainSample {
  double elevation_m = 0.0;                                 // height above the ellipsoid
  Eigen::Vector3d normal_ned = Eigen::Vector3d(0, 0, -1);   // unit, pointing up out of the ground
  Surface surface = Surface::Concrete;
  bool wet = false;
};

class Terrain {
 public:
  virtual ~Terrain() = default;
  /// The ground at a geodetic latitude and longitude. Pure and thread-safe: the FDM calls it
  /// from its derivative.
  virtual TerrainSample at(const Geodetic& where) const = 0;
  /// No point of the ground is higher than this (above the ellipsoid): a wheel or a wing higher
  /// up need not ask at(). +infinity when the terrain cannot say.
  virtual double highest_elevation_m() const { return std::numeric_limits<double>::infinity(); }
};

/// A level surface at a constant height above the ellipsoid (it follows the ellipsoid's curvature).
class FlatTerrain final : public Terrain {
 public:
  explicit FlatTerrain(double elevation_m = 0.0, Surface surface = Surface::Concrete)
      : elevation_m_(elevation_m), surface_(surface) {}
  TerrainSample at(const Geodetic&) const override {
    TerrainSample s;
    s.elevation_m = elevation_m_;
    s.surface = surface_;
    return s;
  }
  double highest_elevation_m() const override { return elevation_m_; }

 private:
  double elevation_m_;
  Surface surface_;
};

}  // namespace fdm
