#pragma once
// The <events> of a scenario file (docs/file-formats.md), read into ScenarioEvents.
#include <vector>

#include "fdm/scenario_pilot.h"
#include "xml_document.h"

namespace fdm {

std::vector<ScenarioEvent> read_events(const XmlDocument& doc, const XmlElement& events);

}  // namespace fdm
