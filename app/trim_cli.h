#pragma once
// `flightsim trim`: steady flight of an aircraft, printed as key=value lines.
#include <ostream>
#include <string_view>
#include <vector>

namespace flightsim {

/// Exit codes: 0 converged, 1 no steady flight; throws UsageError for bad arguments.
int cmd_trim(const std::vector<std::string_view>& args, std::ostream& out);

}  // namespace flightsim
