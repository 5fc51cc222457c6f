#pragma once
// The flight-control system: what lies between the cockpit and the control surfaces. The spec's
// components (2.5) read the surfaces' positions from Controls as fractions of their travel; the
// pilot's inputs reach them through this. Per channel (pitch -> elevator, roll -> ailerons,
// yaw -> rudder and nose-wheel steering, flaps, pitch trim):
//  - a gearing table from the pilot's normalized input to the surface's position, a fraction of
//    the surface's travel in the input's sense (1: the surface's max_deflection, -1: its
//    max_negative_deflection); without one the position is the input;
//  - an actuator that drives the surface toward that position at a constant rate, given as the
//    time for the full travel (an electric flap motor runs at one speed); without one the surface
//    follows at once (the 172's cable-driven elevator, ailerons and rudder).
// The actuators' positions are discrete states of the simulation: they advance once per step,
// before RK4, and a moment (fdm/rt/moment.h) carries them, so a restored flight goes on bit for
// bit. Until the first step has driven them they sit at their commands: a trim, and a flight's
// first step, see the surfaces where the controls put them.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "fdm/controls.h"
#include "fdm/table.h"

namespace fdm {

enum class ControlAxis { Pitch, Roll, Yaw, Flaps, PitchTrim };
/// The name of an axis in the vehicle file (`<channel input="...">`).
const char* to_string(ControlAxis a);

struct SurfaceChannel {
  ControlAxis axis = ControlAxis::Pitch;
  std::optional<Table1D> gearing;       // input -> position; none: the identity
  std::optional<double> full_travel_s;  // actuator: seconds from one end of the travel to the other
};

class FlightControls {
 public:
  FlightControls() = default;  // no channels: every surface is where its input is
  /// Throws std::invalid_argument for an axis given twice or a travel time that is not positive.
  explicit FlightControls(std::vector<SurfaceChannel> channels);

  /// The positions the inputs command (the gearing alone): where the actuators come to rest.
  Controls commanded(const Controls& pilot) const;
  /// The surfaces as the components see them: each actuated one where its state says, the others
  /// at their command. States shorter than state_count() count as not yet driven. Pure.
  Controls positions(const Controls& pilot, std::span<const double> states) const;
  /// Once per step, before RK4: every actuator moves toward its command by at most dt_s over its
  /// full-travel time (a first drive puts it there).
  void advance(const Controls& pilot, std::span<double> states, double dt_s) const;

  /// The actuators' states: a flag "driven" and one position per actuated channel; none when no
  /// channel has an actuator. All zero at the start (not yet driven).
  std::size_t state_count() const { return actuated_ == 0 ? 0 : 1 + actuated_; }
  const std::vector<SurfaceChannel>& channels() const { return channels_; }

 private:
  std::vector<SurfaceChannel> channels_;
  std::size_t actuated_ = 0;
  double command(const SurfaceChannel& ch, const Controls& pilot) const;
};

}  // namespace fdm
