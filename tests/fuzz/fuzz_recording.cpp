// libFuzzer target for the recording reader: in memory (fdm::record::parse_recording) and streamed
// (fdm::record::index_recording, the reader of open_recording over the same bytes).
// Contract under test: for any input the reader returns a Recording or throws fdm::FileError whose
// message starts with the file name. Any other exception escapes and is reported as a crash; an
// accepted recording that breaks the invariants the player, the exports and re-simulation rely
// on aborts: serials strictly increasing, at most the maximum of component states, every warning
// naming the file, a positive finite step; and the streamed reader gives the same frames, the
// same records and the same warnings as the one in memory.
#include <cmath>
#include <cstddef>
#include <cstring>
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
  }
  if (r.chunks + r.bad_chunks == 0 && r.frames.size() > 0) contract_violation("frames without a chunk");
  for (const auto& w : r.warnings)
    if (!w.starts_with(name.string())) contract_violation("a warning does not name the file", w);
  if (!r.frames.empty() && !(r.duration_s() >= 0.0)) contract_violation("a negative or NaN duration");
}

bool same_frame(const fdm::record::Frame& a, const fdm::record::Frame& b) {
  return a.serial == b.serial && a.step == b.step && a.component_count == b.component_count &&
         std::memcmp(&a.pos_ecef_m, &b.pos_ecef_m, sizeof a.pos_ecef_m) == 0 &&
         std::memcmp(&a.att_ecef_wxyz, &b.att_ecef_wxyz, sizeof a.att_ecef_wxyz) == 0 &&
         std::memcmp(&a.vel_body_mps, &b.vel_body_mps, sizeof a.vel_body_mps) == 0 &&
         std::memcmp(&a.omega_body_rps, &b.omega_body_rps, sizeof a.omega_body_rps) == 0 &&
         std::memcmp(a.components.data(), b.components.data(), a.component_count * sizeof(double)) == 0;
}

// The streamed reader against the one in memory.
void check_streamed(const fdm::record::Recording& in_memory, const fdm::record::Recording& s) {
  if (s.frame_count() != in_memory.frames.size()) contract_violation("the streamed reader found another number of frames");
  for (std::size_t i = 0; i < s.frame_count(); ++i)
    if (!same_frame(s.frame(i), in_memory.frames[i])) contract_violation("the streamed reader decoded another frame");
  if (s.warnings != in_memory.warnings) contract_violation("the streamed reader gave other warnings");
  if (s.log.size() != in_memory.log.size() || s.chunks != in_memory.chunks || s.bad_chunks != in_memory.bad_chunks ||
      s.truncated != in_memory.truncated)
    contract_violation("the streamed reader found other records or chunks");
  for (std::size_t i = 0; i < s.frame_count(); ++i)
    if (s.frame_at_serial(in_memory.frames[i].serial) != i) contract_violation("frame_at_serial missed a frame's own serial");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path name = "fuzz/flight.flrec";
  flightsim::fuzz::expect_value_or_file_error(name, [&] {
    const std::span<const std::uint8_t> bytes(data, size);
    const auto in_memory = fdm::record::parse_recording(bytes, name);
    check_recording(in_memory, name);
    check_streamed(in_memory, fdm::record::index_recording(bytes, name));
  });
  return 0;
}
