#pragma once
// Internal: the <flight_controls> section of a vehicle file (docs/file-formats.md).
#include "fdm/flight_controls.h"
#include "xml_document.h"

namespace fdm {

/// Throws FileError naming the file, line and element for an unknown input, a channel given
/// twice, a gearing outside the surface's travel or a travel time that is not positive.
FlightControls read_flight_controls(const XmlDocument& doc, const XmlElement& e);

}  // namespace fdm
