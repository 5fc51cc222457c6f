#pragma once
// The rotor's coordinate systems (spec 2.5.4): body -> rotor (shaft tilt, 2.101-2.103) -> control
// (swashplate, 2.104-2.106) -> control-wind (2.107-2.108), and the tip-path plane (disc axes).
// Each matrix turns a vector's components in the first frame into those in the next.
#include <Eigen/Core>

#include "fdm/blade_element.h"

namespace fdm::rotor {

/// T(epsilon) of (2.103): the shaft tilted forward by epsilon (its top ahead of its foot).
Eigen::Matrix3d rotor_from_body(double shaft_tilt_rad);
/// (2.105)/(2.106): the swashplate tilted back by `back_rad` and to the right by `right_rad`
/// (seen from the pilot's seat). Both directions of rotation give this same matrix once the
/// spec's theta_1c is written as the lateral tilt: theta_1c = -right for the counter-clockwise
/// rotor and +right for the clockwise one (a cos-psi pitch change tilts the disc towards psi = 90
/// deg, the right side of one and the left side of the other).
Eigen::Matrix3d control_from_rotor(double back_rad, double right_rad);
/// control_from_rotor(back, right) * rotor_from_body, for a rotor_from_body of rotor_from_body()'s
/// form (a turn about y), written out: the products by the two matrices' zeros and ones are left
/// out and no other term is, so each entry is the product's to the bit (the terms dropped are
/// zeros, which change no sum; test RotorFrames.TheWrittenOutFramesAreEigensProducts). This is the
/// swashplate's frame from body axes, once per evaluation (two 3x3 products fewer).
Eigen::Matrix3d control_from_body(double back_rad, double right_rad, const Eigen::Matrix3d& rotor_from_body);
/// The swashplate tilts' sines and cosines, which control_from_body needs: they depend on the
/// controls alone, so a step may work them out once (RotorSystem keeps them for the step).
struct TiltTrig {
  double cos_back = 1.0, sin_back = 0.0, cos_right = 1.0, sin_right = 0.0;
};
TiltTrig tilt_trig(double back_rad, double right_rad);
/// control_from_body(back, right, rotor_from_body) from tilt_trig(back, right), the same to the bit.
Eigen::Matrix3d control_from_body(const TiltTrig& tilts, const Eigen::Matrix3d& rotor_from_body);
/// T(beta) of (2.46) about z by the wind azimuth: x into the relative wind.
Eigen::Matrix3d wind_from_control(double wind_azimuth_rad);
/// The same for the hub velocity in control axes (its azimuth; 0 when it has no horizontal part).
Eigen::Matrix3d wind_from_control(const Eigen::Vector3d& v_control);
/// wind_from_control(v_control) * control_from_body, written out as control_from_body() is (the
/// products by the turn's zeros and one left out): the control-wind frame from body axes.
Eigen::Matrix3d wind_from_body(const Eigen::Vector3d& v_control, const Eigen::Matrix3d& control_from_body);
/// The tip-path plane's normal (up, unit) in control-wind axes (the z axis of the disc axes,
/// reversed): beta_1c < 0 tilts it back; the blade at psi = 90 deg flapping up (beta_1s > 0) tilts
/// it away from that side (left for the counter-clockwise rotor, right for the clockwise one).
Eigen::Vector3d disc_normal_up(const Flapping& f, Rotation r);

}  // namespace fdm::rotor
