#pragma once
// The elevation-file decoder of the programs that draw the world: any image OSG can read as
// 16-bit grey (its png plugin: GL_LUMINANCE, GL_UNSIGNED_SHORT), for the scenario's
// <terrain><elevation file=".."> (fdm/elevation_grid.h; the FDM reads .r16 itself).
#include <filesystem>

#include "fdm/elevation_grid.h"
#include "fdm/scenario.h"

namespace flightsim::scene {

/// The image's samples, bottom (south) row first; throws fdm::FileError naming the file when OSG
/// cannot read it or it is not 16-bit grey.
fdm::ElevationImage read_elevation_image(const std::filesystem::path& file);

/// Scenario-loading options with this decoder.
fdm::ScenarioOptions scenario_options_with_images();

}  // namespace flightsim::scene
