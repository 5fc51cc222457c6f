// The rotor's evaluation written for speed gives the numbers of its textbook form to the bit: the
// swashplate and control-wind frames written out against Eigen's products of the spec's matrices
// (2.103)-(2.108).
// Equality is exact (==, which takes -0 and +0 as equal: a zero's sign changes no sum that has a
// non-zero term). Random inputs over and beyond the controls' travel, with zeros and exact edges.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "fdm/rotor_frames.h"

namespace fdm::rotor {
namespace {

// Angles in -0.6..0.6 rad (beyond the R44's 14 deg of cyclic and any shaft tilt), a tenth exactly 0.
std::vector<double> angles(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<double> a;
  for (int i = 0; i < n; ++i) a.push_back(i % 10 == 0 ? 0.0 : u(rng));
  return a;
}

void expect_same(const Eigen::Matrix3d& written_out, const Eigen::Matrix3d& product) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(written_out(i, j), product(i, j)) << "entry " << i << ", " << j;
}

TEST(RotorFrames, TheWrittenOutFramesAreEigensProducts) {
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> speed(-80.0, 80.0);
  const std::vector<double> back = angles(rng, 400), right = angles(rng, 400), tilt = angles(rng, 400);
  for (std::size_t i = 0; i < back.size(); ++i) {
    const Eigen::Matrix3d r = rotor_from_body(tilt[i]);
    const Eigen::Matrix3d m = control_from_rotor(back[i], right[i]) * r;
    expect_same(control_from_body(back[i], right[i], r), m);
    // A hub velocity with an edgewise part, and one straight along the shaft (azimuth 0).
    const Eigen::Vector3d v(speed(rng), speed(rng), speed(rng)), axial(0.0, 0.0, speed(rng));
    expect_same(wind_from_body(v, m), wind_from_control(v) * m);
    expect_same(wind_from_body(axial, m), wind_from_control(axial) * m);
  }
}

}  // namespace
}  // namespace fdm::rotor
