// libFuzzer target for the recording reader (fdm::record::parse_recording).
// Contract under test: for any input the reader returns a Recording or throws fdm::FileError whose
// message starts with the file name. Any other exception escapes and is reported as a crash; an
// accepted recording that breaks the invariants the player, the exports and re-simulation rely
// on aborts: serials strictly increasing, component states inside the pool, every warning
// naming the file, a positive finite step.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

#include "contract.h"
#include "fdm/record/recording.h"

namespace {

using flightsim::fuzz::contract_violation;

void check_recording(const fdm::record::Recording& r, const std::filesystem::path& name) {
  const auto& h = r.header;
  if (!(std::isfinite(h.step_s) && h.step_s > 0.0)) contract_violation("accepted a step that is not positive and finite");
  if (!(std::isfinite(h.frame_s) && h.frame_s > 0.0)) contract_violation("accepted a frame that is not positive and finite");
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const auto& f = r.frames[i];
    if (i > 0 && f.serial <= r.frames[i - 1].serial) contract_violation("accepted serials that do not increase");
    if (f.component_count > fdm::kMaxComponentStates) contract_violation("accepted too many component states");
    if (std::size_t{f.components_begin} + f.component_count > r.components.size())
      contract_violation("a frame's component states lie outside the pool");
  }
  if (r.chunks + r.bad_chunks == 0 && r.frames.size() > 0) contract_violation("frames without a chunk");
  for (const auto& w : r.warnings)
    if (!w.starts_with(name.string())) contract_violation("a warning does not name the file", w);
  if (!r.frames.empty() && !(r.duration_s() >= 0.0)) contract_violation("a negative or NaN duration");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path name = "fuzz/flight.flrec";
  flightsim::fuzz::expect_value_or_file_error(name, [&] {
    check_recording(fdm::record::parse_recording(std::span<const std::uint8_t>(data, size), name), name);
  });
  return 0;
}
