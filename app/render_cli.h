#pragma once
// `flightsim render ...`: runs the offscreen renderer, a program of its own (flightsim-render,
// gui/render): OSMesa must come first in a GL program's link order, and the flightsim command
// links no GL at all (../shared/docs/platform-notes.md).
#include <string_view>
#include <vector>

namespace flightsim {

/// Replaces this process by flightsim-render with the same arguments. Looks for it beside this
/// executable, then in the build tree's gui/render; returns 1 with a message naming the places
/// it looked if it is in neither (or the exec fails).
int cmd_render(int argc, char** argv);

}  // namespace flightsim
