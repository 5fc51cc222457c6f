#include "fdm/earth_model.h"

#include <array>
#include <cmath>
#include <utility>

namespace fdm {
namespace {
constexpr std::array<std::pair<EarthKind, const char*>, 4> kNames{{
    {EarthKind::Wgs84Rotating, "wgs84_rotating"},
    {EarthKind::Wgs84NonRotating, "wgs84_nonrotating"},
    {EarthKind::RoundRotating, "round_rotating"},
    {EarthKind::RoundNonRotating, "round_nonrotating"},
}};
}  // namespace

std::optional<EarthKind> parse_earth_kind(std::string_view name) {
  for (const auto& [kind, text] : kNames)
    if (name == text) return kind;
  return std::nullopt;
}

const char* earth_kind_name(EarthKind kind) {
  for (const auto& [k, text] : kNames)
    if (k == kind) return text;
  return "?";
}

EarthModel EarthModel::make(EarthKind kind) {
  EarthModel m;
  const bool round = kind == EarthKind::RoundRotating || kind == EarthKind::RoundNonRotating;
  const bool rotating = kind == EarthKind::Wgs84Rotating || kind == EarthKind::RoundRotating;
  if (round) {
    m.ellipsoid = Ellipsoid(m.ellipsoid.equatorial_radius_m(), 0.0);
    m.j2 = 0.0;
  }
  if (!rotating) m.rotation_rate_rps = 0.0;
  return m;
}

Eigen::Vector3d EarthModel::gravitation_ecef(const Eigen::Vector3d& r) const {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  const double a = ellipsoid.equatorial_radius_m();
  const double k = 1.5 * j2 * a * a / r2;     // 3/2 J2 (a/r)^2
  const double z2_r2 = r.z() * r.z() / r2;    // sin^2 of the geocentric latitude
  const double g0 = -gm_m3ps2 / (r2 * rn);
  return {g0 * r.x() * (1.0 + k * (1.0 - 5.0 * z2_r2)),
          g0 * r.y() * (1.0 + k * (1.0 - 5.0 * z2_r2)),
          g0 * r.z() * (1.0 + k * (3.0 - 5.0 * z2_r2))};
}

}  // namespace fdm
