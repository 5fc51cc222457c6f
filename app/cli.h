#pragma once
// The command-line interface of flightsim: run, demo, atmosphere, geodetic, ecef.
// Exit codes: 0 success, 1 failure while running (a bad file, say), 2 bad arguments.
#include <ostream>

namespace flightsim {

int run_cli(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace flightsim
