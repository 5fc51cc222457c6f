// flightsim-input: the input probe as a program of its own (see flightsim/input/probe.h).
#include "flightsim/input/probe.h"

int main(int argc, char** argv) { return flightsim::input::probe_main(argc, argv); }
