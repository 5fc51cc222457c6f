#pragma once
// Internal: the vehicle-file sections of the component models (docs/file-formats.md): half-wings,
// stabilizers and the fuselage inside <aerodynamics>, the legs of <landing_gear> and the
// engine-propeller units of <propulsion>. Each reader returns a valid component or throws
// FileError naming the file, line and element (a constructor's std::invalid_argument included).
#include <memory>
#include <vector>

#include "fdm/force_model.h"
#include "fdm/loading.h"
#include "fdm/piston_engine.h"
#include "fdm/table.h"
#include "fdm/units.h"
#include "xml_document.h"

namespace fdm {

std::unique_ptr<ForceModel> read_half_wing(const XmlDocument& doc, const XmlElement& e);
std::unique_ptr<ForceModel> read_horizontal_stabilizer(const XmlDocument& doc, const XmlElement& e);
std::unique_ptr<ForceModel> read_vertical_stabilizer(const XmlDocument& doc, const XmlElement& e);
std::unique_ptr<ForceModel> read_fuselage(const XmlDocument& doc, const XmlElement& e);
/// One <leg> of <landing_gear>.
std::unique_ptr<ForceModel> read_landing_gear_leg(const XmlDocument& doc, const XmlElement& e);
/// One <engine_propeller> of <propulsion>.
std::unique_ptr<ForceModel> read_engine_propeller(const XmlDocument& doc, const XmlElement& e);

/// The <rotors> of a helicopter (rotor_readers.cpp): main and tail rotors and their drive.
std::unique_ptr<ForceModel> read_rotor_system(const XmlDocument& doc, const XmlElement& e);

/// <station> and <load_limits> of <mass_properties> (loading_reader.cpp).
Station read_station(const XmlDocument& doc, const XmlElement& e);
LoadLimits read_load_limits(const XmlDocument& doc, const XmlElement& e);

/// Shared by the readers of the components (the checks of component_readers.cpp).
namespace readers {
double positive(const XmlDocument& doc, const XmlElement& parent, const char* name, Quantity q);
double non_negative(const XmlDocument& doc, const XmlElement& parent, const char* name, Quantity q);
bool boolean(const XmlDocument& doc, const XmlElement& e);
PistonEngine piston_engine(const XmlDocument& doc, const XmlElement& e);
/// A <table x="x_name" x_unit=".."> of rows "x y": x of quantity x_quantity, y dimensionless.
Table1D table(const XmlDocument& doc, const XmlElement& t, const char* x_name, Quantity x_quantity);
}  // namespace readers

/// The whole <landing_gear> and <propulsion> sections (names unique, at least one of each).
void read_landing_gear(const XmlDocument& doc, const XmlElement& e, std::vector<std::unique_ptr<ForceModel>>& models);
void read_propulsion(const XmlDocument& doc, const XmlElement& e, std::vector<std::unique_ptr<ForceModel>>& models);

}  // namespace fdm
