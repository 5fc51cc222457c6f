#pragma once
// The user's saved mappings, one per device model (GUID), in an XML file (docs/input.md):
//
//   <input version="1">
//     <device guid="030000006d04000015c2000010010000" name="Logitech Extreme 3D" kind="joystick">
//       <axis index="1" action="pitch" invert="false" dead_zone="0.05" expo="0.3"
//             min="-32768" centre="0" max="32767"/>
//       <button index="0" action="brakes"/>
//       <hat index="0" direction="up" action="trim_down"/>
//     </device>
//     <device guid="..." kind="controller">
//       <axis name="leftx" action="roll"/>  <button name="a" action="throttle_down"/>
//     </device>
//   </input>
//
// Devices not in the file use default_mapping(). Reading is strict: an unknown element or
// attribute, a bad number or name, or a value out of range is an fdm::FileError naming the file,
// the line, the element, what was expected and what was found.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "flightsim/input/default_mappings.h"
#include "flightsim/input/mapping.h"

namespace flightsim::input {

class MappingSet {
 public:
  const DeviceMapping* find(std::string_view guid) const;
  /// Adds or replaces the mapping of its GUID (the dialog's "save" for one device).
  void set(DeviceMapping m);
  /// Forgets the saved mapping of this GUID (the dialog's "reset to defaults"); false if none.
  bool reset(std::string_view guid);
  /// The saved mapping if there is one for this GUID and kind, otherwise the default.
  DeviceMapping mapping_for(const DeviceInfo& device) const;
  const std::vector<DeviceMapping>& devices() const { return devices_; }
  bool operator==(const MappingSet&) const = default;

 private:
  std::vector<DeviceMapping> devices_;
};

/// Parses a mapping file's text; `file` is only used in error messages. Throws fdm::FileError.
MappingSet parse_mappings(std::string_view xml, const std::filesystem::path& file);
/// The text of a mapping file (parse_mappings gives the same set back).
std::string format_mappings(const MappingSet& set);

/// $XDG_CONFIG_HOME/flightsim/input.xml, or ~/.config/flightsim/input.xml when XDG_CONFIG_HOME is
/// unset or not absolute (XDG Base Directory specification).
std::filesystem::path default_mapping_path();

struct LoadResult {
  MappingSet mappings;
  std::string error;                  // empty when the file was read (or did not exist)
  std::filesystem::path set_aside;    // where a corrupt file was moved, if it was
};

/// Reads the file. A missing file gives an empty set. A file that cannot be parsed is renamed to
/// "<name>.corrupt-<UTC time>" beside it (never deleted), and the result is an empty set (all
/// defaults) with the error text.
LoadResult load_mappings(const std::filesystem::path& file);
/// Writes the file (creating its directory) through a temporary file and a rename, so a crash
/// never leaves half a file. Throws std::runtime_error on an I/O failure.
void save_mappings(const MappingSet& set, const std::filesystem::path& file);

}  // namespace flightsim::input
