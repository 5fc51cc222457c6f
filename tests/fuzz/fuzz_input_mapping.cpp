// libFuzzer target for the input mapping reader (flightsim::input::parse_mappings).
// Contract under test: for any input the reader returns a valid set of mappings or throws
// fdm::FileError whose message starts with the file name. An accepted set must hold only valid
// GUIDs (each once), inputs in range for the device kind, finite curve settings in range and a
// calibration every action can use; every binding must give a finite value in its action's range
// for any raw reading; and writing the set out and reading it back must give the same set.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>

#include "contract.h"
#include "flightsim/input/mapping_file.h"

namespace {

using namespace flightsim::input;
using flightsim::fuzz::contract_violation;

void check_axis(const DeviceMapping& m, const AxisBinding& b) {
  const int limit = m.kind == DeviceKind::Controller ? kControllerAxisCount - 1 : kMaxJoystickInput;
  if (b.axis < 0 || b.axis > limit) contract_violation("accepted an axis index out of range", m.guid);
  if (static_cast<int>(b.action) >= kAxisActionCount) contract_violation("accepted an unknown axis action", m.guid);
  const AxisCurve& c = b.curve;
  if (!(c.dead_zone >= 0.0 && c.dead_zone <= kMaxDeadZone)) contract_violation("accepted a dead zone out of range", m.guid);
  if (!(c.expo >= 0.0 && c.expo <= 1.0)) contract_violation("accepted an expo out of range", m.guid);
  const AxisCalibration& k = b.calibration;
  if (!(kRawAxisMin <= k.raw_min && k.raw_min < k.raw_max && k.raw_max <= kRawAxisMax))
    contract_violation("accepted a calibration range that is empty or out of range", m.guid);
  const bool bipolar = is_bipolar(b.action);
  if (bipolar && !(k.raw_min < k.raw_centre && k.raw_centre < k.raw_max))
    contract_violation("accepted a centre outside the range of a centred axis", m.guid);
  for (int raw : {kRawAxisMin, -1, 0, 1, k.raw_min, k.raw_centre, k.raw_max, kRawAxisMax}) {
    const double v = evaluate(k, c, raw, bipolar);
    if (!(std::isfinite(v) && v >= (bipolar ? -1.0 : 0.0) && v <= 1.0))
      contract_violation("a binding gives a value outside its action's range", m.guid);
  }
}

void check_mapping(const DeviceMapping& m) {
  if (!is_valid_guid(m.guid)) contract_violation("accepted an invalid guid", m.guid);
  for (char ch : m.guid)
    if (ch >= 'A' && ch <= 'F') contract_violation("kept an upper-case guid (GUIDs must compare equal)", m.guid);
  for (const AxisBinding& b : m.axes) check_axis(m, b);
  const int buttons = m.kind == DeviceKind::Controller ? kControllerButtonCount - 1 : kMaxJoystickInput;
  for (const ButtonBinding& b : m.buttons) {
    if (b.button < 0 || b.button > buttons) contract_violation("accepted a button index out of range", m.guid);
    if (static_cast<int>(b.action) >= kButtonActionCount) contract_violation("accepted an unknown button action", m.guid);
  }
  if (m.kind == DeviceKind::Controller && !m.hats.empty()) contract_violation("accepted a hat on a controller", m.guid);
  for (const HatBinding& h : m.hats) {
    if (h.hat < 0 || h.hat > kMaxJoystickInput) contract_violation("accepted a hat index out of range", m.guid);
    if (name(h.direction).empty()) contract_violation("accepted an unknown hat direction", m.guid);
    if (static_cast<int>(h.action) >= kButtonActionCount) contract_violation("accepted an unknown hat action", m.guid);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path name = "fuzz/input.xml";
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  flightsim::fuzz::expect_value_or_file_error(name, [&] {
    const MappingSet set = parse_mappings(xml, name);
    std::set<std::string> guids;
    for (const DeviceMapping& m : set.devices()) {
      check_mapping(m);
      if (!guids.insert(m.guid).second) contract_violation("accepted a guid twice", m.guid);
    }
    try {
      if (!(parse_mappings(format_mappings(set), name) == set)) contract_violation("the set does not survive a round trip");
    } catch (const fdm::FileError& e) {
      contract_violation("the written form of an accepted set is rejected", e.what());
    }
  });
  return 0;
}
