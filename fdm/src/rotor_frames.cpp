#include "fdm/rotor_frames.h"

#include <cmath>

namespace fdm::rotor {

Eigen::Matrix3d rotor_from_body(double eps) {
  const double c = std::cos(eps), s = std::sin(eps);
  Eigen::Matrix3d t;
  t << c, 0, s, 0, 1, 0, -s, 0, c;
  return t;
}

Eigen::Matrix3d control_from_rotor(double back, double right) {
  const double cb = std::cos(back), sb = std::sin(back), cr = std::cos(right), sr = std::sin(right);
  Eigen::Matrix3d roll, pitch;
  roll << 1, 0, 0, 0, cr, sr, 0, -sr, cr;
  pitch << cb, 0, -sb, 0, 1, 0, sb, 0, cb;
  return roll * pitch;
}

TiltTrig tilt_trig(double back, double right) {
  return {std::cos(back), std::sin(back), std::cos(right), std::sin(right)};
}

Eigen::Matrix3d control_from_body(double back, double right, const Eigen::Matrix3d& r) {
  return control_from_body(tilt_trig(back, right), r);
}

Eigen::Matrix3d control_from_body(const TiltTrig& tilts, const Eigen::Matrix3d& r) {
  const double cb = tilts.cos_back, sb = tilts.sin_back, cr = tilts.cos_right, sr = tilts.sin_right;
  // control_from_rotor's rows: roll * pitch with its zeros and ones multiplied out.
  const double c[3][3] = {{cb, 0.0, -sb}, {sr * sb, cr, sr * cb}, {cr * sb, -sr, cr * cb}};
  Eigen::Matrix3d t;
  for (int i = 0; i < 3; ++i) {
    t(i, 0) = c[i][0] * r(0, 0) + c[i][2] * r(2, 0);  // rotor_from_body's column (cos, 0, -sin)
    t(i, 1) = c[i][1];                                // (0, 1, 0)
    t(i, 2) = c[i][0] * r(0, 2) + c[i][2] * r(2, 2);  // (sin, 0, cos)
  }
  return t;
}

namespace {
Eigen::Matrix3d about_z(double c, double s) {
  Eigen::Matrix3d t;
  t << c, s, 0, -s, c, 0, 0, 0, 1;
  return t;
}
// The edgewise speed |(v_x, v_y)| of an air velocity: components of at most hundreds of m/s,
// whose squares neither overflow nor (above 1e-154 m/s, where the direction means nothing)
// underflow, so the plain root rather than hypot, which guards against both at several times the cost.
double edgewise_speed_mps(const Eigen::Vector3d& v) { return std::sqrt(v.x() * v.x() + v.y() * v.y()); }
}  // namespace

Eigen::Matrix3d wind_from_control(double az) { return about_z(std::cos(az), std::sin(az)); }

Eigen::Matrix3d wind_from_control(const Eigen::Vector3d& v) {
  const double h = edgewise_speed_mps(v);
  return h > 0.0 ? about_z(v.x() / h, v.y() / h) : about_z(1.0, 0.0);
}

Eigen::Matrix3d wind_from_body(const Eigen::Vector3d& v, const Eigen::Matrix3d& m) {
  const double h = edgewise_speed_mps(v);
  const double c = h > 0.0 ? v.x() / h : 1.0, s = h > 0.0 ? v.y() / h : 0.0;
  Eigen::Matrix3d t;
  for (int j = 0; j < 3; ++j) {  // about_z(c, s) * m: rows (c, s, 0), (-s, c, 0), (0, 0, 1)
    t(0, j) = c * m(0, j) + s * m(1, j);
    t(1, j) = -s * m(0, j) + c * m(1, j);
    t(2, j) = m(2, j);
  }
  return t;
}

Eigen::Vector3d disc_normal_up(const Flapping& f, Rotation r) {
  // The tip path z(x, y) (down positive) through the blade tips: at psi the tip is at
  // (-cos psi, +-sin psi) R and z = -beta(psi) R, so dz/dx = beta_1c and dz/dy = -+beta_1s.
  const double side = r == Rotation::CounterClockwise ? 1.0 : -1.0;
  return Eigen::Vector3d(f.beta_1c, -side * f.beta_1s, -1.0).normalized();
}

}  // namespace fdm::rotor
