#pragma once
// The input probe (docs/input.md): lists the joysticks and game controllers SDL sees, with their
// GUIDs and the mapping each gets, and with --watch prints the mapped controls live. A function,
// so that both the flightsim-input program and a `flightsim input ...` command can run it.
// argv[0] is the command's name; returns the exit status.

namespace flightsim::input {

int probe_main(int argc, char** argv);

}  // namespace flightsim::input
