#pragma once
// Commands to the FDM thread, applied in order at step boundaries.
#include <memory>

#include "fdm/rt/moment.h"
#include "fdm/rt/snapshot.h"
#include "fdm/simulation.h"
#include "fdm/vehicle.h"

namespace fdm::rt {

struct Command {
  enum class Kind {
    Pause,
    Resume,
    Reset,               // back to the initial conditions, time zero
    Reposition,          // new initial conditions (`initial`)
    SetTimeAcceleration, // `value`: 0.25 to 16
    SetFreezes,          // `freezes`
    ChangeVehicle,       // `vehicle`, in the current state
    Shutdown,
    Restore,             // put the simulation at `moment` (take control from a replay)
    RecordMoment,        // hand the current moment to the record stream (a recorder joins)
  };
  Kind kind = Kind::Pause;
  double value = 1.0;
  Freezes freezes;
  InitialConditions initial;
  std::shared_ptr<const Vehicle> vehicle;
  Moment moment;

  static Command of(Kind k) {
    Command c;
    c.kind = k;
    return c;
  }
  static Command pause() { return of(Kind::Pause); }
  static Command resume() { return of(Kind::Resume); }
  static Command reset() { return of(Kind::Reset); }
  static Command shutdown() { return of(Kind::Shutdown); }
  static Command reposition(const InitialConditions& ic) {
    Command c = of(Kind::Reposition);
    c.initial = ic;
    return c;
  }
  static Command time_acceleration(double factor) {
    Command c = of(Kind::SetTimeAcceleration);
    c.value = factor;
    return c;
  }
  static Command set_freezes(const Freezes& f) {
    Command c = of(Kind::SetFreezes);
    c.freezes = f;
    return c;
  }
  /// Flying on from `m` (fdm::record::moment_at gives the moment of a recorded frame): the same
  /// inputs then give the recorded flight bit for bit. Rejected if it does not fit the vehicle.
  static Command restore(const Moment& m) {
    Command c = of(Kind::Restore);
    c.moment = m;
    return c;
  }
  static Command record_moment() { return of(Kind::RecordMoment); }
  static Command change_vehicle(std::shared_ptr<const Vehicle> v) {
    Command c = of(Kind::ChangeVehicle);
    c.vehicle = std::move(v);
    return c;
  }
};

}  // namespace fdm::rt
