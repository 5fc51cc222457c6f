#include "fdm/trim.h"

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "fdm/units.h"

namespace fdm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The unknowns of every trim, in physical units; the components' continuous states follow them.
enum Unknown { kAlpha, kBeta, kPitchAttitude, kRollAttitude, kPitch, kRoll, kYaw, kThrottle, kSpeed, kFixedUnknowns };

struct UnknownInfo {
  double lower, upper;  // bounds
  double scale;         // typical size: the solver works in unknown / scale
  const char* name;
};
constexpr std::array<UnknownInfo, kFixedUnknowns> kUnknowns{{
    {-20 * kDeg, 30 * kDeg, 0.1, "alpha"},
    {-30 * kDeg, 30 * kDeg, 0.1, "sideslip"},
    {-85 * kDeg, 85 * kDeg, 0.1, "pitch attitude"},
    {-80 * kDeg, 80 * kDeg, 0.1, "roll attitude"},
    {-1.0, 1.0, 1.0, "elevator (pitch control)"},
    {-1.0, 1.0, 1.0, "ailerons (roll control)"},
    {-1.0, 1.0, 1.0, "rudder (yaw control)"},
    {0.0, 1.0, 1.0, "throttle"},
    {1.0, 400.0, 10.0, "airspeed"},
}};
constexpr double kComponentScale = 100.0;  // shaft speeds [rad/s]

// Residuals are accelerations [m/s^2, rad/s^2] and the climb error [m/s]; a component's state
// derivative (a shaft's angular acceleration, rad/s^2) counts 1/100 as much: 1 rad/s^2 of shaft
// is 0.1 rpm/s.
constexpr double kComponentResidualWeight = 0.1;
constexpr double kTolerance = 1e-7;  // largest residual at convergence
constexpr int kMaxIterations = 200;

// Body rates of a steady turn: (2.27) inverted with phi_dot = theta_dot = 0, psi_dot = R, plus
// the Earth's rotation (the state's rates are relative to inertial space). The transport rate
// of the local frame over the curved Earth (V / R_earth, about 1e-5 rad/s) is neglected.
Eigen::Vector3d steady_turn_rates(const Environment& env, const TrimTarget& t, const EulerAngles& e) {
  const double r = t.turn_rate_rps;
  const Eigen::Vector3d turn(-r * std::sin(e.pitch_rad), r * std::sin(e.roll_rad) * std::cos(e.pitch_rad),
                             r * std::cos(e.roll_rad) * std::cos(e.pitch_rad));
  const Eigen::Matrix3d T_ned_from_ecef = Ellipsoid::dcm_ned_from_ecef(t.position.latitude_rad, t.position.longitude_rad);
  return turn + dcm_body_from_reference(e) * T_ned_from_ecef * env.earth.omega_ecef_rps();
}

// The unknowns of a trim problem: a physical vector (the guess, and the given values), the ones
// solved for (indices into it), and their bounds and scales; the solver works in unknown / scale.
// The fixed unknowns come first, the components' continuous states after them.
class Unknowns {
 public:
  explicit Unknowns(std::span<const UnknownInfo> fixed) : fixed_(fixed) {}

  int size() const { return static_cast<int>(active_.size()); }
  Eigen::VectorXd guess() const {
    Eigen::VectorXd x(size());
    for (int k = 0; k < size(); ++k) x[k] = physical_[active_[k]] / scale(active_[k]);
    return x;
  }
  /// The physical unknowns of a scaled solver vector (the given ones as the target says).
  Eigen::VectorXd physical(const Eigen::VectorXd& x) const {
    Eigen::VectorXd p = physical_;
    for (int k = 0; k < size(); ++k) p[active_[k]] = x[k] * scale(active_[k]);
    return p;
  }
  void clamp(Eigen::VectorXd& x) const {
    for (int k = 0; k < size(); ++k) {
      const int i = active_[k];
      if (i < fixed_count()) x[k] = std::clamp(x[k], info(i).lower / scale(i), info(i).upper / scale(i));
    }
  }
  /// The unknowns that sit at one of their bounds.
  std::string at_bounds(const Eigen::VectorXd& x) const {
    std::string list;
    const Eigen::VectorXd p = physical(x);
    for (int i : active_) {
      if (i >= fixed_count()) continue;
      const UnknownInfo& u = info(i);
      const double margin = 1e-6 * scale(i);
      if (p[i] <= u.lower + margin || p[i] >= u.upper - margin) {
        std::ostringstream o;
        o << (list.empty() ? "" : ", ") << u.name << " at its " << (p[i] <= u.lower + margin ? "lower" : "upper")
          << " limit";
        list += o.str();
      }
    }
    return list;
  }

 protected:
  Eigen::VectorXd physical_;  // the guess, and the given values
  std::vector<int> active_;   // the unknowns solved for, as indices into the physical vector

 private:
  int fixed_count() const { return static_cast<int>(fixed_.size()); }
  const UnknownInfo& info(int i) const { return fixed_[static_cast<std::size_t>(i)]; }
  double scale(int i) const { return i < fixed_count() ? info(i).scale : kComponentScale; }
  std::span<const UnknownInfo> fixed_;
};

class TrimProblem : public Unknowns {
 public:
  /// `component_guess`: the components' continuous states start at this fraction of their
  /// in-flight values (a second start when the first ends in a local minimum).
  TrimProblem(const Vehicle& v, const Environment& env, const TrimTarget& t, double component_guess)
      : Unknowns(kUnknowns), vehicle_(v), env_(env), target_(t), start_(v.component_start(true)) {
    const int given = t.tas_mps.has_value() + t.climb_mps.has_value() + t.throttle.has_value();
    if (given != 2) throw std::invalid_argument("trim: give exactly two of airspeed, climb and throttle");
    physical_ = Eigen::VectorXd::Zero(kFixedUnknowns + start_.continuous.size());
    physical_[kAlpha] = 0.05;
    physical_[kPitchAttitude] = 0.05;
    physical_[kRollAttitude] = std::atan(t.tas_mps.value_or(50.0) * t.turn_rate_rps / 9.81);
    physical_[kThrottle] = t.throttle.value_or(0.6);
    physical_[kSpeed] = t.tas_mps.value_or(t.tas_guess_mps);
    physical_.tail(start_.continuous.size()) = component_guess * start_.continuous;
    for (int i = 0; i < kFixedUnknowns; ++i)
      if (!(i == kThrottle && t.throttle) && !(i == kSpeed && t.tas_mps)) active_.push_back(i);
    for (int i = 0; i < start_.continuous.size(); ++i) active_.push_back(kFixedUnknowns + i);
  }

  InitialConditions initial_conditions(const Eigen::VectorXd& p) const {
    InitialConditions ic;
    ic.position = target_.position;
    ic.airspeed_mps = p[kSpeed];
    ic.airspeed_angles = {p[kAlpha], p[kBeta]};
    ic.attitude = {p[kRollAttitude], p[kPitchAttitude], target_.heading_rad};
    ic.omega_body_rps = steady_turn_rates(env_, target_, ic.attitude);
    ic.in_flight = true;
    ic.component_states = ComponentStates(p.tail(start_.continuous.size()));
    return ic;
  }

  Controls controls(const Eigen::VectorXd& p) const {
    Controls c = target_.controls;
    c.pitch = p[kPitch];
    c.roll = p[kRoll];
    c.yaw = p[kYaw];
    c.throttle = p[kThrottle];
    return c;
  }

  /// The equations' residuals at a scaled solver vector.
  Eigen::VectorXd residual(const Eigen::VectorXd& x) const {
    const Eigen::VectorXd p = physical(x);
    const InitialConditions ic = initial_conditions(p);
    RigidBodyState s = initial_state(ic, env_);
    s.components = ic.component_states;
    const Controls c = controls(p);
    const RigidBodyDerivative d = vehicle_derivative(vehicle_, env_, s, c, start_.discrete);

    Eigen::VectorXd r(size());
    r.head<3>() = d.vel_body_dot;
    r.segment<3>(3) = d.omega_body_dot;
    const FlightConditions fc = flight_conditions(s, env_, vehicle_.surface_positions(c, start_.discrete));
    ComponentStates unused_dot;
    r[6] = vehicle_.forces(fc, s.components, start_.discrete, unused_dot).force_body_N.y() / vehicle_.mass().mass_kg;
    int k = 7;
    if (target_.climb_mps) r[k++] = -fc.vel_ned_mps.z() - *target_.climb_mps;
    r.tail(d.components_dot.size()) = kComponentResidualWeight * d.components_dot;
    return r;
  }

  std::string equation_name(int k) const {
    static constexpr std::array<const char*, 7> kNames{"u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot",
                                                       "lateral specific force (ball)"};
    if (k < 7) return kNames[static_cast<std::size_t>(k)];
    if (target_.climb_mps && k == 7) return "rate of climb";
    return "component state derivative " + std::to_string(k - size() + start_.continuous.size());
  }

 private:
  const Vehicle& vehicle_;
  const Environment& env_;
  TrimTarget target_;
  Vehicle::ComponentStart start_;
};

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }

// Central differences: the coefficient tables are piecewise linear, and a one-sided difference
// across a breakpoint would see only one side's slope.
template <class Problem>
Eigen::MatrixXd jacobian(const Problem& p, const Eigen::VectorXd& x) {
  constexpr double h = 1e-6;
  Eigen::MatrixXd J(p.size(), p.size());
  for (int k = 0; k < p.size(); ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    J.col(k) = (p.residual(xp) - p.residual(xm)) / (2.0 * h);
  }
  return J;
}

struct Solution {
  Eigen::VectorXd x, r;
  int iterations = 0;
};

// Levenberg-Marquardt with Marquardt's diagonal scaling and projection onto the bounds
// (Nocedal & Wright, Numerical Optimization, sec. 10.3).
template <class Problem>
Solution levenberg_marquardt(const Problem& p) {
  Solution s{p.guess(), {}, 0};
  s.r = p.residual(s.x);
  double lambda = 1e-3;
  for (; s.iterations < kMaxIterations; ++s.iterations) {
    if (finite(s.r) && s.r.cwiseAbs().maxCoeff() < kTolerance) break;
    const Eigen::MatrixXd J = jacobian(p, s.x);
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * s.r;
    const Eigen::VectorXd diag = A.diagonal().cwiseMax(1e-9);
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::MatrixXd M = A;
      M.diagonal() += lambda * diag;
      Eigen::VectorXd x_new = s.x - M.ldlt().solve(g);
      p.clamp(x_new);
      const Eigen::VectorXd r_new = p.residual(x_new);
      if (finite(r_new) && r_new.squaredNorm() < s.r.squaredNorm()) {
        s.x = x_new;
        s.r = r_new;
        lambda = std::max(lambda / 5.0, 1e-12);
        improved = true;
        break;
      }
      lambda *= 4.0;
    }
    if (!improved) break;  // no step reduces the residual: a minimum that is not a solution
  }
  return s;
}


// ---- rotorcraft ------------------------------------------------------------------------------

enum RotorUnknown { kRPitchAttitude, kRRollAttitude, kRCollective, kRLongitudinal, kRLateral, kRPedal, kRClimb, kRFixed };
constexpr std::array<UnknownInfo, kRFixed> kRotorUnknowns{{
    {-45 * kDeg, 45 * kDeg, 0.1, "pitch attitude"},
    {-60 * kDeg, 60 * kDeg, 0.1, "roll attitude"},
    {0.0, 1.0, 1.0, "collective"},
    {-1.0, 1.0, 1.0, "longitudinal cyclic"},
    {-1.0, 1.0, 1.0, "lateral cyclic"},
    {-1.0, 1.0, 1.0, "pedals"},
    {-40.0, 40.0, 10.0, "rate of climb"},
}};

class RotorcraftTrimProblem : public Unknowns {
 public:
  /// `collective_guess`: where the collective starts (restarts from another one when a start ends
  /// in a local minimum, e.g. with the governor's throttle at a stop).
  RotorcraftTrimProblem(const Vehicle& v, const Environment& env, const TrimTarget& t, double collective_guess)
      : Unknowns(kRotorUnknowns), vehicle_(v), env_(env), target_(t), start_(v.component_start(true)) {
    if (!t.tas_mps) throw std::invalid_argument("trim: a rotorcraft needs the airspeed (0 for a hover)");
    if (t.climb_mps.has_value() == t.throttle.has_value())
      throw std::invalid_argument("trim: give the airspeed and one of climb and throttle");
    const auto n = start_.continuous.size();
    physical_ = Eigen::VectorXd::Zero(kRFixed + n);
    physical_[kRCollective] = t.throttle ? t.controls.collective : collective_guess;
    physical_[kRRollAttitude] = std::atan(*t.tas_mps * t.turn_rate_rps / 9.81);
    physical_[kRClimb] = t.climb_mps.value_or(-std::min(8.0, 0.5 * *t.tas_mps));
    physical_.tail(n) = start_.continuous;
    for (int i = 0; i < kRFixed; ++i)
      if (!(i == kRCollective && t.throttle) && !(i == kRClimb && t.climb_mps)) active_.push_back(i);
    for (int i = 0; i < n; ++i) active_.push_back(kRFixed + i);
  }

  InitialConditions initial_conditions(const Eigen::VectorXd& p) const {
    InitialConditions ic;
    ic.position = target_.position;
    ic.attitude = {p[kRRollAttitude], p[kRPitchAttitude], target_.heading_rad};
    // The air-relative velocity: its climb part, the rest horizontal along heading + track.
    const double tas = *target_.tas_mps;
    const double climb = std::clamp(p[kRClimb], -tas, tas);
    const double horizontal = std::sqrt(std::max(tas * tas - climb * climb, 0.0));
    const double course = target_.heading_rad + target_.track_rad;
    const Eigen::Vector3d v_ned(horizontal * std::cos(course), horizontal * std::sin(course), -climb);
    const Eigen::Vector3d v_body = dcm_body_from_reference(ic.attitude) * v_ned;
    ic.airspeed_mps = tas;
    ic.airspeed_angles = tas > 0.0 ? aero_angles(v_body) : AeroAngles{};
    ic.omega_body_rps = steady_turn_rates(env_, target_, ic.attitude);
    ic.in_flight = true;
    ic.component_states = ComponentStates(p.tail(start_.continuous.size()));
    return ic;
  }

  Controls controls(const Eigen::VectorXd& p) const {
    Controls c = target_.controls;
    c.collective = p[kRCollective];
    c.pitch = p[kRLongitudinal];
    c.roll = p[kRLateral];
    c.yaw = p[kRPedal];
    c.throttle = target_.throttle.value_or(1.0);  // the grip open: the governor holds the rotor speed
    return c;
  }

  Eigen::VectorXd residual(const Eigen::VectorXd& x) const {
    const Eigen::VectorXd p = physical(x);
    const InitialConditions ic = initial_conditions(p);
    RigidBodyState s = initial_state(ic, env_);
    s.components = ic.component_states;
    const RigidBodyDerivative d = vehicle_derivative(vehicle_, env_, s, controls(p), start_.discrete);
    Eigen::VectorXd r(size());
    r.head<3>() = d.vel_body_dot;
    r.segment<3>(3) = d.omega_body_dot;
    r.tail(d.components_dot.size()) = kComponentResidualWeight * d.components_dot;
    return r;
  }

  std::string equation_name(int k) const {
    static constexpr std::array<const char*, 6> kNames{"u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot"};
    if (k < 6) return kNames[static_cast<std::size_t>(k)];
    return "component state derivative " + std::to_string(k - 6);
  }

 private:
  const Vehicle& vehicle_;
  const Environment& env_;
  TrimTarget target_;
  Vehicle::ComponentStart start_;
};

// What the result reports once the solver has ended, for either kind of problem.
template <class Problem>
TrimResult result_of(const Problem& problem, const Solution& s, const Vehicle& vehicle, const Environment& env) {
  const Eigen::VectorXd p = problem.physical(s.x);
  TrimResult result;
  result.initial = problem.initial_conditions(p);
  result.controls = problem.controls(p);
  result.iterations = s.iterations;
  result.tas_mps = result.initial.airspeed_mps.value_or(0.0);
  result.angles = result.initial.airspeed_angles;
  result.attitude = result.initial.attitude;
  RigidBodyState state = initial_state(result.initial, env);
  const Controls surfaces = vehicle.flight_controls().commanded(result.controls);  // at rest: at their commands
  const FlightConditions fc = flight_conditions(state, env, surfaces);
  result.deflections = vehicle.surface_deflections(surfaces);
  result.climb_mps = -fc.vel_ned_mps.z();
  result.readings = vehicle.read(fc, result.initial.component_states, vehicle.component_start(true).discrete);
  result.max_residual = finite(s.r) ? s.r.cwiseAbs().maxCoeff() : INFINITY;
  result.converged = result.max_residual < kTolerance;
  if (!result.converged) {
    Eigen::Index worst = 0;
    if (finite(s.r)) s.r.cwiseAbs().maxCoeff(&worst);
    std::ostringstream o;
    o << "no steady flight found: " << problem.equation_name(static_cast<int>(worst)) << " stays at "
      << (finite(s.r) ? s.r[worst] : NAN);
    const std::string bounds = problem.at_bounds(s.x);
    o << (bounds.empty() ? "" : " with " + bounds);
    o << " (alpha " << result.angles.alpha_rad / kDeg << " deg, airspeed " << result.tas_mps << " m/s)";
    result.failure = o.str();
  }
  return result;
}

}  // namespace

bool is_rotorcraft(const Vehicle& v, const Environment& env) {
  const Vehicle::ComponentStart start = v.component_start(true);
  InitialConditions ic;
  ic.in_flight = true;
  const FlightConditions fc = flight_conditions(initial_state(ic, env), env);
  return v.read(fc, start.continuous, start.discrete).rotor_rpm > 0.0;
}

TrimResult trim(const Vehicle& vehicle, const Environment& env, const TrimTarget& target) {
  if (is_rotorcraft(vehicle, env)) {
    constexpr std::array<double, 4> kCollectiveGuesses{0.5, 0.35, 0.65, 0.2};
    std::optional<RotorcraftTrimProblem> best;
    Solution s;
    for (double guess : kCollectiveGuesses) {
      RotorcraftTrimProblem candidate(vehicle, env, target, guess);
      Solution c = levenberg_marquardt(candidate);
      if (!best || (finite(c.r) && (!finite(s.r) || c.r.squaredNorm() < s.r.squaredNorm()))) {
        best.emplace(candidate);
        s = std::move(c);
      }
      if (finite(s.r) && s.r.cwiseAbs().maxCoeff() < kTolerance) break;
    }
    return result_of(*best, s, vehicle, env);
  }
  // The propeller's tables are not monotonic beyond J = 1.2 (windmilling): the shaft's torque
  // balance can fold, and a start at cruise rpm may end at the fold. Then start again lower.
  constexpr std::array<double, 3> kComponentGuesses{1.0, 0.5, 0.3};
  std::optional<TrimProblem> problem;
  Solution s;
  for (double guess : kComponentGuesses) {
    TrimProblem candidate(vehicle, env, target, guess);
    Solution c = levenberg_marquardt(candidate);
    const bool better = !problem || (finite(c.r) && (!finite(s.r) || c.r.squaredNorm() < s.r.squaredNorm()));
    if (better) {
      problem.emplace(std::move(candidate));
      s = std::move(c);
    }
    if (finite(s.r) && s.r.cwiseAbs().maxCoeff() < kTolerance) break;
  }
  return result_of(*problem, s, vehicle, env);
}

}  // namespace fdm
