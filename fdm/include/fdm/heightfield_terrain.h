#pragma once
// A generated, deterministic heightfield around an airfield: the ground the FDM's gear touches
// and the renderer draws, from the same nodes and the same triangles.
//
// The grid lives in a local plane (east, north) [m] around a reference point. The mapping to
// latitude and longitude is linear (an equirectangular chart with the meridian and prime-vertical
// radii of the reference point), so it inverts exactly; each grid cell is split into two
// triangles along the same diagonal as the drawn mesh, and heights (above the ellipsoid) are
// interpolated linearly within the triangle. The drawn mesh places each node at its geodetic
// latitude, longitude and height: the flat 3-D triangles and this interpolation differ by the
// sag of the ellipsoid over one cell, c^2 / (8 R) = 0.2 mm for c = 100 m.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "fdm/elevation_grid.h"
#include "fdm/terrain.h"

namespace fdm {

/// What covers the ground at a grid node (the renderer's textures; the FDM sees Surface).
enum class LandCover : std::uint8_t { Grass, Field, Forest, Rock, Water, Airfield };

/// A paved rectangle in the local plane: runway, taxiway or apron.
struct PavedArea {
  Eigen::Vector2d centre_en_m = Eigen::Vector2d::Zero();  // east, north of the reference point
  double heading_rad = 0.0;                               // direction of the length, from north
  double length_m = 0.0;
  double width_m = 0.0;
  Surface surface = Surface::Concrete;
  bool contains(const Eigen::Vector2d& en_m) const;
  /// The same given length_direction() (the unit vector along the length, east and north), which
  /// a caller asking often works out once.
  bool contains(const Eigen::Vector2d& en_m, const Eigen::Vector2d& along) const;
  Eigen::Vector2d length_direction() const;
  bool operator==(const PavedArea&) const = default;
};

struct Airfield {
  Geodetic reference;               // aerodrome reference point; height_m = field elevation
  PavedArea runway;                 // runway 1 (the low designator) lands along runway.heading_rad
  std::vector<PavedArea> taxiways;  // taxiways and aprons
  double magnetic_variation_rad = 0.0;  // east positive: magnetic heading = true - variation
  double utc_offset_h = 0.0;        // local (civil) time = UTC + offset
  bool operator==(const Airfield&) const = default;
};

struct HeightfieldParameters {
  Airfield airfield;
  double half_extent_m = 16000.0;   // the grid covers [-half, +half] in east and north
  double cell_m = 100.0;
  double hill_scale_m = 1.0;        // 0: the whole region flat at field elevation (tests)
  std::uint32_t seed = 1;
  /// A user's elevation model: when set, the natural ground is its heights (no generated hills,
  /// no lake, no water at all); the airfield is still levelled and the covers still generated.
  std::shared_ptr<const ElevationGrid> elevation;
  /// The same ground: every parameter equal and the same elevation model (the same object).
  bool operator==(const HeightfieldParameters&) const = default;
};

/// The default airfield: a fictional field ("Flightsim Field") at 47.0 N 8.0 E, 420 m, runway
/// 09/27 (true heading 092 deg, magnetic variation +2 deg), 1200 x 30 m, with a parallel taxiway
/// on the north side, two connectors and an apron. Hills rise with distance; a lake lies to the
/// south-east.
HeightfieldParameters default_heightfield();

/// The default airfield on a user's elevation model: its field elevation is the model's height
/// at the reference point, so the levelled airfield sits in the ground rather than on a plinth.
HeightfieldParameters default_heightfield_on(std::shared_ptr<const ElevationGrid> elevation);

class HeightfieldTerrain final : public Terrain {
 public:
  explicit HeightfieldTerrain(const HeightfieldParameters& p);

  TerrainSample at(const Geodetic& where) const override;
  /// The highest node: the triangles interpolate between nodes and the edges hold, so no answer of
  /// at() is higher.
  double highest_elevation_m() const override { return highest_m_; }

  /// The chart: local plane coordinates of a latitude and longitude, and back.
  Eigen::Vector2d local_from_geodetic(double latitude_rad, double longitude_rad) const;
  Geodetic geodetic_from_local(const Eigen::Vector2d& en_m, double height_m) const;

  /// Height above the ellipsoid at a local plane point (triangle interpolation), and the
  /// gradient (dh/de, dh/dn) of that triangle.
  double height_at(const Eigen::Vector2d& en_m) const;
  Eigen::Vector2d gradient_at(const Eigen::Vector2d& en_m) const;
  Surface surface_at(const Eigen::Vector2d& en_m) const;

  // The grid, for the renderer: nodes i (east) and j (north) in [0, nodes_per_side()).
  int nodes_per_side() const { return n_; }
  Eigen::Vector2d node_en(int i, int j) const;
  double node_height(int i, int j) const { return h_[index(i, j)]; }
  LandCover node_cover(int i, int j) const { return cover_[index(i, j)]; }
  /// Water covers the nodes at or below this height; -infinity on a user's elevation model.
  double water_level_m() const { return water_level_m_; }
  const HeightfieldParameters& parameters() const { return p_; }

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * n_ + i; }
  struct Cell {
    int i, j;        // lower-left node
    double u, v;     // position within the cell, 0..1
  };
  Cell cell_of(const Eigen::Vector2d& en_m) const;
  double height_in(const Cell& c) const;
  Eigen::Vector2d gradient_in(const Cell& c) const;
  Surface surface_in(const Eigen::Vector2d& en_m, const Cell& c) const;
  void generate();
  double natural_height(const Eigen::Vector2d& en_m) const;
  double airfield_blend(const Eigen::Vector2d& en_m) const;  // 1 on the levelled area, 0 away

  HeightfieldParameters p_;
  int n_;
  double m_per_rad_lat_, m_per_rad_lon_, water_level_m_, highest_m_ = 0.0;
  std::vector<double> h_;
  std::vector<LandCover> cover_;
  std::vector<Surface> cell_surface_;  // natural surface of each cell (paved areas on top)
  struct Paved {
    PavedArea area;
    Eigen::Vector2d along;  // its length_direction()
  };
  std::vector<Paved> paved_;  // the runway, then the taxiways: the order surface_at() looks in
};

}  // namespace fdm
