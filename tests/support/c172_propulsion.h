#pragma once
// The Cessna 172P's engine and propeller from ../shared/refdata (JSBSim IO-320 and prop_75in2f),
// for the tests: the vehicle-file format will bring them into the library.
#include <cmath>
#include <numbers>

#include "fdm/piston_engine.h"
#include "fdm/propeller.h"

namespace flightsim::test {

inline double rad_s(double rpm) { return rpm * 2.0 * std::numbers::pi / 60.0; }

/// refdata/c172/jsbsim_c172p/engine_eng_io320.csv in SI; the starter takes JSBSim's defaults when
/// the file gives none ("just a wag", FGPiston.cpp): 0.4 maxhp lbf ft, twice the idle rpm.
fdm::PistonEngineParameters io320_parameters();

/// refdata/propeller/prop_75in2f_*: C_T(J), C_P(J), and the tip-Mach factors if `tip_mach`.
fdm::FixedPitchPropeller prop_75in2f(bool tip_mach = true);

/// Bisection for the root of f on [lo, hi], f(lo) and f(hi) of opposite signs (100 halvings).
template <class F>
double bisect(F f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0.0) == (flo < 0.0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace flightsim::test
