#include "fdm/heightfield_terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fdm/geodesy.h"

namespace fdm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Integer hash (a variant of the "lowbias32" mixer) to [0, 1): the same everywhere, no RNG state.
double hash01(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<double>(h) / 4294967296.0;
}

double value_noise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  const double u = smoothstep(0.0, 1.0, x - fx), v = smoothstep(0.0, 1.0, y - fy);
  const double a = hash01(ix, iy, seed), b = hash01(ix + 1, iy, seed);
  const double c = hash01(ix, iy + 1, seed), d = hash01(ix + 1, iy + 1, seed);
  return (a + (b - a) * u) * (1.0 - v) + (c + (d - c) * u) * v;
}

// Fractal sum of value noise, normalised to [0, 1].
double fbm(double x, double y, std::uint32_t seed, int octaves = 5) {
  double sum = 0.0, amp = 1.0, norm = 0.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * value_noise(x, y, seed + static_cast<std::uint32_t>(o) * 101u);
    norm += amp;
    amp *= 0.5;
    x = 2.03 * x + 17.1;
    y = 2.03 * y - 5.3;
  }
  return sum / norm;
}

// Distance from a point outside a rectangle to it (0 inside).
double distance_outside(const PavedArea& a, const Eigen::Vector2d& en) {
  const Eigen::Vector2d along(std::sin(a.heading_rad), std::cos(a.heading_rad));
  const Eigen::Vector2d across(along.y(), -along.x());
  const Eigen::Vector2d d = en - a.centre_en_m;
  const double dx = std::max(std::abs(d.dot(along)) - 0.5 * a.length_m, 0.0);
  const double dy = std::max(std::abs(d.dot(across)) - 0.5 * a.width_m, 0.0);
  return std::hypot(dx, dy);
}

PavedArea paved(Eigen::Vector2d centre, double heading_deg, double length, double width, Surface s) {
  return PavedArea{centre, heading_deg * kDeg, length, width, s};
}

// The lake south-east of the field, and its shore (a radius that varies with the bearing).
const Eigen::Vector2d kLakeCentre(3600.0, -3200.0);
constexpr double kLakeRadius_m = 1100.0;

}  // namespace

bool PavedArea::contains(const Eigen::Vector2d& en_m) const { return contains(en_m, length_direction()); }

Eigen::Vector2d PavedArea::length_direction() const { return {std::sin(heading_rad), std::cos(heading_rad)}; }

bool PavedArea::contains(const Eigen::Vector2d& en_m, const Eigen::Vector2d& along) const {
  const Eigen::Vector2d d = en_m - centre_en_m;
  const double a = d.dot(along), c = d.x() * along.y() - d.y() * along.x();
  return std::abs(a) <= 0.5 * length_m && std::abs(c) <= 0.5 * width_m;
}

HeightfieldParameters default_heightfield() {
  HeightfieldParameters p;
  Airfield& f = p.airfield;
  f.reference = {47.0 * kDeg, 8.0 * kDeg, 420.0};
  f.magnetic_variation_rad = 2.0 * kDeg;
  f.utc_offset_h = 1.0;
  f.runway = paved({0.0, 0.0}, 92.0, 1200.0, 30.0, Surface::Concrete);
  // North of the runway (the left side landing 09): "north" = the runway heading - 90 deg.
  const Eigen::Vector2d north(std::sin(2.0 * kDeg), std::cos(2.0 * kDeg));
  const Eigen::Vector2d east(north.y(), -north.x());
  f.taxiways = {
      paved(90.0 * north, 92.0, 1100.0, 10.5, Surface::Tarmac),                    // parallel taxiway
      paved(45.0 * north - 550.0 * east, 2.0, 90.0, 10.5, Surface::Tarmac),        // connector A (west)
      paved(45.0 * north + 550.0 * east, 2.0, 90.0, 10.5, Surface::Tarmac),        // connector C (east)
      paved(45.0 * north + 0.0 * east, 2.0, 90.0, 15.0, Surface::Tarmac),          // connector B (mid)
      paved(175.0 * north + 60.0 * east, 92.0, 200.0, 150.0, Surface::Tarmac),     // apron
  };
  return p;
}

HeightfieldParameters default_heightfield_on(std::shared_ptr<const ElevationGrid> elevation) {
  HeightfieldParameters p = default_heightfield();
  p.airfield.reference.height_m = elevation->height_at(Eigen::Vector2d::Zero());
  p.elevation = std::move(elevation);
  return p;
}

HeightfieldTerrain::HeightfieldTerrain(const HeightfieldParameters& p)
    : p_(p), n_(static_cast<int>(std::lround(2.0 * p.half_extent_m / p.cell_m)) + 1) {
  // WGS-84 meridian (M) and prime-vertical (N) radii at the reference latitude.
  const Ellipsoid::Radii r = Ellipsoid::wgs84().radii_of_curvature(std::sin(p.airfield.reference.latitude_rad));
  m_per_rad_lat_ = r.meridian_m;
  m_per_rad_lon_ = r.prime_vertical_m * std::cos(p.airfield.reference.latitude_rad);
  // The generated lake's surface; a user's model has no water (its lakes are not marked in it).
  water_level_m_ = p.elevation ? -std::numeric_limits<double>::infinity() : p.airfield.reference.height_m - 4.0;
  generate();
  highest_m_ = *std::max_element(h_.begin(), h_.end());
  // The paved areas in the order surface_at() looks at them, each with its direction's trig.
  paved_.push_back({p_.airfield.runway, p_.airfield.runway.length_direction()});
  for (const PavedArea& t : p_.airfield.taxiways) paved_.push_back({t, t.length_direction()});
}

Eigen::Vector2d HeightfieldTerrain::local_from_geodetic(double latitude_rad, double longitude_rad) const {
  const Geodetic& r = p_.airfield.reference;
  // Within half a turn the remainder is the difference itself, exactly (the nearest multiple of
  // a full turn is 0): the library's remainder only beyond.
  const double dlon_raw = longitude_rad - r.longitude_rad;
  const double dlon =
      std::abs(dlon_raw) < std::numbers::pi ? dlon_raw : std::remainder(dlon_raw, 2.0 * std::numbers::pi);
  return {dlon * m_per_rad_lon_, (latitude_rad - r.latitude_rad) * m_per_rad_lat_};
}

Geodetic HeightfieldTerrain::geodetic_from_local(const Eigen::Vector2d& en_m, double height_m) const {
  const Geodetic& r = p_.airfield.reference;
  return {r.latitude_rad + en_m.y() / m_per_rad_lat_, r.longitude_rad + en_m.x() / m_per_rad_lon_, height_m};
}

Eigen::Vector2d HeightfieldTerrain::node_en(int i, int j) const {
  return {-p_.half_extent_m + i * p_.cell_m, -p_.half_extent_m + j * p_.cell_m};
}

HeightfieldTerrain::Cell HeightfieldTerrain::cell_of(const Eigen::Vector2d& en_m) const {
  const double top = static_cast<double>(n_ - 1);
  // Outside the grid: its edge. NaN (a blown-up state before the fault check sees it) goes to the
  // corner rather than becoming an index (g > 0 is false for NaN).
  const auto grid = [&](double v) {
    const double g = (v + p_.half_extent_m) / p_.cell_m;
    return g > 0.0 ? std::min(g, top) : 0.0;
  };
  const double x = grid(en_m.x()), y = grid(en_m.y());
  const int i = std::min(static_cast<int>(x), n_ - 2), j = std::min(static_cast<int>(y), n_ - 2);
  return {i, j, x - i, y - j};
}

// Cell nodes A (i, j), B (i+1, j), C (i+1, j+1), D (i, j+1); triangles ABC (u >= v) and ACD.
double HeightfieldTerrain::height_at(const Eigen::Vector2d& en_m) const { return height_in(cell_of(en_m)); }
Eigen::Vector2d HeightfieldTerrain::gradient_at(const Eigen::Vector2d& en_m) const { return gradient_in(cell_of(en_m)); }
Surface HeightfieldTerrain::surface_at(const Eigen::Vector2d& en_m) const { return surface_in(en_m, cell_of(en_m)); }

double HeightfieldTerrain::height_in(const Cell& c) const {
  const double hA = h_[index(c.i, c.j)], hB = h_[index(c.i + 1, c.j)];
  const double hC = h_[index(c.i + 1, c.j + 1)], hD = h_[index(c.i, c.j + 1)];
  if (c.u >= c.v) return hA + c.u * (hB - hA) + c.v * (hC - hB);
  return hA + c.v * (hD - hA) + c.u * (hC - hD);
}

Eigen::Vector2d HeightfieldTerrain::gradient_in(const Cell& c) const {
  const double hA = h_[index(c.i, c.j)], hB = h_[index(c.i + 1, c.j)];
  const double hC = h_[index(c.i + 1, c.j + 1)], hD = h_[index(c.i, c.j + 1)];
  if (c.u >= c.v) return Eigen::Vector2d(hB - hA, hC - hB) / p_.cell_m;
  return Eigen::Vector2d(hC - hD, hD - hA) / p_.cell_m;
}

Surface HeightfieldTerrain::surface_in(const Eigen::Vector2d& en_m, const Cell& c) const {
  for (const Paved& a : paved_)
    if (a.area.contains(en_m, a.along)) return a.area.surface;
  return cell_surface_[static_cast<std::size_t>(c.j) * (n_ - 1) + c.i];
}

TerrainSample HeightfieldTerrain::at(const Geodetic& where) const {
  const Eigen::Vector2d en = local_from_geodetic(where.latitude_rad, where.longitude_rad);
  const Cell c = cell_of(en);  // once for the height, the gradient and the surface
  const Eigen::Vector2d g = gradient_in(c);
  TerrainSample s;
  s.elevation_m = height_in(c);
  s.normal_ned = Eigen::Vector3d(-g.y(), -g.x(), -1.0).normalized();
  s.surface = surface_in(en, c);
  return s;
}

double HeightfieldTerrain::natural_height(const Eigen::Vector2d& en) const {
  if (p_.elevation) return p_.elevation->height_at(en);
  const double elev = p_.airfield.reference.height_m;
  const double d = en.norm();
  // Gentle rolling country near the field, hills beyond, a ridge of higher ground to the north.
  const double amp = 35.0 + 380.0 * smoothstep(2500.0, 14000.0, d) + 350.0 * smoothstep(5000.0, 15000.0, en.y());
  const double base = fbm(en.x() / 5200.0, en.y() / 5200.0, p_.seed, 6);
  const double rolling = std::max(0.0, base - 0.32) / 0.68;
  double h = elev + p_.hill_scale_m * amp * rolling * rolling * 1.6;
  // The lake basin: a noisy shore, the floor below the water level.
  const Eigen::Vector2d dl = en - kLakeCentre;
  const double bearing = std::atan2(dl.y(), dl.x());
  const double r = kLakeRadius_m * (0.8 + 0.45 * fbm(std::cos(bearing) * 1.7 + 3.0, std::sin(bearing) * 1.7, p_.seed + 7u, 3));
  const double in_lake = 1.0 - smoothstep(0.75 * r, 1.25 * r, dl.norm());
  h += p_.hill_scale_m * in_lake * ((water_level_m_ - 6.0) - h);
  return h;
}

double HeightfieldTerrain::airfield_blend(const Eigen::Vector2d& en) const {
  double d = distance_outside(p_.airfield.runway, en);
  for (const PavedArea& t : p_.airfield.taxiways) d = std::min(d, distance_outside(t, en));
  return 1.0 - smoothstep(120.0, 900.0, d);
}

void HeightfieldTerrain::generate() {
  const auto count = static_cast<std::size_t>(n_) * n_;
  h_.assign(count, 0.0);
  cover_.assign(count, LandCover::Grass);
  std::vector<double> blend(count);
  const double elev = p_.airfield.reference.height_m;
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i) {
      const Eigen::Vector2d en = node_en(i, j);
      const double w = airfield_blend(en);
      const double h = natural_height(en);
      h_[index(i, j)] = w >= 1.0 ? elev : h + w * (elev - h);
      blend[index(i, j)] = w;
    }
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i) {
      const std::size_t k = index(i, j);
      const Eigen::Vector2d en = node_en(i, j);
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, n_ - 1);
      const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, n_ - 1);
      const double slope = std::hypot((h_[index(i1, j)] - h_[index(i0, j)]) / ((i1 - i0) * p_.cell_m),
                                      (h_[index(i, j1)] - h_[index(i, j0)]) / ((j1 - j0) * p_.cell_m));
      const double forest = fbm(en.x() / 2300.0 + 40.0, en.y() / 2300.0, p_.seed + 31u, 4);
      const double fields = fbm(en.x() / 3100.0 - 70.0, en.y() / 3100.0, p_.seed + 53u, 3);
      const double rock_line = elev + 320.0 + 120.0 * fbm(en.x() / 900.0, en.y() / 900.0, p_.seed + 77u, 2);
      LandCover& c = cover_[k];
      if (h_[k] <= water_level_m_) {
        h_[k] = water_level_m_;
        c = LandCover::Water;
      } else if (blend[k] > 0.9) {
        c = LandCover::Airfield;
      } else if (slope > 0.3 || h_[k] > rock_line) {
        c = LandCover::Rock;
      } else if (forest > 0.56 - 0.25 * smoothstep(0.12, 0.4, slope) && blend[k] < 0.3) {
        c = LandCover::Forest;
      } else if (fields > 0.42 && slope < 0.12) {
        c = LandCover::Field;
      }
    }
  cell_surface_.assign(static_cast<std::size_t>(n_ - 1) * (n_ - 1), Surface::Grass);
  for (int j = 0; j + 1 < n_; ++j)
    for (int i = 0; i + 1 < n_; ++i) {
      const LandCover a = cover_[index(i, j)], b = cover_[index(i + 1, j)];
      const LandCover c = cover_[index(i + 1, j + 1)], d = cover_[index(i, j + 1)];
      Surface& s = cell_surface_[static_cast<std::size_t>(j) * (n_ - 1) + i];
      if (a == LandCover::Water && b == LandCover::Water && c == LandCover::Water && d == LandCover::Water)
        s = Surface::Water;
      else if (a == LandCover::Rock || c == LandCover::Rock)
        s = Surface::Dirt;
    }
}

}  // namespace fdm
